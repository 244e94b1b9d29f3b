// Fig. 2 of the paper: two Pandas reach a plane, once individually (the residuals Π ∧ X1 and
// Π ∧ X2 stacked) and once cooperatively (Π × P with the cooperative pointpair, eq. 19), from the
// same start and with the same solver. Both put both end effectors on the plane, but the
// solutions differ: through P, each arm's Jacobian depends on where the other one is.
#include <cmath>
#include <cstdio>

#include "common/experiment.hpp"

using namespace conga;
using namespace conga::examples;

struct Result {
  Configuration q;
  optim::Summary summary;
  double distance1 = 0, distance2 = 0;  ///< end effectors' distances from the plane [m]
};

int main(int argc, char** argv) try {
  const Arguments args = parse_arguments(argc, argv, "reach_plane");
  const Rig rig = experiment_rig();
  const System system(rig.arm1, rig.arm2);
  const Configuration q0 = home_configuration();

  // A plane tilted towards the robots, below their home end-effector height: n·x = d.
  const Eigen::Vector3d normal = Eigen::Vector3d(0.25, 0.1, 1.0).normalized();
  const double distance = normal.dot(Eigen::Vector3d(0.45, 0.0, 1.25));
  const Plane<double> plane_opns =
      plane(std::array{normal.x(), normal.y(), normal.z()}, distance);
  const auto plane_distance = [&](const Eigen::Vector3d& x) { return normal.dot(x) - distance; };

  auto solve_case = [&](bool cooperative) {
    auto workspace = cdts::make_workspace(system);
    Problem problem;
    const cdts::PrimitiveReachingResidual arm1_on_plane(workspace, cdts::Motion::arm1, plane_opns,
                                                        origin<double>());
    const cdts::PrimitiveReachingResidual arm2_on_plane(workspace, cdts::Motion::arm2, plane_opns,
                                                        origin<double>());
    const cdts::ContainmentResidual pair_on_plane(workspace, plane_opns);
    if (cooperative) {
      problem.add_residual(pair_on_plane.rows(), pair_on_plane, 1.0, "plane x P");
    } else {
      problem.add_residual(arm1_on_plane.rows(), arm1_on_plane, 1.0, "plane ^ X1");
      problem.add_residual(arm2_on_plane.rows(), arm2_on_plane, 1.0, "plane ^ X2");
    }
    problem.set_bounds(system.lower_limits(), system.upper_limits());
    Result result{q0, {}};
    result.summary = solve(args, problem, result.q);
    result.distance1 = plane_distance(end_effector_position(system, result.q, 1));
    result.distance2 = plane_distance(end_effector_position(system, result.q, 2));
    std::printf("%-11s: end effectors %.1e m and %.1e m from the plane. %s\n",
                cooperative ? "cooperative" : "individual", std::abs(result.distance1),
                std::abs(result.distance2), result.summary.brief_report().c_str());
    return result;
  };

  const Result individual = solve_case(false);
  const Result cooperative = solve_case(true);
  const double difference = (individual.q - cooperative.q).norm();
  std::printf("the two solutions differ by %.3f rad in joint space (2-norm)\n", difference);

  if (!args.json_path.empty()) {
    JsonWriter json;
    json.begin_object();
    json.member("experiment", "reach_plane").member("equation", 19).member("solver", args.solver);
    write_rig(json, rig);
    json.key("plane").begin_object().member("normal", normal).member("distance", distance).end_object();
    for (const auto& [name, result] : {std::pair{"individual", &individual},
                                       std::pair{"cooperative", &cooperative}}) {
      json.key(name).begin_object();
      write_solution(json, q0, result->q, result->summary);
      json.member("plane_distance", Eigen::Vector2d(result->distance1, result->distance2));
      json.end_object();
    }
    json.member("joint_space_difference", difference);
    json.end_object();
    json.save(args.json_path);
    std::printf("wrote %s\n", args.json_path.c_str());
  }
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "reach_plane: %s\n", e.what());
  return 1;
}
