// Experiment B of the paper (eq. 23, Fig. 4): both end effectors reach a circle while the relative
// motor stays close to its initial value. See reach_circle.hpp.
//   reach_circle [--json PATH] [--png PATH] [--solver lm|ceres]
// Exit status: 0 claim holds, 2 claim not met, 3 picture not written, 1 error.
#include <cstdio>

#include "experiments/reach_circle.hpp"

using namespace conga::examples;

int main(int argc, char** argv) try {
  const Arguments args = parse_arguments(argc, argv, "reach_circle");
  const Rig rig = experiment_rig();
  const ReachCircleExperiment experiment = run_reach_circle(rig, parse_solver_backend(args.solver));
  print_reach_circle(experiment);
  if (!args.json_path.empty()) {
    write_reach_circle_json(experiment, rig, args.json_path);
    std::printf("wrote %s\n", args.json_path.c_str());
  }
  if (!args.png_path.empty() && !save_reach_circle_figure(args.png_path, rig, experiment)) return 3;
  return experiment.claims_hold() ? 0 : 2;
} catch (const std::exception& e) {
  std::fprintf(stderr, "reach_circle: %s\n", e.what());
  return 1;
}
