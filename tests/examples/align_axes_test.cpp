// Experiment C (examples/experiments/align_axes.hpp, eq. 24 and 25, Fig. 5): the end effectors'
// x axes collinear, and the absolute frame's z axis vertical, with both solvers; recomputed from
// the program's JSON.
#include <gtest/gtest.h>

#include <cmath>

#include "examples/example_runner.hpp"

namespace {

using namespace conga;
using namespace conga::test;

double angle_between_lines(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), std::abs(a.dot(b)));
}
double distance_from_line(const Eigen::Vector3d& p,
                          const Eigen::Vector3d& x,
                          const Eigen::Vector3d& d) {
  return (p - x - (p - x).dot(d) * d).norm();
}

/// The absolute frame's orientation (decoupled chart, the residual's default): the rotation half
/// way from end effector 2 to end effector 1, R_a = R2 (R2ᵀ R1)^½, with plain quaternions.
Eigen::Matrix3d absolute_rotation(const JsonRig& rig, const Joints& q1, const Joints& q2) {
  const Eigen::Quaterniond r1(rig.pose(1, q1).linear()), r2(rig.pose(2, q2).linear());
  Eigen::Quaterniond relative = r2.conjugate() * r1;
  if (relative.w() < 0) relative.coeffs() = -relative.coeffs();  // the shorter way round
  const Eigen::Quaterniond half = Eigen::Quaterniond::Identity().slerp(0.5, relative);
  return (r2 * half).toRotationMatrix();
}

void expect_align_axes_claim(const json& result, const std::string& solver) {
  ASSERT_TRUE(result.is_object());
  EXPECT_EQ(result.at("experiment"), "align_axes");
  const JsonRig rig(result.at("rig"));
  const json& runs = result.at("runs");
  ASSERT_EQ(runs.size(), 2u);
  for (const json& run : runs) {
    const int equation = run.at("equation").get<int>();
    const std::string what = solver + ", eq. " + std::to_string(equation);
    expect_valid_solution(run, rig, what);
    const Joints q1 = joints(run.at("q1")), q2 = joints(run.at("q2"));
    const Joints q1_0 = joints(run.at("q1_initial")), q2_0 = joints(run.at("q2_initial"));
    if (equation == 24) {
      // Line k: through end effector k along its frame's x axis.
      const auto axis = [&](int k, const Joints& q) {
        const Eigen::Isometry3d T = rig.pose(k, q);
        return std::pair<Eigen::Vector3d, Eigen::Vector3d>(T.translation(), T.linear().col(0));
      };
      const auto [p1_0, d1_0] = axis(1, q1_0);
      const auto [p2_0, d2_0] = axis(2, q2_0);
      EXPECT_GT(distance_from_line(p2_0, p1_0, d1_0), 0.1) << "already collinear at the start";
      const auto [p1, d1] = axis(1, q1);
      const auto [p2, d2] = axis(2, q2);
      EXPECT_LE(angle_between_lines(d1, d2), 1e-6) << what;
      EXPECT_LE(distance_from_line(p2, p1, d1), 1e-6) << what;
      EXPECT_LE(distance_from_line(p1, p2, d2), 1e-6) << what;
      EXPECT_LE(angle_between_lines(vector3(run.at("line1").at("direction")), d1), 1e-9) << what;
      EXPECT_NEAR(run.at("angle").get<double>(), angle_between_lines(d1, d2), 1e-9) << what;
    } else {
      ASSERT_EQ(equation, 25);
      const Eigen::Vector3d z0 = absolute_rotation(rig, q1_0, q2_0).col(2);
      const Eigen::Vector3d z = absolute_rotation(rig, q1, q2).col(2);
      EXPECT_GT(angle_between_lines(z0, Eigen::Vector3d::UnitZ()), 0.1)
          << "not tilted at the start";
      EXPECT_LE(angle_between_lines(z, Eigen::Vector3d::UnitZ()), 1e-6) << what;
      EXPECT_NEAR(run.at("tilt").get<double>(), angle_between_lines(z, Eigen::Vector3d::UnitZ()),
                  1e-9)
          << what;
    }
    EXPECT_EQ(run.at("status"), "converged") << what;
  }
}

TEST(AlignAxesProgram, LevenbergMarquardtAlignsTheAxes) {
  const auto dir = scratch_directory("align_axes_lm");
  ProgramRun run;
  const json result = run_example(CONGA_ALIGN_AXES_PROGRAM, "lm", dir, &run);
  expect_align_axes_claim(result, "lm");
  EXPECT_EQ(run.exit_code, 0) << run.output;
}

TEST(AlignAxesProgram, CeresReachesTheSameClaim) {
  if (!CONGA_TEST_HAVE_CERES) GTEST_SKIP() << "conga::ceres was not built";
  const auto dir = scratch_directory("align_axes_ceres");
  ProgramRun run;
  const json result = run_example(CONGA_ALIGN_AXES_PROGRAM, "ceres", dir, &run);
  expect_align_axes_claim(result, "ceres");
  EXPECT_EQ(run.exit_code, 0) << run.output;
}

}  // namespace
