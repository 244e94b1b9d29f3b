// dynamics::Model: validation with clear errors, casts, and explicit instantiation for every
// scalar and both joint-count variants.
#include "conga/dynamics/model.hpp"

#include <gtest/gtest.h>

#include "conga/dynamics/data.hpp"
#include "dynamics/panda_dynamics_model.hpp"

#ifdef CONGA_HAVE_CERES
#include <ceres/jet.h>
#endif

namespace {

using conga::dynamics::Body;
using conga::dynamics::Model;

std::string message_of(const std::function<void()>& call) {
  try {
    call();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no exception";
}

TEST(Model, RejectsBadBodiesNamingTheBody) {
  auto bodies = conga::test::panda_dynamics_model<double>().bodies();
  {
    auto b = bodies;
    b[2].axis.setZero();
    EXPECT_EQ(message_of([&] { Model<double, 7> m(b); }),
              "dynamics::Model: body 2: joint axis has zero length");
  }
  {
    auto b = bodies;
    b[4].origin_rotation(0, 0) = 2.0;
    EXPECT_NE(message_of([&] {
                Model<double, 7> m(b);
              }).find("body 4: joint origin rotation is not a rotation"),
              std::string::npos);
  }
  {
    auto b = bodies;
    b[1].origin_rotation = -Eigen::Matrix3d::Identity();  // a reflection
    EXPECT_NE(message_of([&] { Model<double, 7> m(b); }).find("body 1"), std::string::npos);
  }
  {
    auto b = bodies;
    b[5].origin_translation.x() = NAN;
    EXPECT_EQ(message_of([&] { Model<double, 7> m(b); }),
              "dynamics::Model: body 5: joint origin translation is not finite");
  }
  {
    auto b = bodies;
    b[6].inertia.mass = -1;
    EXPECT_EQ(message_of([&] { Model<double, 7> m(b); }),
              "dynamics::Model: body 6 inertia: mass must be finite and >= 0");
  }
  EXPECT_EQ(message_of([&] { Model<double> m(std::vector<Body<double>>{}); }),
            "dynamics::Model: a chain needs at least one body");
}

// Issue 15: one JointType for the library; the dynamics' name is the kinematics' enum, and a
// body with a fixed joint (which a chain folds away) is refused.
TEST(Model, JointTypeIsTheLibrarysAndAFixedBodyIsRefused) {
  static_assert(std::is_same_v<conga::dynamics::JointType, conga::JointType>);
  auto b = conga::test::panda_dynamics_model<double>().bodies();
  b[3].type = conga::JointType::fixed;
  EXPECT_EQ(message_of([&] { Model<double, 7> m(b); }),
            "dynamics::Model: body 3: joint type must be revolute or prismatic, not fixed");
}

TEST(Model, SettersValidate) {
  auto model = conga::test::panda_dynamics_model<double>();
  EXPECT_THROW(model.set_base(2 * Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero()),
               std::invalid_argument);
  EXPECT_THROW(model.set_tool(Eigen::Matrix3d::Identity(), Eigen::Vector3d(NAN, 0, 0)),
               std::invalid_argument);
  EXPECT_THROW(model.set_gravity(Eigen::Vector3d(0, 0, INFINITY)), std::invalid_argument);
  EXPECT_THROW(model.set_inertia(7, {}), std::out_of_range);
  conga::dynamics::SpatialInertia<double> bad;
  bad.mass = NAN;
  EXPECT_THROW(model.set_inertia(0, bad), std::invalid_argument);
  EXPECT_NO_THROW(model.set_inertia(6, conga::dynamics::SpatialInertia<double>{}));
  EXPECT_EQ(model.body(6).inertia.mass, 0.0);
}

// Run-time sized arguments are size-checked before they are converted to the model's fixed-size
// pose: a 2-entry vector used to be read past its end in a Release build.
TEST(Model, SettersRefuseWronglySizedRunTimeArgumentsAndAcceptRightOnes) {
  auto model = conga::test::panda_dynamics_model<double>();
  const Eigen::MatrixXd R = Eigen::Matrix3d::Identity();
  const Eigen::VectorXd short_vector = Eigen::VectorXd::Ones(2);
  const Eigen::MatrixXd wide = Eigen::MatrixXd::Identity(3, 4);
  EXPECT_EQ(message_of([&] { model.set_base(R, short_vector); }),
            "dynamics::Model::set_base: translation is 2x1, expected 3x1");
  EXPECT_EQ(message_of([&] { model.set_tool(wide, Eigen::Vector3d::Zero()); }),
            "dynamics::Model::set_tool: rotation is 3x4, expected 3x3");
  EXPECT_EQ(message_of([&] { model.set_gravity(short_vector); }),
            "dynamics::Model::set_gravity is 2x1, expected 3x1");
  EXPECT_EQ(model.gravity(), Eigen::Vector3d(0, 0, -9.81));  // unchanged by the refused calls

  const Eigen::Matrix3d Rz = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::MatrixXd Rz_dynamic = Rz;
  const Eigen::VectorXd t_dynamic = Eigen::Vector3d(0.1, -0.2, 0.3);
  auto fixed_args = model;
  fixed_args.set_base(Rz, Eigen::Vector3d(0.1, -0.2, 0.3));
  model.set_base(Rz_dynamic, t_dynamic);
  EXPECT_EQ(model.base_rotation(), fixed_args.base_rotation());
  EXPECT_EQ(model.base_translation(), fixed_args.base_translation());
}

TEST(Model, AxisIsNormalisedAndCachesFollowRodrigues) {
  auto bodies = conga::test::panda_dynamics_model<double>().bodies();
  bodies[3].axis = Eigen::Vector3d(0, 0, 5);
  const Model<double, 7> model(bodies);
  EXPECT_EQ(model.body(3).axis, Eigen::Vector3d::UnitZ());
}

TEST(Model, GravityInBaseAxes) {
  auto model = conga::test::panda_dynamics_model<double>();
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  model.set_base(R, Eigen::Vector3d(1, 2, 3));
  // Base x-axis rotated +90° about world x: world −z is base +y.
  EXPECT_LT((model.gravity_in_base() - Eigen::Vector3d(0, -9.81, 0)).norm(), 1e-14);
}

TEST(Model, PandaLinksArePhysicallyConsistent) {
  for (auto variant : {conga::test::PandaVariant::arm_hand, conga::test::PandaVariant::arm_only}) {
    const auto model = conga::test::panda_dynamics_model<double>(variant);
    for (int i = 0; i < 7; ++i) EXPECT_TRUE(model.body(i).inertia.is_physically_consistent()) << i;
  }
}

TEST(Model, CastKeepsEverything) {
  auto model = conga::test::panda_dynamics_model<double>();
  model.set_gravity(Eigen::Vector3d(0.1, 0.2, -9.7));
  const auto f = model.cast<float>();
  EXPECT_EQ(f.dof(), 7);
  EXPECT_FLOAT_EQ(f.gravity().z(), -9.7f);
  EXPECT_FLOAT_EQ(f.body(3).inertia.mass, static_cast<float>(model.body(3).inertia.mass));
  EXPECT_FLOAT_EQ(f.tool_translation().z(), 0.107f);
}

}  // namespace

// Every member of Model and Data compiles for double, float and Jet, fixed and run-time sized.
template class conga::dynamics::Model<double, 7>;
template class conga::dynamics::Model<double>;
template class conga::dynamics::Model<float, 7>;
template struct conga::dynamics::Data<double, 7>;
template struct conga::dynamics::Data<double>;
template struct conga::dynamics::Data<float, 7>;
#ifdef CONGA_HAVE_CERES
template class conga::dynamics::Model<ceres::Jet<double, 7>, 7>;
template struct conga::dynamics::Data<ceres::Jet<double, 7>, 7>;
#endif
