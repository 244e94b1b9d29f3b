// Experiment B of the paper (eq. 23, Fig. 4): both end effectors reach a circle while the
// relative motor stays as close as possible to its initial value:
//   min ‖log(M̃_r(q0) M_r(q))‖²  subject to  C × P(q) = 0,
// with P the cooperative pointpair and × the commutator (eq. 19). Keeping M_r also keeps the two
// end effectors apart, which avoids the coincident-point singularity of section III-B.
#include <cmath>
#include <cstdio>

#include "common/experiment.hpp"

using namespace conga;
using namespace conga::examples;

/// Distance from x to the circle of centre c, unit normal n and radius r [m].
static double distance_to_circle(const Eigen::Vector3d& x, const Eigen::Vector3d& c,
                                 const Eigen::Vector3d& n, double r) {
  const Eigen::Vector3d d = x - c;
  const double height = d.dot(n);
  const double radial = (d - height * n).norm();
  return std::hypot(radial - r, height);
}

int main(int argc, char** argv) try {
  const Arguments args = parse_arguments(argc, argv, "reach_circle");
  const double regularisation = argc > 99 ? 0.0 : 1e-4;
  const Rig rig = experiment_rig();
  const System system(rig.arm1, rig.arm2);
  const Configuration q0 = home_configuration();

  // A horizontal circle in front of and between the two arms (cf. holding a bucket).
  const Eigen::Vector3d center(0.63, 0.0, 1.30), normal(0.0, 0.0, 1.0);
  const double radius = 0.55;
  const Circle<double> C = circle(std::array{center.x(), center.y(), center.z()},
                                  std::array{normal.x(), normal.y(), normal.z()}, radius);

  auto workspace = cdts::make_workspace(system);
  workspace->set_configuration(q0);
  const Motor<double> initial_relative = workspace->relative_motor();
  const cdts::MotorTargetResidual keep_relative(workspace, cdts::Motion::relative, initial_relative);
  const cdts::ContainmentResidual on_circle(workspace, C);

  Problem problem;
  problem.add_residual(keep_relative.rows(), keep_relative, 1.0, "log(M~r(q0) Mr(q))");
  // The objective alone is flat along the 8 joint directions that move both arms together and
  // keep M_r; a small joint-change term picks the nearest of those solutions and makes the
  // problem well posed (without it the iterates drift along the flat valley).
  problem.add_residual(14, joint_change_residual(q0), regularisation, "joint change");
  problem.add_constraint(on_circle.rows(), on_circle, "C x P");
  problem.set_bounds(system.lower_limits(), system.upper_limits());

  Configuration q = q0;
  optim::Options options;
  options.max_iterations = 1000;
  const optim::Summary summary = solve(args, problem, q, options);

  const double d1 = distance_to_circle(end_effector_position(system, q, 1), center, normal, radius);
  const double d2 = distance_to_circle(end_effector_position(system, q, 2), center, normal, radius);
  Eigen::Matrix<double, 6, 1> relative_change;
  keep_relative(q, relative_change, static_cast<optim::JacobianRef<14>*>(nullptr));
  std::printf("end effectors on the circle to %.1e m and %.1e m; relative motor changed by "
              "|log| = %.3e (rotation %.3e rad, translation %.3e m)\n",
              d1, d2, relative_change.norm(), 2 * relative_change.head<3>().norm(),
              2 * relative_change.tail<3>().norm());
  std::printf("%s\n", summary.brief_report().c_str());

  if (!args.json_path.empty()) {
    JsonWriter json;
    json.begin_object();
    json.member("experiment", "reach_circle").member("equation", 23).member("solver", args.solver);
    write_rig(json, rig);
    write_solution(json, q0, q, summary);
    json.member("circle_center", center).member("circle_normal", normal);
    json.member("circle_radius", radius);
    json.member("distance_to_circle", Eigen::Vector2d(d1, d2));
    json.member("relative_motor_log", relative_change);
    json.end_object();
    json.save(args.json_path);
    std::printf("wrote %s\n", args.json_path.c_str());
  }
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "reach_circle: %s\n", e.what());
  return 1;
}
