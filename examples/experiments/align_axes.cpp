// Experiment C of the paper (eq. 24 and 25, Fig. 5): the end effectors' x axes become one line;
// the absolute frame's z axis becomes vertical. See align_axes.hpp.
//   align_axes [--json PATH] [--png PATH] [--solver lm|ceres]
// Exit status: 0 claim holds, 2 claim not met, 3 picture not written, 1 error.
#include <cstdio>

#include "experiments/align_axes.hpp"

using namespace conga::examples;

int main(int argc, char** argv) try {
  const Arguments args = parse_arguments(argc, argv, "align_axes");
  const Rig rig = experiment_rig();
  const AlignAxesExperiment experiment = run_align_axes(rig, parse_solver_backend(args.solver));
  print_align_axes(experiment);
  if (!args.json_path.empty()) {
    write_align_axes_json(experiment, rig, args.json_path);
    std::printf("wrote %s\n", args.json_path.c_str());
  }
  if (!args.png_path.empty() && !save_align_axes_figure(args.png_path, rig, experiment)) return 3;
  return experiment.claims_hold() ? 0 : 2;
} catch (const std::exception& e) {
  std::fprintf(stderr, "align_axes: %s\n", e.what());
  return 1;
}
