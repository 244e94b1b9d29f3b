// Cooperative task space of k = 2, 3, 4 chains (the wedge of the end-effector points: point pair,
// circle, sphere): Jacobians vs finite differences with mixed joint counts and tilted bases, the
// k = 2 case equals the dual-arm pointpair, and the circle/sphere pass through every end effector.
#include "conga/cdts/cooperative_task_space.hpp"

#include <gtest/gtest.h>

#include "panda_rig.hpp"

namespace conga {
namespace {

Chain<double, 7> panda_at(std::mt19937& rng, double x, double y) {
  Chain<double, 7> c = robots::franka_panda<double>();
  c.set_base(Motor<double>(translator(x, y, 1.0) * test::random_unit_motor(rng, 0.05)));
  return c;
}
Chain<double, 6> six_at(std::mt19937& rng, double x, double y) {
  Chain<double, 6> c = test::six_joint_panda();
  c.set_base(Motor<double>(translator(x, y, 1.0) * test::random_unit_motor(rng, 0.05)));
  return c;
}

template <class Space>
Eigen::VectorXd random_q(std::mt19937& rng, const Space& space) {
  Eigen::VectorXd q(space.dof());
  int i = 0;
  std::apply(
      [&](const auto&... c) {
        ((q.segment(space.offset(static_cast<std::size_t>(i++)), c.dof()) =
              test::random_within_limits(rng, c)),
         ...);
      },
      space.chains());
  return q;
}

template <class Space>
void expect_jacobians(std::mt19937& rng, const Space& space, int count, const std::string& what) {
  for (int trial = 0; trial < count; ++trial) {
    const Eigen::VectorXd q = random_q(rng, space);
    typename Space::PrimitiveJacobian J;
    const auto W = space.cooperative_primitive(q, &J);
    const auto W_value = space.cooperative_primitive(q);
    // The chain's motor-only and motor-with-Jacobian passes may differ by rounding.
    for (int k = 0; k < Space::Primitive::size; ++k) EXPECT_NEAR(W[k], W_value[k], 1e-14);
    const auto f = [&](const Eigen::VectorXd& x) {
      return test::coefficients(space.cooperative_primitive(x));
    };
    EXPECT_TRUE(test::jacobian_near(J, test::central_difference(f, q), 1e-7, what));
  }
}

TEST(CooperativeTaskSpace, JacobiansMatchFiniteDifferencesForTwoThreeAndFourChains) {
  std::mt19937 rng(131);
  const cdts::CooperativeTaskSpace<double, 7, 6> two(panda_at(rng, 0, -0.5), six_at(rng, 0, 0.5));
  const cdts::CooperativeTaskSpace<double, 7, 6, 7> three(
      panda_at(rng, 0, -0.5), six_at(rng, 0, 0.5), panda_at(rng, 0.8, 0));
  const cdts::CooperativeTaskSpace<double, 6, 7, 7, 6> four(
      six_at(rng, 0, -0.5), panda_at(rng, 0, 0.5), panda_at(rng, 0.8, 0), six_at(rng, -0.8, 0));
  static_assert(std::is_same_v<decltype(two)::Primitive, PointPair<double>>);
  static_assert(std::is_same_v<decltype(three)::Primitive, Circle<double>>);
  static_assert(std::is_same_v<decltype(four)::Primitive, Sphere<double>>);
  expect_jacobians(rng, two, 200, "k = 2");
  expect_jacobians(rng, three, 200, "k = 3");
  expect_jacobians(rng, four, 200, "k = 4");
}

TEST(CooperativeTaskSpace, TwoChainsGiveTheDualArmPointpair) {
  std::mt19937 rng(132);
  const auto system = test::panda_7_6_system();
  const cdts::CooperativeTaskSpace<double, 7, 6> space(system.arm1(), system.arm2());
  cdts::DualArmWorkspace<double, 7, 6> ws(system);
  for (int trial = 0; trial < 20; ++trial) {
    const auto q = test::random_configuration(rng, system);
    ws.set_configuration(q);
    decltype(space)::PrimitiveJacobian J;
    const PointPair<double> P = space.cooperative_primitive(q, &J);
    for (int k = 0; k < 10; ++k) EXPECT_NEAR(P[k], ws.cooperative_pointpair()[k], 1e-15);
    EXPECT_LT((J - ws.cooperative_pointpair_jacobian()).cwiseAbs().maxCoeff(), 1e-15);
  }
}

// Issue 15 (conventions §3): ∂W/∂q written into any Eigen matrix or block, bit for bit the
// pointer form, for two, three and four chains.
TEST(CooperativeTaskSpace, JacobianWrittenIntoBlocksEqualsThePointerForm) {
  std::mt19937 rng(134);
  const cdts::CooperativeTaskSpace<double, 7, 6> two(panda_at(rng, 0, -0.5), six_at(rng, 0, 0.5));
  const cdts::CooperativeTaskSpace<double, 7, 6, 7> three(
      panda_at(rng, 0, -0.5), six_at(rng, 0, 0.5), panda_at(rng, 0.8, 0));
  const cdts::CooperativeTaskSpace<double, 6, 7, 7, 6> four(
      six_at(rng, 0, -0.5), panda_at(rng, 0, 0.5), panda_at(rng, 0.8, 0), six_at(rng, -0.8, 0));
  const auto check = [&](const auto& space) {
    using Space = std::remove_cvref_t<decltype(space)>;
    for (int trial = 0; trial < 5; ++trial) {
      const Eigen::VectorXd q = random_q(rng, space);
      typename Space::PrimitiveJacobian J;
      const auto W = space.cooperative_primitive(q, &J);
      test::expect_block_form_matches(
          W, J, [&](auto&& out) { return space.cooperative_primitive(q, out); });
    }
  };
  check(two);
  check(three);
  check(four);
}

TEST(CooperativeTaskSpace, CircleAndSpherePassThroughEveryEndEffector) {
  std::mt19937 rng(133);
  const cdts::CooperativeTaskSpace<double, 7, 7, 7> three(
      panda_at(rng, 0, -0.5), panda_at(rng, 0, 0.5), panda_at(rng, 0.8, 0));
  const cdts::CooperativeTaskSpace<double, 7, 7, 7, 7> four(
      panda_at(rng, 0, -0.5), panda_at(rng, 0, 0.5), panda_at(rng, 0.8, 0), panda_at(rng, -0.8, 0));
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q3 = random_q(rng, three);
    const Circle<double> C = three.cooperative_primitive(q3);
    const auto X = three.points(q3);
    const auto c = circle_center(C);
    const double r = circle_radius(C);
    for (const auto& x : X) {
      const auto p = position(x);
      const double d = std::hypot(p[0] - c[0], p[1] - c[1], p[2] - c[2]);
      EXPECT_NEAR(d, r, 1e-9);
    }
    const Eigen::VectorXd q4 = random_q(rng, four);
    const Sphere<double> S = four.cooperative_primitive(q4);
    const auto s = sphere_parameters(S);
    for (const auto& x : four.points(q4)) {
      const auto p = position(x);
      EXPECT_NEAR(std::hypot(p[0] - s.center[0], p[1] - s.center[1], p[2] - s.center[2]), s.radius,
                  1e-8 * std::max(1.0, s.radius));
    }
  }
  EXPECT_THROW((void)three.points(Eigen::VectorXd::Zero(20)), std::invalid_argument);
}

}  // namespace
}  // namespace conga
