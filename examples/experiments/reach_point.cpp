// Experiment A of the paper (eq. 22, Fig. 3): two Pandas reach for a single point through the
// cooperative pointpair; the closer arm reaches, the other stays. See reach_point.hpp.
//   reach_point [--json PATH] [--png PATH] [--solver lm|ceres]
// Exit status: 0 claim holds, 2 claim not met, 3 picture not written, 1 error.
#include <cstdio>

#include "experiments/reach_point.hpp"

using namespace conga::examples;

int main(int argc, char** argv) try {
  const Arguments args = parse_arguments(argc, argv, "reach_point");
  const Rig rig = experiment_rig();
  const ReachPointExperiment experiment = run_reach_point(rig, parse_solver_backend(args.solver));
  print_reach_point(experiment);
  if (!args.json_path.empty()) {
    write_reach_point_json(experiment, rig, args.json_path);
    std::printf("wrote %s\n", args.json_path.c_str());
  }
  if (!args.png_path.empty() && !save_reach_point_figure(args.png_path, rig, experiment)) return 3;
  return experiment.claims_hold() ? 0 : 2;
} catch (const std::exception& e) {
  std::fprintf(stderr, "reach_point: %s\n", e.what());
  return 1;
}
