#pragma once
/// Workspace of the dynamics algorithms: every intermediate per-body quantity and the outputs.
///
/// Built once per model (`Data data(model)`); the algorithms then write into it and never touch
/// the heap, for either joint-count variant. A Data remembers the joint count of the model it was
/// made for, and every algorithm refuses a model of another size (std::invalid_argument, or
/// Status::wrong_size from the `try_` forms) before writing anything. A Data may be shared by
/// models of the same size (e.g. copies with another payload), never by two threads at once.
///
/// Outputs (`tau`, `qdd`, `mass_matrix`) are returned by const reference. Passing one back as an
/// input of the next call on the same Data is safe (every algorithm reads or copies its inputs
/// before it writes an output); holding one across a call that rewrites it is not:
/// `rnea(m, d, ...) - gravity_torque(m, d, q)` subtracts d.tau from itself — copy first. Quantities
/// are in each body's own frame unless the name says "base" (the chain's base frame). Spatial
/// quantities are kept as pairs of 3-vectors (angular, linear) rather than 6-vectors: see
/// docs/math/dynamics.md §2 for the correspondence to motor-algebra bivectors.
#include "conga/dynamics/model.hpp"
#include "conga/dynamics/types.hpp"

namespace conga::dynamics {

template <class T, int N = Eigen::Dynamic>
struct Data {
  // --- joint transforms at the current q: parent_T_i = (rotation[i], translation[i]) ---------
  PerBody<Matrix3<T>, N> rotation{};
  PerBody<Vector3<T>, N> translation{};

  // --- recursive Newton–Euler (body frames) ---------------------------------------------------
  PerBody<Vector3<T>, N> angular_velocity{};      ///< ω_i [rad/s]
  PerBody<Vector3<T>, N> linear_velocity{};       ///< velocity of body i's origin [m/s]
  PerBody<Vector3<T>, N> angular_acceleration{};  ///< [rad/s²]
  PerBody<Vector3<T>, N> linear_acceleration{};  ///< spatial (not classical) linear part, with −g
  PerBody<Vector3<T>, N> moment{};               ///< joint-transmitted moment about origin [N·m]
  PerBody<Vector3<T>, N> force{};                ///< joint-transmitted force [N]

  // --- composite rigid body algorithm (body frames) ------------------------------------------
  PerBody<SpatialInertia<T>, N> composite{};  ///< bodies i..n−1 about i's origin, i's axes
  /// Row c: the wrench I^c_c S_c [n; f] of joint c, in the frame of the joint being processed.
  Eigen::Matrix<T, N, 6> composite_force;

  // --- articulated body algorithm (body frames, angular-first 6×6) ---------------------------
  PerBody<Matrix6<T>, N> articulated_inertia{};
  PerBody<Vector6<T>, N> bias_force{};          ///< pA, angular first
  PerBody<Vector6<T>, N> bias_acceleration{};   ///< c = v × S q̇, angular first
  PerBody<Vector6<T>, N> joint_force_column{};  ///< U = IA S
  PerBody<Vector6<T>, N> acceleration6{};       ///< body acceleration, angular first
  JointVector<T, N> inverse_joint_inertia;      ///< 1 / D_i
  JointVector<T, N> joint_bias;                 ///< u_i = τ_i − Sᵀ pA

  // --- outputs ----------------------------------------------------------------------------------
  JointVector<T, N> tau;          ///< last rnea / gravity / nonlinear-effects result [N·m, N]
  JointMatrix<T, N> mass_matrix;  ///< last mass_matrix result, full symmetric
  JointVector<T, N> qdd;          ///< last forward-dynamics result [rad/s², m/s²]
  /// Cholesky factor L of mass_matrix (lower triangle; M = L Lᵀ) and 1 / diag(L), left by
  /// forward_dynamics_crba for further solves at the same q (cholesky.hpp).
  JointMatrix<T, N> mass_matrix_factor;
  JointVector<T, N> mass_matrix_factor_inverse_diagonal;
  /// Forward dynamics' copy of τ (minus friction): taken before data.tau is overwritten, so that
  /// τ may be data.tau itself.
  JointVector<T, N> net_torque;

  explicit Data(const Model<T, N>& model)
      : composite_force(model.dof(), 6),
        inverse_joint_inertia(model.dof()),
        joint_bias(model.dof()),
        tau(model.dof()),
        mass_matrix(model.dof(), model.dof()),
        qdd(model.dof()),
        mass_matrix_factor(model.dof(), model.dof()),
        mass_matrix_factor_inverse_diagonal(model.dof()),
        net_torque(model.dof()),
        dof_(model.dof()) {
    if constexpr (N == Eigen::Dynamic) {
      const auto n = static_cast<std::size_t>(model.dof());
      rotation.resize(n);
      for (auto* v : {&translation, &angular_velocity, &linear_velocity, &angular_acceleration,
                      &linear_acceleration, &moment, &force})
        v->resize(n);
      composite.resize(n);
      articulated_inertia.resize(n);
      for (auto* v : {&bias_force, &bias_acceleration, &joint_force_column, &acceleration6})
        v->resize(n);
    }
    tau.setZero();
    qdd.setZero();
    net_torque.setZero();
    composite_force.setZero();
    mass_matrix.setZero();
    mass_matrix_factor.setZero();
    mass_matrix_factor_inverse_diagonal.setZero();
  }

  /// Joint count of the model this Data was made for.
  [[nodiscard]] int dof() const noexcept { return dof_; }

 private:
  int dof_;
};

}  // namespace conga::dynamics
