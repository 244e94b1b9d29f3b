// Tests of conga/kinematics/link_inertial.hpp: merging rigid bodies.
#include "conga/kinematics/link_inertial.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>
#include <stdexcept>

namespace conga {
namespace {

/// Inertia about `c` of a cloud of point masses.
Eigen::Matrix3d cloud_inertia(const std::vector<std::pair<double, Eigen::Vector3d>>& points,
                              const Eigen::Vector3d& c) {
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
  for (const auto& [m, p] : points) {
    const Eigen::Vector3d d = p - c;
    I += m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  return I;
}

LinkInertial<double> from_cloud(const std::vector<std::pair<double, Eigen::Vector3d>>& points) {
  LinkInertial<double> out;
  Eigen::Vector3d s = Eigen::Vector3d::Zero();
  for (const auto& [m, p] : points) {
    out.mass += m;
    s += m * p;
  }
  out.com = s / out.mass;
  out.inertia = cloud_inertia(points, out.com);
  return out;
}

TEST(LinkInertial, CombineEqualsTheUnionOfPointClouds) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-0.5, 0.5), mass(0.1, 2.0);
  std::vector<std::pair<double, Eigen::Vector3d>> a, b, b_in_a;
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Vector3d p(0.3, -0.1, 0.2);
  for (int i = 0; i < 5; ++i) a.push_back({mass(rng), Eigen::Vector3d(u(rng), u(rng), u(rng))});
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d x(u(rng), u(rng), u(rng));
    const double m = mass(rng);
    b.push_back({m, x});
    b_in_a.push_back({m, R * x + p});
  }
  std::vector<std::pair<double, Eigen::Vector3d>> all = a;
  all.insert(all.end(), b_in_a.begin(), b_in_a.end());
  const LinkInertial<double> merged = combine(from_cloud(a), from_cloud(b), R, p);
  const LinkInertial<double> expected = from_cloud(all);
  EXPECT_NEAR(merged.mass, expected.mass, 1e-14);
  EXPECT_LT((merged.com - expected.com).norm(), 1e-14);
  EXPECT_LT((merged.inertia - expected.inertia).norm(), 1e-14);
  // The motor overload: the same pose as a motor.
  const Eigen::Quaterniond r(R);
  const Motor<double> a_from_b =
      motor(rotor_from_quaternion(r.w(), r.x(), r.y(), r.z()), p[0], p[1], p[2]);
  const LinkInertial<double> again = combine(from_cloud(a), from_cloud(b), a_from_b);
  EXPECT_LT((again.inertia - expected.inertia).norm(), 1e-14);
  EXPECT_LT((again.com - expected.com).norm(), 1e-14);
}

TEST(LinkInertial, MasslessBodiesStayMassless) {
  const LinkInertial<double> none;
  const LinkInertial<double> merged =
      combine(none, none, Eigen::Matrix3d::Identity(), Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(merged.mass, 0.0);
  EXPECT_TRUE(merged.com.isZero());
  EXPECT_TRUE(merged.inertia.isZero());
  LinkInertial<double> one;
  one.mass = 2.0;
  one.com = Eigen::Vector3d(0.1, 0, 0);
  one.inertia = Eigen::Matrix3d::Identity();
  const LinkInertial<double> same =
      combine(one, none, Eigen::Matrix3d::Identity(), Eigen::Vector3d(5, 5, 5));
  EXPECT_EQ(same.mass, 2.0);
  EXPECT_LT((same.com - one.com).norm(), 1e-15);
  EXPECT_LT((same.inertia - one.inertia).norm(), 1e-15);
  EXPECT_EQ(one.cast<float>().mass, 2.0f);
}

// Issue 15: a run-time sized pose of the wrong size was converted to a fixed 3x3 / 3x1 before
// any check, and a Release build read past the end of the too-short vector.
TEST(LinkInertial, CombineRefusesAWronglySizedPoseBeforeReadingIt) {
  LinkInertial<double> one;
  one.mass = 2.0;
  one.inertia = Eigen::Matrix3d::Identity();
  const Eigen::VectorXd p_short = Eigen::VectorXd::Zero(2);
  const Eigen::MatrixXd R_small = Eigen::MatrixXd::Identity(2, 2);
  EXPECT_THROW((void)combine(one, one, Eigen::Matrix3d::Identity(), p_short),
               std::invalid_argument);
  EXPECT_THROW((void)combine(one, one, R_small, Eigen::Vector3d::Zero()), std::invalid_argument);
  // Run-time sized arguments of the right size give the fixed-size result, bit for bit.
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Vector3d p(0.1, 0.2, -0.3);
  LinkInertial<double> other = one;
  other.com = Eigen::Vector3d(0.05, 0, 0.02);
  const LinkInertial<double> fixed = combine(one, other, R, p);
  const LinkInertial<double> dynamic = combine(one, other, Eigen::MatrixXd(R), Eigen::VectorXd(p));
  EXPECT_EQ(fixed.mass, dynamic.mass);
  EXPECT_EQ(fixed.com, dynamic.com);
  EXPECT_EQ(fixed.inertia, dynamic.inertia);
  // Expressions and blocks are accepted as they are.
  Eigen::Matrix4d X = Eigen::Matrix4d::Identity();
  X.topLeftCorner<3, 3>() = R;
  X.topRightCorner<3, 1>() = p;
  const LinkInertial<double> from_blocks =
      combine(one, other, X.topLeftCorner<3, 3>(), X.topRightCorner<3, 1>());
  EXPECT_EQ(fixed.inertia, from_blocks.inertia);
}

}  // namespace
}  // namespace conga
