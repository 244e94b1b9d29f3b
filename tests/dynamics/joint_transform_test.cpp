// parent_T_i(q): the Rodrigues-through-R0 joint transform against Eigen's AngleAxis.
#include "conga/dynamics/joint_transform.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "dynamics/test_util.hpp"

namespace {

using conga::dynamics::Body;
using conga::dynamics::JointType;

TEST(JointTransform, MatchesOriginTimesAngleAxisForAnyAxis) {
  std::mt19937 rng(61);
  std::normal_distribution<double> n(0, 1);
  std::array<Body<double>, 3> bodies{};
  for (auto& b : bodies) {
    b.type = JointType::revolute;
    b.axis = Eigen::Vector3d(n(rng), n(rng), n(rng));
    b.origin_rotation = conga::test::random_rotation(rng);
    b.origin_translation = Eigen::Vector3d(n(rng), n(rng), n(rng));
  }
  bodies[1].type = JointType::prismatic;
  const conga::dynamics::Model<double, 3> model(bodies);
  conga::dynamics::Data<double, 3> data(model);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Vector3d q(n(rng) * 3, n(rng), n(rng) * 3);
    update_joint_transforms(model, data, q);
    for (int i = 0; i < 3; ++i) {
      const auto& b = model.body(i);
      Eigen::Matrix3d R = b.origin_rotation;
      Eigen::Vector3d p = b.origin_translation;
      if (b.type == JointType::revolute)
        R = R * Eigen::AngleAxisd(q[i], b.axis).toRotationMatrix();
      else
        p += b.origin_rotation * (q[i] * b.axis);
      EXPECT_LT((data.rotation[static_cast<std::size_t>(i)] - R).cwiseAbs().maxCoeff(), 1e-14);
      EXPECT_LT((data.translation[static_cast<std::size_t>(i)] - p).cwiseAbs().maxCoeff(), 1e-14);
    }
  }
}

TEST(JointTransform, RejectsWrongSizeAndNonFinite) {
  std::vector<Body<double>> bodies(2);
  const conga::dynamics::Model<double> model(bodies);
  conga::dynamics::Data<double> data(model);
  EXPECT_THROW(update_joint_transforms(model, data, Eigen::VectorXd::Zero(3)),
               std::invalid_argument);
  EXPECT_THROW(update_joint_transforms(model, data, Eigen::Vector2d(0, NAN)),
               std::invalid_argument);
  EXPECT_NO_THROW(update_joint_transforms(model, data, Eigen::Vector2d(0, 1)));
}

}  // namespace
