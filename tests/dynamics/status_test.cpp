// The noexcept control-path forms of the dynamics algorithms: each reports what happened as a
// Status, with the output set to zero on failure, and gives the throwing form's result on success.
#include "conga/dynamics/status.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "conga/dynamics/aba.hpp"
#include "conga/dynamics/crba.hpp"
#include "conga/dynamics/forward_dynamics.hpp"
#include "conga/dynamics/franka_panda_friction.hpp"
#include "conga/dynamics/rnea.hpp"
#include "dynamics/panda_dynamics_model.hpp"
#include "dynamics/test_util.hpp"

namespace {

using conga::dynamics::Body;
using conga::dynamics::Data;
using conga::dynamics::ExternalWrench;
using conga::dynamics::Model;
using conga::dynamics::Status;
using conga::test::Vec7;

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

TEST(Status, ControlPathFormsAreNoexcept) {
  const auto model = conga::test::panda_dynamics_model<double>();
  Data<double, 7> data(model);
  const Vec7 z = Vec7::Zero();
  const auto friction = conga::dynamics::franka_panda_friction<double>();
  static_assert(noexcept(try_rnea(model, data, z, z, z)));
  static_assert(noexcept(try_gravity_torque(model, data, z)));
  static_assert(noexcept(try_nonlinear_effects(model, data, z, z)));
  static_assert(noexcept(try_mass_matrix(model, data, z)));
  static_assert(noexcept(try_forward_dynamics(model, data, z, z, z)));
  static_assert(noexcept(try_forward_dynamics(model, data, z, z, z, friction)));
  static_assert(noexcept(try_aba(model, data, z, z, z)));
  EXPECT_STREQ(to_string(Status::not_positive_definite), "mass matrix not positive definite");
}

TEST(Status, OkGivesTheThrowingFormsResult) {
  const auto model = conga::test::panda_dynamics_model<double>();
  Data<double, 7> a(model), b(model);
  std::mt19937 rng(7);
  const Vec7 q = conga::test::random_panda_q(rng);
  const Vec7 qd = conga::test::random_vector(rng, 1.0);
  const Vec7 x = conga::test::random_vector(rng, 4.0);
  const auto friction = conga::dynamics::franka_panda_friction<double>();
  ASSERT_EQ(try_rnea(model, a, q, qd, x), Status::ok);
  EXPECT_EQ(a.tau, rnea(model, b, q, qd, x));
  ASSERT_EQ(try_gravity_torque(model, a, q), Status::ok);
  EXPECT_EQ(a.tau, gravity_torque(model, b, q));
  ASSERT_EQ(try_nonlinear_effects(model, a, q, qd), Status::ok);
  EXPECT_EQ(a.tau, nonlinear_effects(model, b, q, qd));
  ASSERT_EQ(try_mass_matrix(model, a, q), Status::ok);
  EXPECT_EQ(a.mass_matrix, mass_matrix(model, b, q));
  ASSERT_EQ(try_forward_dynamics(model, a, q, qd, x), Status::ok);
  EXPECT_EQ(a.qdd, forward_dynamics(model, b, q, qd, x));
  ASSERT_EQ(try_forward_dynamics(model, a, q, qd, x, friction), Status::ok);
  EXPECT_EQ(a.qdd, forward_dynamics(model, b, q, qd, x, friction));
  ASSERT_EQ(try_aba(model, a, q, qd, x), Status::ok);
  EXPECT_EQ(a.qdd, aba(model, b, q, qd, x));
}

TEST(Status, BadDataIsReportedAndTheOutputZeroed) {
  const auto model = conga::test::panda_dynamics_model<double>();
  Data<double, 7> data(model);
  const Vec7 z = Vec7::Zero();
  Vec7 bad = Vec7::Constant(0.3);
  bad[4] = nan;
  data.tau.setConstant(5.0);
  EXPECT_EQ(try_rnea(model, data, z, bad, z), Status::non_finite_input);
  EXPECT_EQ(data.tau, Vec7::Zero());
  EXPECT_EQ(try_gravity_torque(model, data, bad), Status::non_finite_input);
  EXPECT_EQ(try_nonlinear_effects(model, data, z, bad), Status::non_finite_input);
  EXPECT_EQ(try_mass_matrix(model, data, bad), Status::non_finite_input);
  EXPECT_EQ(data.mass_matrix, conga::test::Mat7::Zero());
  data.qdd.setConstant(5.0);
  EXPECT_EQ(try_forward_dynamics(model, data, z, z, bad), Status::non_finite_input);
  EXPECT_EQ(data.qdd, Vec7::Zero());
  EXPECT_EQ(try_aba(model, data, bad, z, z), Status::non_finite_input);
  ExternalWrench<double> ext;
  ext.wrench[2] = nan;
  EXPECT_EQ(try_rnea(model, data, z, z, z, &ext), Status::non_finite_input);
  EXPECT_EQ(try_forward_dynamics(model, data, z, z, z, &ext), Status::non_finite_input);
}

TEST(Status, WrongSizesAreReportedWithoutReadingPastTheEnd) {
  const auto fixed = conga::test::panda_dynamics_model<double>();
  Data<double, 7> data(fixed);
  const Eigen::VectorXd short_q = Eigen::VectorXd::Zero(5);
  const Vec7 z = Vec7::Zero();
  EXPECT_EQ(try_rnea(fixed, data, short_q, z, z), Status::wrong_size);
  EXPECT_EQ(try_forward_dynamics(fixed, data, z, z, short_q), Status::wrong_size);
  EXPECT_EQ(try_mass_matrix(fixed, data, short_q), Status::wrong_size);
  const Model<double> dynamic(
      std::vector<Body<double>>(fixed.bodies().begin(), fixed.bodies().end()));
  const Model<double> small(std::vector<Body<double>>(2));
  Data<double> small_data(small);
  const Eigen::VectorXd zx = Eigen::VectorXd::Zero(7);
  EXPECT_EQ(try_rnea(dynamic, small_data, zx, zx, zx), Status::wrong_size);
  EXPECT_EQ(try_forward_dynamics(dynamic, small_data, zx, zx, zx), Status::wrong_size);
  EXPECT_EQ(try_aba(dynamic, small_data, zx, zx, zx), Status::wrong_size);
  conga::dynamics::JointFriction<double> friction;
  friction.model = conga::dynamics::FrictionModel::linear;  // coefficient vectors left empty
  Data<double> dynamic_data(dynamic);
  EXPECT_EQ(try_forward_dynamics(dynamic, dynamic_data, zx, zx, zx, friction), Status::wrong_size);
}

// Where the throwing form throws std::runtime_error on the control path, the status form says so.
TEST(Status, SingularMassMatrixIsAStatusNotAnException) {
  auto bodies = conga::test::panda_dynamics_model<double>().bodies();
  bodies[6].inertia = conga::dynamics::SpatialInertia<double>{};  // massless wrist
  const Model<double, 7> model(bodies);
  Data<double, 7> data(model);
  Vec7 q;
  q << 0.1, -0.4, 0.2, -1.8, 0.3, 1.2, 0.5;
  data.qdd.setConstant(1.0);
  EXPECT_EQ(try_forward_dynamics(model, data, q, Vec7::Zero(), Vec7::Zero()),
            Status::not_positive_definite);
  EXPECT_EQ(data.qdd, Vec7::Zero());
  EXPECT_EQ(try_aba(model, data, q, Vec7::Zero(), Vec7::Zero()), Status::not_positive_definite);
  EXPECT_EQ(data.qdd, Vec7::Zero());
}

}  // namespace
