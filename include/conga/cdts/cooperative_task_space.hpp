#pragma once
/// A cooperative task space for k = 2, 3 or 4 serial chains (beyond the paper; its conclusion
/// suggests it for robotic hands): the cooperative primitive is the wedge of the k end-effector
/// points,
///
///   k = 2: P = X1 ∧ X2            a point pair (the CDTS pointpair of eq. 11)
///   k = 3: C = X1 ∧ X2 ∧ X3       the circle through the three end effectors
///   k = 4: S = X1 ∧ X2 ∧ X3 ∧ X4  the sphere through the four end effectors
///
/// with X_i = M_i e0 M̃_i. Each point depends on its own chain only, so the Jacobian column of
/// joint j of chain i is the wedge with X_i replaced by its derivative:
///
///   ∂W/∂q_ij = (X_1 ∧ … ∧ X_{i−1}) ∧ ∂X_i/∂q_ij ∧ (X_{i+1} ∧ … ∧ X_k),
///
/// computed with the prefix and suffix wedges formed once per chain (two typed outer products per
/// column). Columns [q_1 | q_2 | … | q_k]; rows the blades of grade k in blade order (10, 10, 5).
/// Degenerate configurations (two end effectors coincide; for k = 3 three collinear, for k = 4 four
/// coplanar or concyclic) give W = 0 (a flat circle/sphere degenerates to a line/plane, still
/// finite); nothing divides by |W|, so everything stays finite.
#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

#include "conga/cdts/cooperative_pointpair.hpp"
#include "conga/cdts/jacobian_products.hpp"
#include "conga/cdts/types.hpp"
#include "conga/kinematics/chain.hpp"

namespace conga::cdts {

namespace detail {

/// X_B ∧ … ∧ X_{E−1} (the scalar 1 for an empty range).
template <std::size_t B, std::size_t E, class T, std::size_t K>
[[nodiscard]] auto wedge_range(const std::array<Point<T>, K>& X) {
  if constexpr (B == E) {
    return Scalar<T>{{T(1)}};
  } else if constexpr (B + 1 == E) {
    return X[B];
  } else {
    return Multivector<T, grade_mask(static_cast<int>(E - B))>(wedge_range<B, E - 1>(X) ^ X[E - 1]);
  }
}

constexpr int sum_joints(std::initializer_list<int> n) {
  int total = 0;
  for (const int x : n) {
    if (x == Eigen::Dynamic) return Eigen::Dynamic;
    total += x;
  }
  return total;
}

}  // namespace detail

/// k = sizeof...(N) chains (2 to 4), each with its base motor; joint counts may differ.
template <class T, int... N>
class CooperativeTaskSpace {
 public:
  static constexpr std::size_t arms = sizeof...(N);
  static_assert(arms >= 2 && arms <= 4, "the cooperative primitive needs 2, 3 or 4 chains");
  static constexpr int joints_at_compile_time = detail::sum_joints({N...});
  /// The chains' joint counts at compile time (Eigen::Dynamic for a run-time sized chain).
  static constexpr std::array<int, arms> joint_counts{N...};
  /// Blades of the cooperative primitive: grade k.
  static constexpr Mask primitive_mask = grade_mask(static_cast<int>(arms));
  /// PointPair<T>, Circle<T> or Sphere<T>.
  using Primitive = Multivector<T, primitive_mask>;
  using Configuration = Eigen::Matrix<T, joints_at_compile_time, 1>;
  using PrimitiveJacobian = MultivectorJacobian<T, primitive_mask, joints_at_compile_time>;
  using Chains = std::tuple<Chain<T, N>...>;

  explicit CooperativeTaskSpace(Chain<T, N>... chains) : chains_(std::move(chains)...) {
    std::size_t i = 0;
    std::apply([&](const auto&... c) { ((offsets_[i + 1] = offsets_[i] + c.dof(), ++i), ...); },
               chains_);
  }

  [[nodiscard]] const Chains& chains() const noexcept { return chains_; }
  /// Total number of joints.
  [[nodiscard]] int dof() const noexcept { return offsets_[arms]; }
  /// First column of chain i in q and in the Jacobians.
  [[nodiscard]] int offset(std::size_t i) const { return offsets_.at(i); }

