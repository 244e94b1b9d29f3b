// Experiment A of the paper (eq. 22, Fig. 3): two Pandas reach for a single point through the
// cooperative pointpair. The residual X_t ∧ X1 ∧ X2 vanishes when either end effector is at the
// target, so the problem itself decides which arm reaches. Posed as the smallest joint change
// subject to that residual (the pattern of eq. 23), the arm closer to the target moves and the
// other stays where it was. Both targets are solved from home.
#include <cstdio>

#include "common/experiment.hpp"

using namespace conga;
using namespace conga::examples;

struct Run {
  Eigen::Vector3d target;
  Configuration q;
  optim::Summary summary;
  int reaching_arm = 0;
  double reach_error = 0;     ///< |reaching end effector − target| [m]
  double other_arm_motion = 0;  ///< ‖Δq‖∞ of the other arm [rad]
};

int main(int argc, char** argv) try {
  const Arguments args = parse_arguments(argc, argv, "reach_point");
  const Rig rig = experiment_rig();
  const System system(rig.arm1, rig.arm2);
  const Configuration q0 = home_configuration();

  // One target in front of each arm (the arms stand at y = ∓0.5 on the table top, z = 1).
  const Eigen::Vector3d targets[2] = {{0.45, -0.30, 1.30}, {0.40, 0.65, 1.20}};

  std::vector<Run> runs;
  for (const Eigen::Vector3d& target : targets) {
    auto workspace = cdts::make_workspace(system);
    const cdts::CooperativeReachingResidual reach(workspace, point(target));
    Problem problem;
    problem.add_residual(14, joint_change_residual(q0), 1.0, "joint change");
    problem.add_constraint(reach.rows(), reach, "X_target ^ P");
    problem.set_bounds(system.lower_limits(), system.upper_limits());

    Run run{target, q0, {}};
    run.summary = solve(args, problem, run.q);
    const double d1 = (end_effector_position(system, run.q, 1) - target).norm();
    const double d2 = (end_effector_position(system, run.q, 2) - target).norm();
    run.reaching_arm = d1 <= d2 ? 1 : 2;
    run.reach_error = std::min(d1, d2);
    run.other_arm_motion = run.reaching_arm == 1
                               ? (run.q.tail<7>() - q0.tail<7>()).cwiseAbs().maxCoeff()
                               : (run.q.head<7>() - q0.head<7>()).cwiseAbs().maxCoeff();
    std::printf("target (%.2f, %.2f, %.2f): arm %d reaches it to %.1e m; the other arm moves "
                "%.1e rad. %s\n",
                target.x(), target.y(), target.z(), run.reaching_arm, run.reach_error,
                run.other_arm_motion, run.summary.brief_report().c_str());
    runs.push_back(run);
  }

  if (!args.json_path.empty()) {
    JsonWriter json;
    json.begin_object();
    json.member("experiment", "reach_point").member("equation", 22).member("solver", args.solver);
    write_rig(json, rig);
    json.key("runs").begin_array();
    for (const Run& run : runs) {
      json.begin_object();
      write_solution(json, q0, run.q, run.summary);
      json.member("target", run.target);
      json.member("reaching_arm", run.reaching_arm);
      json.member("reach_error", run.reach_error);
      json.member("other_arm_motion", run.other_arm_motion);
      json.end_object();
    }
    json.end_array().end_object();
    json.save(args.json_path);
    std::printf("wrote %s\n", args.json_path.c_str());
  }
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "reach_point: %s\n", e.what());
  return 1;
}
