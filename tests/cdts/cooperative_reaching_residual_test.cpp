// Cooperative reaching residual (eq. 17–18): Jacobian vs finite differences on the rig and a 7 + 6
// system; zero at either end effector, non-zero elsewhere; the coincident degeneracy.
#include "conga/cdts/cooperative_reaching_residual.hpp"

#include <cmath>
#include <stdexcept>

#include "conga/optim/solver.hpp"
#include "conga/robots/franka_panda.hpp"
#include "residual_test_util.hpp"

namespace conga {
namespace {

TEST(CooperativeReachingResidual, JacobianMatchesFiniteDifferences) {
  std::mt19937 rng(81);
  const Point<double> target = point(0.45, 0.1, 1.35);
  test::expect_residual_jacobians(
      rng, test::panda_system(),
      [&](auto ws) { return cdts::CooperativeReachingResidual(ws, target); }, 200, "rig");
  test::expect_residual_jacobians(
      rng, test::panda_7_6_system(),
      [&](auto ws) { return cdts::CooperativeReachingResidual(ws, target); }, 50, "7+6");
  test::expect_residual_jacobians(
      rng, test::tilted_panda_system(rng),
      [&](auto ws) { return cdts::CooperativeReachingResidual(ws, target); }, 50, "tilted");
}

TEST(CooperativeReachingResidual, VanishesExactlyAtEitherEndEffector) {
  std::mt19937 rng(82);
  const auto system = test::panda_system();
  auto ws = cdts::make_workspace(system);
  for (int trial = 0; trial < 20; ++trial) {
    const auto q = test::random_configuration(rng, system);
    ws->set_configuration(q);
    const cdts::CooperativeReachingResidual at1(ws, ws->point1()), at2(ws, ws->point2());
    const cdts::CooperativeReachingResidual elsewhere(ws, point(0.3, 0.0, 1.5));
    EXPECT_EQ(at1.rows(), 10);
    EXPECT_LT(test::expect_residual_jacobian(at1, q, "at 1").norm(), 1e-12);
    EXPECT_LT(test::expect_residual_jacobian(at2, q, "at 2").norm(), 1e-12);
    EXPECT_GT(test::expect_residual_jacobian(elsewhere, q, "elsewhere").norm(), 1e-6);
  }
}

double separation(cdts::DualArmWorkspace<double, 7, 7>& ws) {
  const Point<double>& X1 = ws.point1();
  const Point<double>& X2 = ws.point2();
  return std::hypot(X1[0] - X2[0], X1[1] - X2[1], X1[2] - X2[2]);
}

TEST(CooperativeReachingResidual, RefusesCoincidentEndEffectors) {
  // One arm twice at the same q: bitwise equal points, P = 0, so E = 0 for any target.
  const auto rig = robots::dual_panda_rig<double>();
  const cdts::DualArm<double, 7, 7> system(rig.arm1, rig.arm1);
  auto ws = cdts::make_workspace(system);
  Eigen::Matrix<double, 14, 1> q;
  q << robots::franka_panda_home<double>(), robots::franka_panda_home<double>();
  Eigen::Matrix<double, 10, 1> r;
  Eigen::Matrix<double, 10, 14> J;
  const cdts::CooperativeReachingResidual guarded(ws, point(5.0, 0.0, 1.0));
  EXPECT_EQ(guarded.min_separation(), cdts::kDefaultMinSeparation);
  EXPECT_FALSE(guarded(q, r, &J));
  EXPECT_FALSE(guarded(q, r, static_cast<Eigen::Matrix<double, 10, 14>*>(nullptr)));
  const cdts::CooperativeReachingResidual unguarded(ws, point(5.0, 0.0, 1.0), 0.0);
  ASSERT_TRUE(unguarded(q, r, &J));
  EXPECT_EQ(r.norm(), 0.0);  // the degenerate zero the guard keeps a solver away from
  EXPECT_THROW(cdts::CooperativeReachingResidual(ws, point(5.0, 0.0, 1.0), -1.0),
               std::invalid_argument);
  EXPECT_THROW(cdts::CooperativeReachingResidual(ws, point(5.0, 0.0, 1.0), std::nan("")),
               std::invalid_argument);
}

TEST(CooperativeReachingResidual, MinimalChangeReachOutOfRangeDoesNotConvergeByJoiningTheHands) {
  // Regression (issue 17): min ½‖q − q0‖² subject to X_t ∧ P = 0 (the eq. 23 pattern) for a
  // target 5 m away was `converged` with |x1 − x2| = 6e-13 m: the hands met, P = 0.
  const auto rig = robots::dual_panda_rig<double>();
  const cdts::DualArm<double, 7, 7> system(rig.arm1, rig.arm2);
  auto ws = cdts::make_workspace(system);
  const cdts::CooperativeReachingResidual reach(ws, point(5.0, 0.0, 1.0));
  Eigen::Matrix<double, 14, 1> q0;
  q0 << robots::franka_panda_home<double>(), robots::franka_panda_home<double>();
  optim::Problem<14> problem;
  problem.add_residual(
      14, [q0](const optim::Vector<14>& q, optim::ValueRef r, optim::JacobianRef<14>* J) {
        r = q - q0;
        if (J != nullptr) J->setIdentity();
      });
  problem.add_constraint(reach.rows(), reach);
  problem.set_bounds(system.lower_limits(), system.upper_limits());
  optim::Options options;
  options.max_iterations = 300;
  Eigen::Matrix<double, 14, 1> q = q0;
  const optim::Summary s = optim::solve(problem, q, options);
  EXPECT_NE(s.status, optim::Status::converged) << s.brief_report();
  ws->set_configuration(q);
  EXPECT_GE(separation(*ws), cdts::kDefaultMinSeparation * (1.0 - 1e-12)) << s.brief_report();
}

}  // namespace
}  // namespace conga
