#pragma once
/// Shared vocabulary of the cooperative dual-task space (CDTS, paper section III).
///
/// Conventions used by every CDTS header (docs/math/cdts.md):
/// - Motor coefficients in the order {1, e23, e31, e12, e1∞, e2∞, e3∞, e123∞}; an analytic
///   Jacobian ∂M/∂q is an 8×N matrix whose column j holds the coefficients of ∂M/∂q_j.
/// - The Jacobian of any multivector-valued quantity X(q) is a (number of blades of X)×N matrix
///   whose rows follow X's storage order (blade order of conga/algebra/basis.hpp).
/// - Two-arm quantities take their derivatives with respect to the stacked joint vector
///   q = [q1; q2], columns [arm 1 | arm 2].
/// - An arm's end-effector motor M_k is in the world frame (its chain's base motor included).
#include <Eigen/Core>

#include "conga/algebra/types.hpp"

namespace conga::cdts {

/// N1 + N2 at compile time, Eigen::Dynamic if either is dynamic.
[[nodiscard]] constexpr int joint_sum(int n1, int n2) {
  return (n1 == Eigen::Dynamic || n2 == Eigen::Dynamic) ? Eigen::Dynamic : n1 + n2;
}

/// ∂M/∂q: 8 rows (motor coefficients), N columns (joints).
template <class T, int N>
using MotorJacobian = Eigen::Matrix<T, 8, N>;

/// ∂X/∂q for a multivector of blade set Mk: one row per blade of Mk.
template <class T, Mask Mk, int N>
using MultivectorJacobian = Eigen::Matrix<T, mask_size(Mk), N>;

/// What the CDTS needs from one arm at one configuration: its end-effector motor in the world
/// frame and the motor's analytic Jacobian (paper eq. 4–5). Any chain can fill it.
/// Invariant: `motor` is a unit motor (M M̃ = 1) and every column of `jacobian` is tangent to the
/// unit motors at `motor` (true for the derivative of any chain's FK).
template <class T, int N>
struct ArmKinematics {
  Motor<T> motor;
  MotorJacobian<T, N> jacobian;

  /// Number of joints (columns of the Jacobian).
  [[nodiscard]] Eigen::Index joints() const { return jacobian.cols(); }
};

/// Which logarithm the half relative motor M_{r/2} = exp(½ log M_r) of the absolute motor is
/// taken in (paper eq. 8), and which one the motor-target residual of eq. 15 uses.
enum class Chart : unsigned char {
  /// exp(B_t) exp(B_r): half the rotation angle about the origin, then half the translation.
  /// The absolute position is the exact midpoint of the two end effectors (the DQ-CDTS meaning).
  decoupled,
  /// The screw logarithm: M_{r/2} M_{r/2} = ±M_r, a constant-twist half motion.
  screw,
};

/// Which motor of the two-arm system a residual or a primitive is moved by.
enum class Motion : unsigned char {
  arm1,      ///< M1, arm 1's end effector in the world
  arm2,      ///< M2
  relative,  ///< M_r = M̃2 M1 (eq. 6), frame 1 in frame 2
  absolute,  ///< M_a = M2 M_{r/2} (eq. 8), in the world
};

}  // namespace conga::cdts
