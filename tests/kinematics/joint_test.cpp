// Tests of conga/kinematics/joint.hpp: joint motions, generators, limits.
#include "conga/kinematics/joint.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

#include "common/jacobian_tester.hpp"
#include "conga/algebra/eigen.hpp"

namespace conga {
namespace {

Eigen::VectorXd motor_coefficients(const Motor<double>& M) {
  return as_eigen(M);
}

TEST(Joint, RevoluteMotionIsTheRotorAboutTheAxis) {
  const Eigen::Vector3d n = Eigen::Vector3d(1, -2, 0.5).normalized();
  const auto j = Joint<double>::revolute("r", identity_motor<double>(), n);
  for (double q : {-3.0, -0.4, 0.0, 1e-9, 2.2}) {
    const Eigen::Isometry3d X = to_isometry(j.motion(q));
    EXPECT_LT((X.linear() - Eigen::AngleAxisd(q, n).toRotationMatrix()).norm(), 1e-15);
    EXPECT_LT(X.translation().norm(), 1e-15);
  }
}

TEST(Joint, PrismaticMotionIsTheTranslatorAlongTheAxis) {
  const Eigen::Vector3d n = Eigen::Vector3d(0.3, 0.4, -1).normalized();
  const auto j = Joint<double>::prismatic("p", identity_motor<double>(), n);
  const Eigen::Isometry3d X = to_isometry(j.motion(0.7));
  EXPECT_LT((X.translation() - 0.7 * n).norm(), 1e-15);
  EXPECT_LT((X.linear() - Eigen::Matrix3d::Identity()).norm(), 1e-15);
}

TEST(Joint, TransformIsOriginThenMotion) {
  const Motor<double> origin = motor(rotor(0.0, 1.0, 1.0, 0.8), 0.1, -0.2, 0.3);
  const auto j = Joint<double>::revolute("r", origin, Eigen::Vector3d(0, 0, 1));
  const Eigen::Isometry3d expected =
      to_isometry(origin) * Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ());
  EXPECT_LT((to_isometry(j.transform(0.5)).matrix() - expected.matrix()).norm(), 1e-15);
  const auto f = Joint<double>::fixed("f", origin);
  EXPECT_EQ(as_eigen(f.transform(1.0)), as_eigen(origin));
}

TEST(Joint, DerivativeOfTheMotionIsMotionTimesGenerator) {
  for (JointType type : {JointType::revolute, JointType::prismatic}) {
    Joint<double> j;
    j.type = type;
    j.origin = motor(rotor(1.0, 0.0, 0.0, 0.3), 0.0, 0.2, 0.0);
    j.axis = Eigen::Vector3d(0.2, -0.6, 0.7).normalized();
    const MotorBivector<double> B = j.generator();
    for (double q : {-1.0, 0.0, 0.4}) {
      const Motor<double> analytic = j.transform(q) * B;
      Eigen::VectorXd x(1);
      x << q;
      const Eigen::MatrixXd numeric = test::central_difference(
          [&](const Eigen::VectorXd& v) { return motor_coefficients(j.transform(v[0])); }, x);
      EXPECT_TRUE(
          test::jacobian_near(as_eigen(analytic), numeric, 1e-9, std::string(to_string(type))));
    }
  }
  EXPECT_EQ(as_eigen(Joint<double>::fixed("f", identity_motor<double>()).generator()).norm(), 0.0);
}

TEST(JointLimits, DefaultsAreInfiniteAndHelpersWork) {
  const JointLimits<double> none;
  EXPECT_FALSE(none.has_position_limits());
  EXPECT_TRUE(none.within(1e300));
  EXPECT_TRUE(std::isinf(none.velocity) && std::isinf(none.acceleration) &&
              std::isinf(none.effort) && std::isinf(none.jerk) && std::isinf(none.effort_rate));
  JointLimits<double> lim;
  lim.lower = -1;
  lim.upper = 2;
  EXPECT_TRUE(lim.has_position_limits());
  EXPECT_EQ(lim.clamp(3.0), 2.0);
  EXPECT_EQ(lim.clamp(-3.0), -1.0);
  EXPECT_EQ(lim.clamp(0.5), 0.5);
  EXPECT_TRUE(std::isnan(lim.clamp(std::numeric_limits<double>::quiet_NaN())));
  EXPECT_TRUE(lim.within(2.0));
  EXPECT_FALSE(lim.within(2.001));
  EXPECT_TRUE(lim.within(2.001, 0.01));
  EXPECT_FALSE(lim.within(std::numeric_limits<double>::quiet_NaN()));
  const JointLimits<float> f = lim.cast<float>();
  EXPECT_EQ(f.upper, 2.0f);
}

TEST(Joint, NamesCastAndToString) {
  EXPECT_EQ(to_string(JointType::revolute), "revolute");
  EXPECT_EQ(to_string(JointType::prismatic), "prismatic");
  EXPECT_EQ(to_string(JointType::fixed), "fixed");
  const auto j = Joint<double>::prismatic("p", identity_motor<double>(), Eigen::Vector3d::UnitX(),
                                          {}, {}, "slider");
  const Joint<float> jf = j.cast<float>();
  EXPECT_EQ(jf.name, "p");
  EXPECT_EQ(jf.link, "slider");
  EXPECT_EQ(jf.type, JointType::prismatic);
  EXPECT_FLOAT_EQ(jf.transform(0.5f)[4], -0.25f);  // T = 1 − ½ q n e∞
}

}  // namespace
}  // namespace conga
