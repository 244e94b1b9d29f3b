#pragma once
/// Expression nodes: products, sums, scaling, sign-flipping involutions and grade selection.
///
/// A node describes; `eval<Out>()` computes. A product node asks its operands only for the blades
/// that reach Out (see ProductTable::used_a/used_b), evaluates each operand once into a concrete
/// multivector, then runs the unrolled table. Sums, scaling and involutions pass the requested
/// mask down. No node evaluates a sub-expression twice.
#include <utility>

#include "conga/algebra/multivector.hpp"
#include "conga/algebra/product_table.hpp"

namespace conga {

template <ProductKind Kind, expression L, expression R>
struct ProductExpr : expression_base {
  static_assert(std::is_same_v<typename L::scalar_type, typename R::scalar_type>,
                "both operands of a product must have the same scalar type");
  using scalar_type = typename L::scalar_type;
  static constexpr Mask mask = detail::product_mask(Kind, L::mask, R::mask);
  L left;
  R right;

  template <Mask Out>
  [[nodiscard]] constexpr Multivector<scalar_type, Out> eval() const {
    using Table = detail::ProductTable<Kind, L::mask, R::mask, Out>;
    const auto a = left.template eval<Table::used_a>();
    const auto b = right.template eval<Table::used_b>();
    Multivector<scalar_type, Out> out;
    Table::run(a.c.data(), b.c.data(), out.c.data());
    return out;
  }
};

/// L + Sign·R.
template <expression L, expression R, int Sign>
struct SumExpr : expression_base {
  static_assert(std::is_same_v<typename L::scalar_type, typename R::scalar_type>,
                "both operands of a sum must have the same scalar type");
  using scalar_type = typename L::scalar_type;
  static constexpr Mask mask = L::mask | R::mask;
  L left;
  R right;

  template <Mask Out>
  [[nodiscard]] constexpr Multivector<scalar_type, Out> eval() const {
    const auto a = left.template eval<Out & L::mask>();
    const auto b = right.template eval<Out & R::mask>();
    Multivector<scalar_type, Out> out;
    combine(a, b, out, std::make_index_sequence<static_cast<std::size_t>(mask_size(Out))>{});
    return out;
  }

 private:
  template <class A, class B, class O, std::size_t... I>
  static constexpr void combine([[maybe_unused]] const A& a,
                                [[maybe_unused]] const B& b,
                                [[maybe_unused]] O& out,
                                std::index_sequence<I...>) {
    (combine_one<I>(a, b, out), ...);
  }
  template <std::size_t I, class A, class B, class O>
  static constexpr void combine_one(const A& a, const B& b, O& out) {
    constexpr int k = O::nth_blade(O::mask, static_cast<int>(I));
    constexpr bool in_a = contains(A::mask, k), in_b = contains(B::mask, k);
    if constexpr (in_a && in_b) {
      if constexpr (Sign > 0) {
        out.c[I] = a.c[storage_index(A::mask, k)] + b.c[storage_index(B::mask, k)];
      } else {
        out.c[I] = a.c[storage_index(A::mask, k)] - b.c[storage_index(B::mask, k)];
      }
    } else if constexpr (in_a) {
      out.c[I] = a.c[storage_index(A::mask, k)];
    } else if constexpr (in_b) {
      if constexpr (Sign > 0) {
        out.c[I] = b.c[storage_index(B::mask, k)];
      } else {
        out.c[I] = -b.c[storage_index(B::mask, k)];
      }
    }
  }
};

template <expression E>
struct ScaleExpr : expression_base {
  using scalar_type = typename E::scalar_type;
  static constexpr Mask mask = E::mask;
  scalar_type factor;
  E operand;

  template <Mask Out>
  [[nodiscard]] constexpr Multivector<scalar_type, Out> eval() const {
    auto out = operand.template eval<Out>();
    for (auto& x : out.c) x *= factor;
    return out;
  }
};

/// The three grade involutions, as a sign per grade (grades 0..5).
enum class Involution { reverse, grade_involution, clifford_conjugate };

namespace detail {
constexpr int involution_sign(Involution kind, int grade) {
  const int reverse = ((grade * (grade - 1) / 2) % 2) ? -1 : 1;
  const int involute = (grade % 2) ? -1 : 1;
  switch (kind) {
    case Involution::reverse:
      return reverse;
    case Involution::grade_involution:
      return involute;
    case Involution::clifford_conjugate:
      return reverse * involute;
  }
  return 1;
}
}  // namespace detail

template <expression E, Involution Kind>
struct InvolutionExpr : expression_base {
  using scalar_type = typename E::scalar_type;
  static constexpr Mask mask = E::mask;
  E operand;

  template <Mask Out>
  [[nodiscard]] constexpr Multivector<scalar_type, Out> eval() const {
    auto out = operand.template eval<Out>();
    flip(out, std::make_index_sequence<static_cast<std::size_t>(mask_size(Out))>{});
    return out;
  }

 private:
  template <class O, std::size_t... I>
  static constexpr void flip([[maybe_unused]] O& out, std::index_sequence<I...>) {
    (flip_one<I>(out), ...);
  }
  template <std::size_t I, class O>
  static constexpr void flip_one(O& out) {
    constexpr int k = O::nth_blade(O::mask, static_cast<int>(I));
    if constexpr (detail::involution_sign(Kind, detail::grade_of(k)) < 0) out.c[I] = -out.c[I];
  }
};

/// Keeps the blades of E that are in Keep.
template <expression E, Mask Keep>
struct ProjectExpr : expression_base {
  using scalar_type = typename E::scalar_type;
  static constexpr Mask mask = E::mask & Keep;
  E operand;

  template <Mask Out>
  [[nodiscard]] constexpr Multivector<scalar_type, Out> eval() const {
    if constexpr (empty(Out & ~mask)) {
      return operand.template eval<Out>();
    } else {
      return operand.template eval<Out & mask>().template eval<Out>();
    }
  }
};

}  // namespace conga
