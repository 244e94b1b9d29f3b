#pragma once
/// Derivatives of products, column by column, with the algebra's typed products.
///
/// A Jacobian of a multivector-valued function X(q) is a matrix whose column j holds the
/// coefficients of ∂X/∂q_j. Every product rule of the CDTS is linear in such a column, so each
/// helper here reads a column as the typed multivector it is, forms one typed product (whose
/// result blades and unrolled table the algebra fixes at compile time) and writes the result into
/// the output column:
///
///   ∂(A B)      = (∂A) B + A (∂B)                        left_/right_product_columns
///   ∂(M X M̃)    = (∂M) X M̃ + M X (∂M)~ = 2⟨(∂M)(X M̃)⟩_g  sandwich_jacobian  (X of grade g fixed)
///   ∂(A ∧ B)    = (∂A) ∧ B + A ∧ (∂B)                    outer_left_/outer_right_columns
///   ∂(X_d × P)  = X_d × ∂P                               commutator_columns  (paper eq. 20)
///
/// The sandwich identity: with A = (∂M) X M̃, the second term M X (∂M)~ is the reverse of A
/// when X̃ = s X (s = ±1 for a homogeneous grade g), and the grade-g part of Ã is s⟨A⟩_g, so the
/// two terms add up to 2⟨A⟩_g; the sandwich keeps only grade g, one product per column instead
/// of two.
///
/// For speed, the same rules are also available as matrices, built on the algebra's product
/// matrices (conga/algebra/product_matrix.hpp: the linear map x ↦ a ∘ x of a typed product with
/// one operand fixed). A chain of such maps is then one or two small matrix products (vectorised
/// by Eigen) per Jacobian instead of one typed product per column and per factor — which is how
/// relative_motor, absolute_motor, the pointpair and the residuals use them.
/// Output matrices are written in place (lvalue matrices, or block expressions such as
/// `J.leftCols<7>()` passed as temporaries) and must already have the right size.
#include <Eigen/Core>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "conga/algebra/operations.hpp"
#include "conga/algebra/product_matrix.hpp"
#include "conga/algebra/versor.hpp"
#include "conga/cdts/types.hpp"

