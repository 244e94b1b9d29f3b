// Experiment C of the paper (Fig. 5): aligning axes fixed in the end effectors.
//  - eq. 24: E = M1 L1 M̃1 × M2 L2 M̃2 with L1 = L2 the x axis of the end-effector frame
//    (e0 ∧ (e0 + e1 + ½e∞) ∧ e∞): the two x axes become one line;
//  - eq. 25: E = T_a L T̃_a × M_a L M̃_a with L the z axis: the absolute frame's z axis becomes
//    vertical (started from a pose where it is tilted).
// Each is posed as the smallest joint change that makes E vanish (eq. 23 pattern).
#include <cmath>
#include <cstdio>

#include "common/experiment.hpp"

using namespace conga;
using namespace conga::examples;

struct LineReport {
  Eigen::Vector3d point, direction;
};
static LineReport describe(const Line<double>& L) {
  return {to_vector(closest_point_to_origin(L)), to_vector(direction(L))};
}
/// Angle between two lines' directions (either orientation) [rad].
static double angle_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), std::abs(a.dot(b)));
}
/// Distance of the point p from the line through x with unit direction d [m].
static double distance_from_line(const Eigen::Vector3d& p, const Eigen::Vector3d& x,
                                 const Eigen::Vector3d& d) {
  return (p - x - (p - x).dot(d) * d).norm();
}

int main(int argc, char** argv) try {
  const Arguments args = parse_arguments(argc, argv, "align_axes");
  const Rig rig = experiment_rig();
  const System system(rig.arm1, rig.arm2);
  const Line<double> x_axis = line(std::array{0.0, 0.0, 0.0}, std::array{1.0, 0.0, 0.0});
  const Line<double> z_axis = line(std::array{0.0, 0.0, 0.0}, std::array{0.0, 0.0, 1.0});

  JsonWriter json;
  json.begin_object();
  json.member("experiment", "align_axes").member("solver", args.solver);
  write_rig(json, rig);
  json.key("runs").begin_array();
  int failures = 0;

  {  // eq. 24 from home
    const Configuration q0 = home_configuration();
    auto workspace = cdts::make_workspace(system);
    const cdts::LineAlignmentResidual align(workspace, x_axis, x_axis);
    Problem problem;
    problem.add_residual(14, joint_change_residual(q0), 1.0, "joint change");
    problem.add_constraint(align.rows(), align, "M1 L1 M1~ x M2 L2 M2~");
    problem.set_bounds(system.lower_limits(), system.upper_limits());
    Configuration q = q0;
    const optim::Summary summary = solve(args, problem, q);
    workspace->set_configuration(q);
    const LineReport l1 = describe(apply(workspace->motor1(), x_axis));
    const LineReport l2 = describe(apply(workspace->motor2(), x_axis));
    const double angle = angle_between(l1.direction, l2.direction);
    const double distance = distance_from_line(l2.point, l1.point, l1.direction);
    std::printf("eq. 24: the two x axes are %.1e rad and %.1e m apart. %s\n", angle, distance,
                summary.brief_report().c_str());
    failures += summary.status != optim::Status::converged;
    json.begin_object().member("equation", 24);
    write_solution(json, q0, q, summary);
    json.key("line1").begin_object().member("point", l1.point).member("direction", l1.direction).end_object();
    json.key("line2").begin_object().member("point", l2.point).member("direction", l2.direction).end_object();
    json.member("angle", angle).member("distance", distance);
    json.end_object();
  }

  {  // eq. 25 from a pose whose absolute frame is tilted
    Configuration q0 = home_configuration();
    q0(5) += 0.35;   // arm 1, joint 6
    q0(12) -= 0.25;  // arm 2, joint 6
    q0(4) += 0.30;   // arm 1, joint 5
    auto workspace = cdts::make_workspace(system);
    workspace->set_configuration(q0);
    const double initial_tilt = angle_between(
        to_vector(direction(apply(workspace->absolute_motor(), z_axis))), Eigen::Vector3d::UnitZ());
    const cdts::AbsoluteLineResidual level(workspace, z_axis);
    Problem problem;
    problem.add_residual(14, joint_change_residual(q0), 1.0, "joint change");
    problem.add_constraint(level.rows(), level, "Ta L Ta~ x Ma L Ma~");
    problem.set_bounds(system.lower_limits(), system.upper_limits());
    Configuration q = q0;
    const optim::Summary summary = solve(args, problem, q);
    workspace->set_configuration(q);
    const LineReport absolute_z = describe(apply(workspace->absolute_motor(), z_axis));
    const double tilt = angle_between(absolute_z.direction, Eigen::Vector3d::UnitZ());
    std::printf("eq. 25: the absolute z axis is tilted %.1e rad from vertical (was %.3f). %s\n",
                tilt, initial_tilt, summary.brief_report().c_str());
    failures += summary.status != optim::Status::converged;
    json.begin_object().member("equation", 25);
    write_solution(json, q0, q, summary);
    json.key("absolute_z_axis").begin_object().member("point", absolute_z.point).member("direction", absolute_z.direction).end_object();
    json.member("initial_tilt", initial_tilt).member("tilt", tilt);
    json.end_object();
  }

  json.end_array().end_object();
  if (!args.json_path.empty()) {
    json.save(args.json_path);
    std::printf("wrote %s\n", args.json_path.c_str());
  }
  return failures == 0 ? 0 : 2;
} catch (const std::exception& e) {
  std::fprintf(stderr, "align_axes: %s\n", e.what());
  return 1;
}
