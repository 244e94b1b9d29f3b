#pragma once
/// The sparse multivector value type and the expression protocol.
///
/// `Multivector<T, M>` stores exactly the coefficients of the blades in the mask M, in blade order
/// (see basis.hpp), and nothing else: `sizeof(Motor<double>) == 8 * sizeof(double)`. It is
/// trivially copyable and has no virtual functions.
///
/// Every expression (a multivector or a node built by an operator) has a `scalar_type`, a `mask`
/// (the blades it can have, known at compile time) and `eval<Out>()`, which computes exactly the
/// blades in Out. Nodes hold their operands by value, so keeping one in `auto` is safe; it is
/// evaluated when assigned to a multivector, or by `eval()`.
#include <array>
#include <concepts>
#include <cstddef>
#include <type_traits>

#include "conga/algebra/basis.hpp"

namespace conga {

/// Marker base of every expression type (multivectors and expression nodes).
struct expression_base {};

template <class E>
concept expression = std::derived_from<E, expression_base>;

template <class T, Mask M>
class Multivector : public expression_base {
 public:
  using scalar_type = T;
  static constexpr Mask mask = M;
  static constexpr int size = mask_size(M);

  /// Coefficients of the blades of M, in blade order.
  std::array<T, static_cast<std::size_t>(size)> c{};

  constexpr Multivector() = default;
  constexpr explicit Multivector(const std::array<T, static_cast<std::size_t>(size)>& coeffs)
      : c(coeffs) {}

  /// Evaluates an expression whose blades all belong to M. Dropping blades is never implicit:
  /// use grade<k>() or project<Mask>() to say so.
  // clang-format 14 splits this requires-clause differently on every run:
  // clang-format off
  template <expression E>
    requires(!std::is_same_v<E, Multivector> && std::is_same_v<typename E::scalar_type, T>)
  constexpr Multivector(const E& e)  // NOLINT(google-explicit-constructor): expression evaluation
      : c(e.template eval<M>().c) {
    // clang-format on
    static_assert(empty(E::mask & ~M),
                  "the expression has blades the target type cannot hold; "
                  "select them with grade<k>() or project<Mask>() first");
  }

  [[nodiscard]] constexpr T& operator[](int i) noexcept { return c[static_cast<std::size_t>(i)]; }
  [[nodiscard]] constexpr const T& operator[](int i) const noexcept {
    return c[static_cast<std::size_t>(i)];
  }

  /// Coefficient of a blade by name (conga::blade::e23, ...); zero when the type lacks it.
  template <int Blade>
  [[nodiscard]] constexpr T get() const {
    if constexpr (contains(M, Blade)) {
      return c[static_cast<std::size_t>(storage_index(M, Blade))];
    } else {
      return T(0);
    }
  }
  /// Run-time version of get().
  [[nodiscard]] constexpr T coefficient(int blade_index) const {
    return contains(M, blade_index) ? c[static_cast<std::size_t>(storage_index(M, blade_index))]
                                    : T(0);
  }

  template <Mask Out>
  [[nodiscard]] constexpr Multivector<T, Out> eval() const {
    if constexpr (Out == M) {
      return *this;
    } else {
      Multivector<T, Out> out;
      copy_blades<Out>(out, std::make_index_sequence<static_cast<std::size_t>(mask_size(Out))>{});
      return out;
    }
  }

 private:
  template <Mask Out, std::size_t... I>
  constexpr void copy_blades([[maybe_unused]] Multivector<T, Out>& out,
                             std::index_sequence<I...>) const {
    (copy_blade<Out, I>(out), ...);
  }
  template <Mask Out, std::size_t I>
  constexpr void copy_blade(Multivector<T, Out>& out) const {
    constexpr int blade_index = nth_blade(Out, static_cast<int>(I));
    if constexpr (contains(M, blade_index)) {
      out.c[I] = c[static_cast<std::size_t>(storage_index(M, blade_index))];
    }
  }

 public:
  /// Blade index of the n-th blade of a mask.
  static constexpr int nth_blade(Mask m, int n) {
    for (int i = 0; i < 32; ++i)
      if (contains(m, i) && n-- == 0) return i;
    return -1;
  }
};

/// Evaluates any expression into its natural multivector type.
template <expression E>
[[nodiscard]] constexpr auto eval(const E& e) {
  return e.template eval<E::mask>();
}

template <expression E>
using value_type_of = Multivector<typename E::scalar_type, E::mask>;

}  // namespace conga