namespace conga::cdts {

namespace detail {

template <class T, Mask M, class Derived>
[[nodiscard]] inline Multivector<T, M> read_column(const Eigen::MatrixBase<Derived>& J,
                                                   Eigen::Index j) {
  static_assert(
      Derived::RowsAtCompileTime == Eigen::Dynamic || Derived::RowsAtCompileTime == mask_size(M),
      "the Jacobian's row count is not the number of blades of its multivector type");
  Multivector<T, M> x;
  for (int i = 0; i < mask_size(M); ++i) x.c[static_cast<std::size_t>(i)] = J(i, j);
  return x;
}

/// Writes x into column j of J (a matrix or a block expression such as `J.leftCols(7)`).
template <class T, Mask M, class Out>
inline void write_column(Out&& J, Eigen::Index j, const Multivector<T, M>& x) {
  using Derived = std::remove_cvref_t<Out>;
  static_assert(
      Derived::RowsAtCompileTime == Eigen::Dynamic || Derived::RowsAtCompileTime == mask_size(M),
      "the output Jacobian's row count is not the number of blades of the result");
  for (int i = 0; i < mask_size(M); ++i) J(i, j) = x.c[static_cast<std::size_t>(i)];
}

/// out = A · in, or out += A · in (Accumulate), for a fixed-size map A and the same bits whatever
/// out is. Eigen evaluates `out = A.lazyProduct(in)` with its packet kernel or its scalar kernel
/// (which add in different orders) depending on how out's columns are aligned, so a product
/// written into an unaligned block of a bigger matrix could differ in the last bit from the same
/// product written into a matrix. A destination with a run-time outer stride (the Eigen::Ref of
/// the block forms) therefore gets one column at a time, each evaluated into a fixed-size column
/// vector (always the packet kernel) and then stored; a matrix or a block of one (the pointer
/// forms: 8, 4 or 10 rows, every column aligned alike) gets the whole product at once, which is
/// the same kernel without the extra stores. The block-form tests check that both agree bit for
/// bit (conventions §3; a compiler that fuses multiply-adds on its own, e.g. g++ -O3 with FMA, may
/// round the two differently). out must not overlap `in`.
///
/// A map whose row count is not a whole number of Eigen's SIMD packets for T (5 or 10 rows: a
/// point's or a pointpair's blades) is first copied into one padded with zero rows to the next
/// whole packet, and every output form gets its columns from that padded product: Eigen runs a
/// lazy product of such a map coefficient by coefficient, in scalar code (a 5×10 · 10×14 product
/// took 53 ns against 27 ns padded, a 5×8 · 8×7 19 against 8; benchmarks/cdts).
template <bool Accumulate, class DA, class DIn, class Out>
inline void multiply_columns(const Eigen::MatrixBase<DA>& A,
                             const Eigen::MatrixBase<DIn>& in,
                             Out&& out) {
  constexpr int rows = DA::RowsAtCompileTime, inner = DA::ColsAtCompileTime;
  static_assert(rows != Eigen::Dynamic && inner != Eigen::Dynamic, "the map must be fixed-size");
  using T = typename DA::Scalar;
  eigen_assert(in.rows() == inner && out.rows() == rows && out.cols() == in.cols());
  constexpr int packet = Eigen::internal::packet_traits<T>::size;
  constexpr int padded_rows = (rows + packet - 1) / packet * packet;
  if constexpr (packet > 1 && padded_rows != rows) {
    Eigen::Matrix<T, padded_rows, inner> padded;
    padded.template topRows<rows>() = A;
    padded.template bottomRows<padded_rows - rows>().setZero();
    if constexpr (DIn::ColsAtCompileTime != Eigen::Dynamic) {
      // The whole product at once (half the time of column by column; the same kernel per
      // column, so the same bits).
      const Eigen::Matrix<T, padded_rows, DIn::ColsAtCompileTime> product = padded.lazyProduct(in);
      if constexpr (Accumulate) {
        out += product.template topRows<rows>();
      } else {
        out = product.template topRows<rows>();
      }
      return;
    }
    for (Eigen::Index j = 0; j < in.cols(); ++j) {
      const Eigen::Matrix<T, padded_rows, 1> column = padded.lazyProduct(in.col(j));
      if constexpr (Accumulate) {
        out.col(j) += column.template head<rows>();
      } else {
        out.col(j) = column.template head<rows>();
      }
    }
    return;
  }
  const typename DA::PlainObject& a = A.derived();  // a reference when A is a matrix
  if constexpr (std::remove_cvref_t<Out>::OuterStrideAtCompileTime != Eigen::Dynamic) {
    if constexpr (Accumulate) {
      out += a.lazyProduct(in);
    } else {
      out = a.lazyProduct(in);
    }
  } else {
    for (Eigen::Index j = 0; j < in.cols(); ++j) {
      const Eigen::Matrix<T, rows, 1> column = a.lazyProduct(in.col(j));
      if constexpr (Accumulate) {
        out.col(j) += column;
      } else {
        out.col(j) = column;
      }
    }
  }
}

/// The view an output Jacobian is written through (conventions §3): J, a matrix or a block of one
/// (column-major, unit inner stride), must be Rows × cols. Compile-time sizes that differ do not
/// compile; run-time sizes that differ throw std::invalid_argument naming `who`, before anything
/// is written (a fixed-size view of a smaller block would be written past its end).
template <class T, int Rows, int Cols, class Derived>
[[nodiscard]] Eigen::Ref<Eigen::Matrix<T, Rows, Cols>> output_jacobian(
    const Eigen::MatrixBase<Derived>& J, Eigen::Index cols, const char* who) {
  static_assert(std::is_same_v<typename Derived::Scalar, T>,
                "the Jacobian must have the operands' scalar type");
  static_assert(bool(Derived::Flags & Eigen::LvalueBit), "the Jacobian must be writable");
  static_assert(Derived::RowsAtCompileTime == Eigen::Dynamic || Derived::RowsAtCompileTime == Rows,
                "the Jacobian's row count is not the number of blades of the result");
  static_assert(Cols == Eigen::Dynamic || Derived::ColsAtCompileTime == Eigen::Dynamic ||
                    Derived::ColsAtCompileTime == Cols,
                "the Jacobian's column count is not the number of joints");
  if (J.rows() != Rows || J.cols() != cols)
    throw std::invalid_argument(std::string("conga::cdts::") + who + ": the Jacobian block is " +
                                std::to_string(J.rows()) + "x" + std::to_string(J.cols()) +
                                ", expected " + std::to_string(Rows) + "x" + std::to_string(cols));
  // Eigen's idiom for an expression given as an output (its "writing functions" guide).
  return Eigen::Ref<Eigen::Matrix<T, Rows, Cols>>(
      const_cast<Eigen::MatrixBase<Derived>&>(J).derived());
}

template <class X>
inline constexpr bool is_homogeneous_v = [] {
  int grades = 0;
  for (int g = 0; g <= 5; ++g)
    if (!empty(X::mask & grade_mask(g))) ++grades;
  return grades == 1;
}();

}  // namespace detail

/// The matrix of the sandwich differential dV ↦ 2⟨dV (X Ṽ)⟩ (see SandwichDifferential): the
/// Jacobian of V X Ṽ is this matrix times ∂V/∂q. |apply(V, X)| × |V|.
template <class T, Mask MV, Mask MX>
[[nodiscard]] Eigen::Matrix<T, mask_size(sandwich_mask_v<MV, MX>), mask_size(MV)> sandwich_matrix(
    const Multivector<T, MV>& V, const Multivector<T, MX>& X) {
  static_assert(detail::is_homogeneous_v<Multivector<T, MX>>,
                "the sandwich differential needs a primitive of a single grade");
  const Multivector<T, product_mask_v<ProductKind::geometric, MX, MV>> X_V_reverse = X * reverse(V);
  return T(2) *
         right_product_matrix<ProductKind::geometric, MV, sandwich_mask_v<MV, MX>>(X_V_reverse);
}

/// For each column j: out_j = f(in_j), with in_j read as a Multivector<T, In>. f must be linear
/// and return a concrete multivector (use eval() or a typed result).
template <class T, Mask In, class F, class DIn, class DOut>
inline void map_columns(const Eigen::MatrixBase<DIn>& in, DOut&& out, F&& f) {
  eigen_assert(in.cols() == out.cols());
  for (Eigen::Index j = 0; j < in.cols(); ++j) {
    const auto x = detail::read_column<T, In>(in, j);
    detail::write_column(out, j, f(x));
  }
}

/// out_j = a · in_j (geometric product from the left): ∂(A B) for constant A.
template <Mask In, class A, class DIn, class DOut>
inline void left_product_columns(const A& a, const Eigen::MatrixBase<DIn>& in, DOut&& out) {
  using T = typename A::scalar_type;
  const auto av = eval(a);
  map_columns<T, In>(in, out, [&](const Multivector<T, In>& x) { return eval(av * x); });
}

/// out_j = in_j · b (geometric product from the right): ∂(A B) for constant B.
template <Mask In, class B, class DIn, class DOut>
inline void right_product_columns(const Eigen::MatrixBase<DIn>& in, const B& b, DOut&& out) {
  using T = typename B::scalar_type;
  const auto bv = eval(b);
  map_columns<T, In>(in, out, [&](const Multivector<T, In>& x) { return eval(x * bv); });
}

/// out_j = in_j ∧ b: ∂(A ∧ B) with respect to parameters that only A depends on.
template <Mask In, class B, class DIn, class DOut>
inline void outer_left_columns(const Eigen::MatrixBase<DIn>& in, const B& b, DOut&& out) {
  using T = typename B::scalar_type;
  const auto bv = eval(b);
  map_columns<T, In>(in, out, [&](const Multivector<T, In>& x) { return eval(x ^ bv); });
}

/// out_j = a ∧ in_j: ∂(A ∧ B) with respect to parameters that only B depends on.
template <Mask In, class A, class DIn, class DOut>
inline void outer_right_columns(const A& a, const Eigen::MatrixBase<DIn>& in, DOut&& out) {
  using T = typename A::scalar_type;
  const auto av = eval(a);
  map_columns<T, In>(in, out, [&](const Multivector<T, In>& x) { return eval(av ^ x); });
}

/// out_j = a × in_j (commutator ½(a x − x a)): ∂(X_d × P) for constant X_d, paper eq. 20.
template <Mask In, class A, class DIn, class DOut>
inline void commutator_columns(const A& a, const Eigen::MatrixBase<DIn>& in, DOut&& out) {
  using T = typename A::scalar_type;
  const auto av = eval(a);
  map_columns<T, In>(in, out, [&](const Multivector<T, In>& x) { return eval(commutator(av, x)); });
}

/// The differential of the sandwich Y = V X Ṽ with respect to the versor V (a motor, rotor or
/// translator) for a constant primitive X of a single grade: dY = 2⟨dV (X Ṽ)⟩ on the blades of
/// `apply(V, X)`. Linear in dV; one typed product per call. Used column by column.
template <class T, Mask MV, Mask MX>
class SandwichDifferential {
  static_assert(detail::is_homogeneous_v<Multivector<T, MX>>,
                "the sandwich differential needs a primitive of a single grade");