  /// The end-effector points X_i at q = [q_1; …; q_k] (size dof(), else std::invalid_argument).
  template <class Derived>
  [[nodiscard]] std::array<Point<T>, arms> points(const Eigen::MatrixBase<Derived>& q) const {
    check(q);
    std::array<Point<T>, arms> X;
    for_each_chain([&](auto I, const auto& chain) {
      X[I] = end_effector_point(chain.end_effector(segment<I>(q)));
    });
    return X;
  }

  /// W = X_1 ∧ … ∧ X_k and, when J_w_q is given, ∂W/∂q (rows × dof(), columns [q_1 | … | q_k];
  /// resized when dynamic; nullptr: W alone).
  template <class Derived>
  Primitive cooperative_primitive(const Eigen::MatrixBase<Derived>& q,
                                  PrimitiveJacobian* J_w_q = nullptr) const {
    check(q);
    if (J_w_q == nullptr) return detail::wedge_range<0, arms>(points(q));
    J_w_q->resize(mask_size(primitive_mask), dof());
    return primitive_with_jacobian(q, *J_w_q);
  }
  /// The same, writing ∂W/∂q into an Eigen matrix or a block of one, rows × dof()
  /// (conventions §3): compile-time sizes that differ do not compile, run-time sizes that differ
  /// throw std::invalid_argument before anything is written. Bit for bit the pointer form.
  template <class Derived, class DerivedJ>
  Primitive cooperative_primitive(const Eigen::MatrixBase<Derived>& q,
                                  const Eigen::MatrixBase<DerivedJ>& J_w_q) const {
    check(q);
    auto J = detail::output_jacobian<T, mask_size(primitive_mask), joints_at_compile_time>(
        J_w_q, dof(), "CooperativeTaskSpace::cooperative_primitive");
    return primitive_with_jacobian(q, J);
  }

 private:
  /// The Jacobian forms' body, into a matrix or view of the right size.
  template <class Derived, class Out>
  Primitive primitive_with_jacobian(const Eigen::MatrixBase<Derived>& q, Out& J_w_q) const {
    std::array<Point<T>, arms> X;
    std::tuple<MultivectorJacobian<T, masks::point, N>...> J_x;
    for_each_chain([&](auto I, const auto& chain) {
      ArmKinematics<T, joint_counts[decltype(I)::value]> arm;
      arm.motor = chain.end_effector(segment<I>(q), &arm.jacobian);
      X[I] = end_effector_point(arm, &std::get<I>(J_x));
    });
    for_each_chain([&](auto I, const auto&) {
      constexpr std::size_t i = decltype(I)::value;
      const auto prefix = detail::wedge_range<0, i>(X);
      const auto suffix = detail::wedge_range<i + 1, arms>(X);
      const auto& J = std::get<i>(J_x);
      map_columns<T, masks::point>(
          J, J_w_q.middleCols(offsets_[i], J.cols()),
          [&](const Point<T>& dX) { return Primitive((prefix ^ dX) ^ suffix); });
    });
    return detail::wedge_range<0, arms>(X);
  }

  template <class Derived>
  void check(const Eigen::MatrixBase<Derived>& q) const {
    if (q.size() != dof())
      throw std::invalid_argument("conga::cdts::CooperativeTaskSpace: expected " +
                                  std::to_string(dof()) + " joint values, got " +
                                  std::to_string(q.size()));
  }
  template <std::size_t I, class Derived>
  [[nodiscard]] auto segment(const Eigen::MatrixBase<Derived>& q) const {
    return q.segment(offsets_[I], std::get<I>(chains_).dof());
  }
  /// f(std::integral_constant<std::size_t, i>, chain i) for every chain.
  template <class F>
  void for_each_chain(F&& f) const {
    [&]<std::size_t... I>(std::index_sequence<I...>) {
      (f(std::integral_constant<std::size_t, I>{}, std::get<I>(chains_)), ...);
    }
    (std::make_index_sequence<arms>{});
  }

  Chains chains_;
  std::array<int, arms + 1> offsets_{};
};

}  // namespace conga::cdts
