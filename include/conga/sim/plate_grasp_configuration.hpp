#pragma once
/// The start of experiment D: both hands pointing down (the orientation of the Panda's "ready"
/// pose), holding the plate at its two short edges, solved by inverse kinematics (eq. 15 on each
/// arm's motor, Levenberg–Marquardt within the joint limits). Compiled in the conga::sim library
/// (src/sim/plate_grasp_configuration.cpp).
#include <Eigen/Core>
#include <numbers>

#include "conga/sim/plant.hpp"

namespace conga::robots {
template <typename T, int N1, int N2>
struct DualArmRig;
}  // namespace conga::robots

namespace conga::sim {

/// The Panda's "ready" configuration (both arms): hand pointing down.
[[nodiscard]] inline DualVector dual_panda_ready() {
  constexpr double pi = std::numbers::pi;
  Eigen::Matrix<double, 7, 1> ready;
  ready << 0.0, -pi / 4, 0.0, -3 * pi / 4, 0.0, pi / 2, pi / 4;
  DualVector q;
  q << ready, ready;
  return q;
}

/// Joint values that put the TCPs at center ∓ (0, half_span, 0), both with the ready pose's
/// orientation. Throws std::runtime_error if the solve does not converge (unreachable).
[[nodiscard]] DualVector plate_grasp_configuration(
    const robots::DualArmRig<double, 7, 7>& rig,
    const Eigen::Vector3d& center = Eigen::Vector3d(0.45, 0.0, 1.15),
    double half_span = 0.3);

}  // namespace conga::sim