 public:
  static constexpr Mask result_mask = sandwich_mask_v<MV, MX>;
  using Result = Multivector<T, result_mask>;

  SandwichDifferential(const Multivector<T, MV>& V, const Multivector<T, MX>& X)
      : X_V_reverse_(X * reverse(V)) {}

  [[nodiscard]] Result operator()(const Multivector<T, MV>& dV) const {
    Result y = project<result_mask>(dV * X_V_reverse_);
    for (auto& c : y.c) c = T(2) * c;
    return y;
  }

 private:
  Multivector<T, product_mask_v<ProductKind::geometric, MX, MV>> X_V_reverse_;
};

/// Jacobian of the sandwich Y(q) = V(q) X Ṽ(q) of a constant primitive X of a single grade,
/// given J_v_q = ∂V/∂q (one row per blade of V, e.g. 8 × N for a motor): column j is
/// 2⟨(∂V/∂q_j) X Ṽ⟩. Returns Y = apply(V, X) (bit-identical to the value-only call).
template <class T, Mask MV, Mask MX, class DJ, class DOut>
inline Multivector<T, sandwich_mask_v<MV, MX>> sandwich_jacobian(const Multivector<T, MV>& V,
                                                                 const Eigen::MatrixBase<DJ>& J_v_q,
                                                                 const Multivector<T, MX>& X,
                                                                 DOut&& J_y_q) {
  detail::multiply_columns<false>(sandwich_matrix(V, X), J_v_q, J_y_q);
  return apply(V, X);
}

}  // namespace conga::cdts
