// Fig. 2 (examples/experiments/reach_plane.hpp): individually and cooperatively, both end
// effectors end on the plane, and the two solutions differ; with both solvers, whose final costs
// agree (these two problems are unconstrained least squares); recomputed from the JSON.
#include <gtest/gtest.h>

#include <cmath>

#include "examples/example_runner.hpp"

namespace {

using namespace conga;
using namespace conga::test;

// Bound on how much the two solutions must differ: ‖q_individual − q_cooperative‖₂ > 0.05 rad.
// Both solvers converge to 1e-9 rad or better, so rounding cannot produce 0.05 rad; over every
// damping setting tried (Marquardt floor 1e-6 … 1, λ₀ 1e-4 … 1, both solvers) the difference was
// 0.12 – 3.3 rad (docs/experiments.md), so 0.05 is well below what the claim means.
constexpr double min_joint_difference = 0.05;

void expect_reach_plane_claim(const json& result, const std::string& solver) {
  ASSERT_TRUE(result.is_object());
  EXPECT_EQ(result.at("experiment"), "reach_plane");
  const JsonRig rig(result.at("rig"));
  const Eigen::Vector3d normal = vector3(result.at("plane").at("normal"));
  const double distance = result.at("plane").at("distance").get<double>();
  ASSERT_NEAR(normal.norm(), 1.0, 1e-12);
  Eigen::Matrix<double, 14, 1> q[2];
  int index = 0;
  for (const char* name : {"individual", "cooperative"}) {
    const std::string what = solver + ", " + name;
    const json& s = result.at(name);
    expect_valid_solution(s, rig, what);
    const Joints q1 = joints(s.at("q1")), q2 = joints(s.at("q2"));
    for (int k = 1; k <= 2; ++k) {
      const Joints& qk = k == 1 ? q1 : q2;
      const Joints qk_0 = joints(s.at(k == 1 ? "q1_initial" : "q2_initial"));
      EXPECT_GT(std::abs(normal.dot(rig.position(k, qk_0)) - distance), 0.05)
          << what << ": arm " << k << " starts on the plane";
      EXPECT_LE(std::abs(normal.dot(rig.position(k, qk)) - distance), 1e-6)
          << what << ": arm " << k;
    }
    EXPECT_EQ(s.at("status"), "converged") << what;
    q[index++] << q1, q2;
  }
  const double difference = (q[0] - q[1]).norm();
  EXPECT_GT(difference, min_joint_difference) << solver;
  EXPECT_NEAR(result.at("joint_space_difference").get<double>(), difference, 1e-12);
}

TEST(ReachPlaneProgram, LevenbergMarquardtBothReachTheSolutionsDiffer) {
  const auto dir = scratch_directory("reach_plane_lm");
  ProgramRun run;
  const json result = run_example(CONGA_REACH_PLANE_PROGRAM, "lm", dir, &run);
  expect_reach_plane_claim(result, "lm");
  EXPECT_EQ(run.exit_code, 0) << run.output;
}

TEST(ReachPlaneProgram, CeresReachesTheSameClaimAndTheSameCosts) {
  if (!CONGA_TEST_HAVE_CERES) GTEST_SKIP() << "conga::ceres was not built";
  const auto dir = scratch_directory("reach_plane_ceres");
  ProgramRun run;
  const json lm = run_example(CONGA_REACH_PLANE_PROGRAM, "lm", dir);
  const json ceres = run_example(CONGA_REACH_PLANE_PROGRAM, "ceres", dir, &run);
  expect_reach_plane_claim(ceres, "ceres");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  for (const char* name : {"individual", "cooperative"}) {
    const double a = lm.at(name).at("final_cost").get<double>();
    const double b = ceres.at(name).at("final_cost").get<double>();
    EXPECT_NEAR(a, b, 1e-10) << name;
  }
}

}  // namespace
