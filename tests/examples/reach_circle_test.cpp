// Experiment B (examples/experiments/reach_circle.hpp, eq. 23, Fig. 4): both end effectors on the
// circle, the relative pose unchanged, with both solvers; recomputed from the program's JSON.
#include <gtest/gtest.h>

#include <cmath>

#include "examples/example_runner.hpp"

namespace {

using namespace conga;
using namespace conga::test;

double distance_to_circle(const Eigen::Vector3d& x,
                          const Eigen::Vector3d& center,
                          const Eigen::Vector3d& normal,
                          double radius) {
  const Eigen::Vector3d d = x - center;
  const double height = d.dot(normal);
  return std::hypot((d - height * normal).norm() - radius, height);
}

/// Pose of end effector 1 seen from end effector 2: T2⁻¹ T1 (the relative motor M̃2 M1).
Eigen::Isometry3d relative_pose(const JsonRig& rig, const Joints& q1, const Joints& q2) {
  return rig.pose(2, q2).inverse() * rig.pose(1, q1);
}

void expect_reach_circle_claim(const json& result, const std::string& solver) {
  ASSERT_TRUE(result.is_object());
  EXPECT_EQ(result.at("experiment"), "reach_circle");
  const JsonRig rig(result.at("rig"));
  expect_valid_solution(result, rig, solver);
  const Eigen::Vector3d center = vector3(result.at("circle_center"));
  const Eigen::Vector3d normal = vector3(result.at("circle_normal")).normalized();
  const double radius = result.at("circle_radius").get<double>();
  const Joints q1 = joints(result.at("q1")), q2 = joints(result.at("q2"));
  const Joints q1_0 = joints(result.at("q1_initial")), q2_0 = joints(result.at("q2_initial"));

  for (int k = 1; k <= 2; ++k) {
    const double start =
        distance_to_circle(rig.position(k, k == 1 ? q1_0 : q2_0), center, normal, radius);
    const double end =
        distance_to_circle(rig.position(k, k == 1 ? q1 : q2), center, normal, radius);
    EXPECT_GT(start, 0.05) << "arm " << k << " starts on the circle: nothing to show";
    EXPECT_LE(end, 1e-6) << solver << ": arm " << k;
  }
  // The relative pose is kept: rotation and translation of T_r(q0)⁻¹ T_r(q).
  const Eigen::Isometry3d change =
      relative_pose(rig, q1_0, q2_0).inverse() * relative_pose(rig, q1, q2);
  const double rotation = Eigen::AngleAxisd(change.linear()).angle();
  const double translation = change.translation().norm();
  EXPECT_LE(rotation, 1e-6) << solver;
  EXPECT_LE(translation, 1e-6) << solver;
  EXPECT_NEAR(result.at("relative_rotation").get<double>(), rotation, 1e-9);
  EXPECT_NEAR(result.at("relative_translation").get<double>(), translation, 1e-9);
  // ... while the arms really moved (both ends travel ≥ 5 cm).
  EXPECT_GT((q1 - q1_0).cwiseAbs().maxCoeff(), 0.05);
  EXPECT_GT((q2 - q2_0).cwiseAbs().maxCoeff(), 0.05);
  EXPECT_EQ(result.at("status"), "converged") << solver;
}

TEST(ReachCircleProgram, LevenbergMarquardtReachesTheCircleKeepingTheRelativePose) {
  const auto dir = scratch_directory("reach_circle_lm");
  ProgramRun run;
  const json result = run_example(CONGA_REACH_CIRCLE_PROGRAM, "lm", dir, &run);
  expect_reach_circle_claim(result, "lm");
  EXPECT_EQ(run.exit_code, 0) << run.output;
}

TEST(ReachCircleProgram, CeresReachesTheSameClaim) {
  if (!CONGA_TEST_HAVE_CERES) GTEST_SKIP() << "conga::ceres was not built";
  const auto dir = scratch_directory("reach_circle_ceres");
  ProgramRun run;
  const json result = run_example(CONGA_REACH_CIRCLE_PROGRAM, "ceres", dir, &run);
  expect_reach_circle_claim(result, "ceres");
  EXPECT_EQ(run.exit_code, 0) << run.output;
}

}  // namespace
