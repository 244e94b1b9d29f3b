// The start of experiment D by inverse kinematics
// (include/conga/sim/plate_grasp_configuration.hpp).
#include "conga/sim/plate_grasp_configuration.hpp"

#include <stdexcept>
#include <string>

#include "conga/algebra.hpp"
#include "conga/cdts/dual_arm.hpp"
#include "conga/cdts/motor_target_residual.hpp"
#include "conga/optim/problem.hpp"
#include "conga/optim/solver.hpp"
#include "conga/robots/dual_panda_rig.hpp"

namespace conga::sim {

DualVector plate_grasp_configuration(const robots::DualArmRig<double, 7, 7>& rig,
                                     const Eigen::Vector3d& center,
                                     double half_span) {
  const cdts::DualArm<double, 7, 7> system(rig.arm1, rig.arm2);
  auto ws = cdts::make_workspace(system);
  const DualVector q_ready = dual_panda_ready();
  ws->set_configuration(q_ready);
  const auto with_position = [](const Motor<double>& M, const Eigen::Vector3d& p) {
    const auto at = position(apply(M, point(0.0, 0.0, 0.0)));
    return Motor<double>(translator(p.x() - at[0], p.y() - at[1], p.z() - at[2]) * M);
  };
  const Motor<double> M1 = with_position(ws->motor1(), center - Eigen::Vector3d(0, half_span, 0));
  const Motor<double> M2 = with_position(ws->motor2(), center + Eigen::Vector3d(0, half_span, 0));
  optim::Problem<14> problem;
  const cdts::MotorTargetResidual hand1(ws, cdts::Motion::arm1, M1);
  const cdts::MotorTargetResidual hand2(ws, cdts::Motion::arm2, M2);
  problem.add_residual(hand1.rows(), hand1, 1.0, "hand 1");
  problem.add_residual(hand2.rows(), hand2, 1.0, "hand 2");
  problem.set_bounds(system.lower_limits(), system.upper_limits());
  optim::Vector<14> q = q_ready;
  optim::Solver<14> solver;
  const optim::Summary summary = solver.solve(problem, q);
  if (!summary.success() || summary.final_cost > 1e-20)
    throw std::runtime_error("conga::sim::plate_grasp_configuration: no grasp configuration (" +
                             summary.brief_report() + ")");
  return q;
}

}  // namespace conga::sim
