// conga's demo: the inverse-kinematics experiments of the paper (section IV and Fig. 2) on two
// Franka Emika Pandas, each with the claim it demonstrates, the numbers that show it, and its
// picture. Runs without a display (off-screen OSMesa rendering); without the renderer it still
// prints the numbers.
//
//   conga_demo [OUTPUT_DIR] [--solver lm|ceres]     (default: ./conga-demo-output)
// Exit status: 0 every claim holds (and the pictures were written, or conga was built without the
// renderer), 2 a claim was not met, 3 the pictures could not be written, 1 error.
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "experiments/align_axes.hpp"
#include "experiments/reach_circle.hpp"
#include "experiments/reach_plane.hpp"
#include "experiments/reach_point.hpp"

using namespace conga::examples;
namespace fs = std::filesystem;

namespace {

struct DemoArguments {
  fs::path output = "conga-demo-output";
  SolverBackend solver = SolverBackend::lm;
};

DemoArguments parse_demo_arguments(int argc, char** argv) {
  DemoArguments a;
  bool have_output = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--solver" && i + 1 < argc) {
      a.solver = parse_solver_backend(argv[++i]);
    } else if (arg == "--help" || arg == "-h") {
      std::printf("usage: conga_demo [OUTPUT_DIR] [--solver lm|ceres]\n");
      std::exit(0);
    } else if (!arg.empty() && arg[0] != '-' && !have_output) {
      a.output = arg;
      have_output = true;
    } else {
      throw std::invalid_argument("unexpected argument '" + arg +
                                  "' (usage: conga_demo [OUTPUT_DIR] [--solver lm|ceres])");
    }
  }
  return a;
}

void heading(const char* title, const char* claim) {
  std::printf("\n%s\n  Claim: %s\n", title, claim);
}

}  // namespace

int main(int argc, char** argv) try {
  const DemoArguments args = parse_demo_arguments(argc, argv);
  const Rig rig = experiment_rig();
  std::printf(
      "conga demo: two Franka Emika Pandas on a table, posed as in the paper's "
      "experiments;\nevery task is a residual of the cooperative dual-task space "
      "(conformal geometric algebra)\nsolved from the home configuration by %s.\n",
      args.solver == SolverBackend::ceres ? "the Ceres back-end"
                                          : "conga's Levenberg-Marquardt solver");

  heading("A. Reaching a point (eq. 22, Fig. 3)",
          "one residual X_t ^ X1 ^ X2 for both arms; the closer arm reaches the target, the other "
          "stays put.");
  const ReachPointExperiment point_result = run_reach_point(rig, args.solver);
  print_reach_point(point_result, "  ");

  heading("B. Reaching a circle (eq. 23, Fig. 4)",
          "both end effectors on the circle (C x P = 0) while the relative motor keeps its "
          "initial value.");
  const ReachCircleExperiment circle_result = run_reach_circle(rig, args.solver);
  print_reach_circle(circle_result, "  ");

  heading("C. Aligning axes (eq. 24 and 25, Fig. 5)",
          "the two end-effector x axes become one line; the absolute frame's z axis becomes "
          "vertical.");
  const AlignAxesExperiment align_result = run_align_axes(rig, args.solver);
  print_align_axes(align_result, "  ");

  heading("D. Reaching a plane, individually and cooperatively (Fig. 2)",
          "both formulations put both end effectors on the plane, but the cooperative pointpair "
          "couples the arms, so the solutions differ.");
  const ReachPlaneExperiment plane_result = run_reach_plane(rig, args.solver);
  print_reach_plane(plane_result, "  ");

  const int claims_not_met = !point_result.claims_hold() + !circle_result.claims_hold() +
                             !align_result.claims_hold() + !plane_result.claims_hold();

  std::printf("\nPictures: ");
  bool pictures_failed = false;
#if defined(CONGA_EXAMPLES_HAVE_RENDER)
  try {
    fs::create_directories(args.output);
    const fs::path folder = fs::absolute(args.output);
    conga::render::Renderer renderer = make_figure_renderer();
    const std::vector<std::pair<std::string, std::vector<Panel>>> figures = {
        {"reach_point.png", reach_point_panels(rig, point_result)},
        {"reach_circle.png", reach_circle_panels(rig, circle_result)},
        {"align_axes.png", align_axes_panels(rig, align_result)},
        {"reach_plane.png", reach_plane_panels(rig, plane_result)}};
    for (const auto& [name, panels] : figures)
      write_figure(renderer, panels, (folder / name).string(), name.c_str());
    std::printf("wrote");
    for (const auto& figure : figures) std::printf(" %s", figure.first.c_str());
    std::printf(
        "\n  into %s\n  (white: initial arms, grey: final, green/blue: individual/"
        "cooperative solution, red: target point and plane, orange: circle, teal: "
        "lines)\n",
        folder.string().c_str());
  } catch (const std::exception& e) {
    std::printf("not written: %s\n", e.what());
    std::fprintf(stderr, "conga_demo: pictures not written: %s\n", e.what());
    pictures_failed = true;
  }
#else
  std::printf("not written: %s\n", no_renderer_message());
#endif

  if (claims_not_met == 0)
    std::printf("\nAll four claims hold.\n");
  else
    std::printf("\n%d of the four claims NOT met (see above).\n", claims_not_met);
  if (claims_not_met != 0) return 2;
  return pictures_failed ? 3 : 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "conga_demo: %s\n", e.what());
  return 1;
}
