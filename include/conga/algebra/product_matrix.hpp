#pragma once
/// Products with one operand fixed, as matrices. The map x ↦ a ∘ x (or x ↦ x ∘ b) of a typed
/// product is linear in the coefficients of x; its matrix is read off the same compile-time
/// product table the typed product runs (column j is a ∘ e_j, e_j the j-th blade of x's type), so
/// it is exactly that product. Chains of such maps become small dense matrix products, which is
/// how the Jacobians of the CDTS layer are formed (docs/math/cdts.md §8).
///
/// Uses Eigen (like conga/algebra/eigen.hpp), so `conga/algebra.hpp` does not include it.
#include <Eigen/Core>
#include <cstddef>
#include <utility>

#include "conga/algebra/expression.hpp"
#include "conga/algebra/multivector.hpp"
#include "conga/algebra/product_table.hpp"
#include "conga/algebra/versor.hpp"

namespace conga {

/// Blades of a product of typed operands (what the algebra deduces at compile time).
template <ProductKind Kind, Mask A, Mask B>
inline constexpr Mask product_mask_v = detail::product_mask(Kind, A, B);

/// Blades of the sandwich V X Ṽ with the concrete type `apply` returns.
template <Mask V, Mask X>
inline constexpr Mask sandwich_mask_v = detail::sandwich_mask(V, X);

namespace detail {

/// Storage index in `In` of the n-th blade of the sub-mask `used` (used ⊆ In).
constexpr int storage_index_of_nth(Mask in, Mask used, int n) {
  for (int i = 0; i < 32; ++i)
    if (contains(used, i) && n-- == 0) return storage_index(in, i);
  return -1;
}

}  // namespace detail

/// The sign of each blade of M under reversion (+1 for grades 0, 1, 4, 5; −1 for 2, 3).
template <class T, Mask M>
[[nodiscard]] Eigen::Matrix<T, mask_size(M), 1> reverse_signs() {
  Eigen::Matrix<T, mask_size(M), 1> s;
  int k = 0;
  for (int i = 0; i < 32; ++i)
    if (contains(M, i))
      s[k++] = T(detail::involution_sign(Involution::reverse, detail::grade_of(i)));
  return s;
}

/// The matrix L of x ↦ ⟨a ∘ x⟩_Out for x with blades In (∘ = the product `Kind`):
/// coefficients(⟨a ∘ x⟩_Out) = L · coefficients(x), |Out| × |In|. Built from the algebra's product
/// table for (a's blades, In, Out), so it is exactly the typed product.
template <ProductKind Kind, Mask In, Mask Out, class T, Mask MA>
[[nodiscard]] Eigen::Matrix<T, mask_size(Out), mask_size(In)> left_product_matrix(
    const Multivector<T, MA>& a) {
  using Table = detail::ProductTable<Kind, MA, In, Out>;
  const auto used = a.template eval<Table::used_a>();
  Eigen::Matrix<T, mask_size(Out), mask_size(In)> L;
  L.setZero();
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    ((L(Table::terms[I].k, detail::storage_index_of_nth(In, Table::used_b, Table::terms[I].j)) +=
      T(Table::terms[I].coef) * used.c[static_cast<std::size_t>(Table::terms[I].i)]),
     ...);
  }
  (std::make_index_sequence<Table::terms.size()>{});
  return L;
}
template <ProductKind Kind, Mask In, class T, Mask MA>
[[nodiscard]] auto left_product_matrix(const Multivector<T, MA>& a) {
  return left_product_matrix<Kind, In, product_mask_v<Kind, MA, In>>(a);
}

/// The matrix R of x ↦ ⟨x ∘ b⟩_Out for x with blades In, |Out| × |In|.
template <ProductKind Kind, Mask In, Mask Out, class T, Mask MB>
[[nodiscard]] Eigen::Matrix<T, mask_size(Out), mask_size(In)> right_product_matrix(
    const Multivector<T, MB>& b) {
  using Table = detail::ProductTable<Kind, In, MB, Out>;
  const auto used = b.template eval<Table::used_b>();
  Eigen::Matrix<T, mask_size(Out), mask_size(In)> R;
  R.setZero();
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    ((R(Table::terms[I].k, detail::storage_index_of_nth(In, Table::used_a, Table::terms[I].i)) +=
      T(Table::terms[I].coef) * used.c[static_cast<std::size_t>(Table::terms[I].j)]),
     ...);
  }
  (std::make_index_sequence<Table::terms.size()>{});
  return R;
}
template <ProductKind Kind, Mask In, class T, Mask MB>
[[nodiscard]] auto right_product_matrix(const Multivector<T, MB>& b) {
  return right_product_matrix<Kind, In, product_mask_v<Kind, In, MB>>(b);
}

}  // namespace conga
