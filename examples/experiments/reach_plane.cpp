// Fig. 2 of the paper: two Pandas reach a plane individually and cooperatively, from the same
// start; both solutions reach it and differ. See reach_plane.hpp.
//   reach_plane [--json PATH] [--png PATH] [--solver lm|ceres]
// Exit status: 0 claim holds, 2 claim not met, 3 picture not written, 1 error.
#include <cstdio>

#include "experiments/reach_plane.hpp"

using namespace conga::examples;

int main(int argc, char** argv) try {
  const Arguments args = parse_arguments(argc, argv, "reach_plane");
  const Rig rig = experiment_rig();
  const ReachPlaneExperiment experiment = run_reach_plane(rig, parse_solver_backend(args.solver));
  print_reach_plane(experiment);
  if (!args.json_path.empty()) {
    write_reach_plane_json(experiment, rig, args.json_path);
    std::printf("wrote %s\n", args.json_path.c_str());
  }
  if (!args.png_path.empty() && !save_reach_plane_figure(args.png_path, rig, experiment)) return 3;
  return experiment.claims_hold() ? 0 : 2;
} catch (const std::exception& e) {
  std::fprintf(stderr, "reach_plane: %s\n", e.what());
  return 1;
}
