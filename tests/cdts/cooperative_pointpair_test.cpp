// End-effector points and the cooperative pointpair (eq. 11–14): finite differences on chains of
// different joint counts, nearly coincident end effectors, the exactly coincident case, and the
// claim of section III-B that the pointpair Jacobian is not the stack of the point Jacobians.
#include "conga/cdts/cooperative_pointpair.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "test_util.hpp"

namespace conga {
namespace {

using test::RandomChain;

TEST(EndEffectorPoint, IsTheFrameOriginAndItsJacobianMatchesFiniteDifferences) {
  std::mt19937 rng(31);
  for (int trial = 0; trial < 200; ++trial) {
    const RandomChain c = RandomChain::make(rng, 7);
    const Eigen::Matrix<double, 7, 1> q = test::random_configuration<7>(rng, 7);
    const auto arm = c.evaluate<7>(q);
    cdts::MultivectorJacobian<double, masks::point, 7> J;
    const Point<double> X = cdts::end_effector_point(arm, &J);
    const Eigen::Vector3d t = translation_vector(arm.motor);
    const Point<double> expected = point(t);
    for (int k = 0; k < 5; ++k) EXPECT_NEAR(X[k], expected[k], 1e-12);
    const auto f = [&](const Eigen::VectorXd& x) {
      return test::coefficients(cdts::end_effector_point(c.evaluate<7>(x).motor));
    };
    EXPECT_TRUE(test::jacobian_near(J, test::central_difference(f, q), 1e-7, "J_x_q"));
    EXPECT_LT(J.row(3).cwiseAbs().maxCoeff(), 1e-14);  // the weight stays 1
  }
}

TEST(EndEffectorPoint, WrittenOutSandwichIsTheTwoProductsForAnyMotor) {
  // origin_sandwich and its matrix are the polynomials of M e0 M̃ and of its differential, also
  // for a motor that is not unit (the solver's trial points are not renormalised).
  std::mt19937 rng(32);
  std::uniform_real_distribution<double> coefficient(-2.0, 2.0);
  for (int trial = 0; trial < 500; ++trial) {
    Motor<double> M;
    for (double& c : M.c) c = coefficient(rng);
    const Point<double> X = cdts::detail::origin_sandwich(M);
    const Point<double> expected = apply(M, origin<double>());
    for (int k = 0; k < 5; ++k) EXPECT_NEAR(X[k], expected[k], 1e-14 * 16.0) << k;
    const Eigen::Matrix<double, 5, 8> S = cdts::detail::origin_sandwich_matrix(M);
    const auto S_expected = cdts::sandwich_matrix(M, origin<double>());
    EXPECT_LE((S - S_expected).cwiseAbs().maxCoeff(), 1e-14 * 8.0);
  }
}

struct ArmPair {
  RandomChain c1, c2;
  Eigen::Matrix<double, 7, 1> q1;
  Eigen::Matrix<double, 6, 1> q2;
};

void expect_pointpair_jacobian_matches(const ArmPair& s, const std::string& what) {
  const auto a1 = s.c1.evaluate<7>(s.q1);
  const auto a2 = s.c2.evaluate<6>(s.q2);
  cdts::MultivectorJacobian<double, masks::point_pair, 13> J;
  const PointPair<double> P = cdts::cooperative_pointpair(a1, a2, &J);
  const PointPair<double> value_only = cdts::cooperative_pointpair(a1, a2);
  for (int k = 0; k < 10; ++k) EXPECT_EQ(P[k], value_only[k]);
  Eigen::VectorXd q(13);
  q << s.q1, s.q2;
  const auto f = [&](const Eigen::VectorXd& x) {
    return test::coefficients(
        cdts::cooperative_pointpair(s.c1.evaluate<7>(x.head<7>()), s.c2.evaluate<6>(x.tail<6>())));
  };
  EXPECT_TRUE(test::jacobian_near(J, test::central_difference(f, q), 1e-7, what));
  EXPECT_TRUE(J.allFinite());
}

TEST(CooperativePointpair, JacobianMatchesFiniteDifferences) {
  std::mt19937 rng(32);
  for (int trial = 0; trial < 200; ++trial) {
    const ArmPair s{RandomChain::make(rng, 7), RandomChain::make(rng, 6),
                    test::random_configuration<7>(rng, 7), test::random_configuration<6>(rng, 6)};
    expect_pointpair_jacobian_matches(s, "random #" + std::to_string(trial));
  }
}

// Issue 15 (conventions §3): J_p_q written into any Eigen matrix or block, bit for bit the
// pointer forms (from the arms and from the points).
TEST(CooperativePointpair, JacobianWrittenIntoBlocksEqualsThePointerForms) {
  std::mt19937 rng(35);
  for (int trial = 0; trial < 20; ++trial) {
    const RandomChain c1 = RandomChain::make(rng, 7), c2 = RandomChain::make(rng, 6);
    const auto a1 = c1.evaluate<7>(test::random_configuration<7>(rng, 7));
    const auto a2 = c2.evaluate<6>(test::random_configuration<6>(rng, 6));
    cdts::MultivectorJacobian<double, masks::point_pair, 13> J;
    const PointPair<double> P = cdts::cooperative_pointpair(a1, a2, &J);
    test::expect_block_form_matches(
        P, J, [&](auto&& out) { return cdts::cooperative_pointpair(a1, a2, out); });
    cdts::MultivectorJacobian<double, masks::point, 7> J_x1;
    cdts::MultivectorJacobian<double, masks::point, 6> J_x2;
    const Point<double> X1 = cdts::end_effector_point(a1, &J_x1);
    const Point<double> X2 = cdts::end_effector_point(a2, &J_x2);
    test::expect_block_form_matches(X1, J_x1,
                                    [&](auto&& out) { return cdts::end_effector_point(a1, out); });
    test::expect_block_form_matches(X2, J_x2,
                                    [&](auto&& out) { return cdts::end_effector_point(a2, out); });
    cdts::MultivectorJacobian<double, masks::point_pair, 13> J_from_points;
    const PointPair<double> P_from_points =
        cdts::cooperative_pointpair(X1, J_x1, X2, J_x2, &J_from_points);
    test::expect_block_form_matches(P_from_points, J_from_points, [&](auto&& out) {
      return cdts::cooperative_pointpair(X1, J_x1, X2, J_x2, out);
    });
  }
}

TEST(CooperativePointpair, NearlyAndExactlyCoincidentEndEffectors) {
  std::mt19937 rng(33);
  for (const double gap : {1e-3, 1e-6, 1e-9, 0.0}) {
    for (int trial = 0; trial < 20; ++trial) {
      ArmPair s{RandomChain::make(rng, 7), RandomChain::make(rng, 6),
                test::random_configuration<7>(rng, 7), test::random_configuration<6>(rng, 6)};
      // Relative motor with a translation of length `gap`: the end effectors nearly coincide.
      Motor<double> M_r = test::relative_motor_with_angle(rng, 1.0);
      const Eigen::Vector3d t = translation_vector(M_r).normalized() * gap;
      M_r = motor(rotor_part(M_r), t[0], t[1], t[2]);
      test::prescribe_relative_motor(s.c1, s.q1, s.c2, s.q2, M_r);
      expect_pointpair_jacobian_matches(s, "gap " + std::to_string(gap));
      const auto P = cdts::cooperative_pointpair(s.c1.evaluate<7>(s.q1), s.c2.evaluate<6>(s.q2));
      // P = X1 ∧ X2 vanishes linearly with the gap (its coefficients are differences of the two
      // points' coordinates); the slack is the rounding of two different chains' FK.
      const double size = test::coefficients(P).norm();
      EXPECT_LE(size, 20.0 * gap + 1e-13);
      EXPECT_GE(size, 0.05 * gap);
    }
  }
  // Exactly coincident: the same arm twice gives bitwise equal points, P = 0 and a finite
  // Jacobian whose two blocks are both X ∧ J_x (rank-deficient, section III-B).
  const RandomChain c = RandomChain::make(rng, 7);
  const Eigen::Matrix<double, 7, 1> q = test::random_configuration<7>(rng, 7);
  const auto arm = c.evaluate<7>(q);
  cdts::MultivectorJacobian<double, masks::point_pair, 14> J;
  const PointPair<double> P = cdts::cooperative_pointpair(arm, arm, &J);
  for (int k = 0; k < 10; ++k) EXPECT_EQ(P[k], 0.0);
  EXPECT_TRUE(J.allFinite());
  EXPECT_LT((J.leftCols<7>() + J.rightCols<7>()).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(CooperativePointpair, JacobianIsNotTheStackOfThePointJacobians) {
  // Section III-B: reaching a plane Π with the pointpair (Π × P = 0, eq. 19) and with the two
  // points stacked (Π ∧ X1 = 0, Π ∧ X2 = 0) gives different Gauss–Newton steps from the same
  // configuration, because each arm's block of J_p_q is wedged with the other arm's point.
  std::mt19937 rng(34);
  const RandomChain c1 = RandomChain::make(rng, 7), c2 = RandomChain::make(rng, 6);
  const Eigen::Matrix<double, 7, 1> q1 = test::random_configuration<7>(rng, 7);
  const Eigen::Matrix<double, 6, 1> q2 = test::random_configuration<6>(rng, 6);
  const auto a1 = c1.evaluate<7>(q1);
  const auto a2 = c2.evaluate<6>(q2);
  const Plane<double> plane_target = plane(std::array<double, 3>{0.2, 0.3, 1.0}, 0.1);

  cdts::MultivectorJacobian<double, masks::point, 7> J_x1;
  cdts::MultivectorJacobian<double, masks::point, 6> J_x2;
  const Point<double> X1 = cdts::end_effector_point(a1, &J_x1);
  const Point<double> X2 = cdts::end_effector_point(a2, &J_x2);
  cdts::MultivectorJacobian<double, masks::point_pair, 13> J_p;
  const PointPair<double> P = cdts::cooperative_pointpair(X1, J_x1, X2, J_x2, &J_p);

  // Cooperative residual Π × P and its Jacobian.
  constexpr Mask coop = product_mask_v<ProductKind::commutator, masks::plane, masks::point_pair>;
  const Multivector<double, coop> E = commutator(plane_target, P);
  Eigen::Matrix<double, mask_size(coop), 13> J_coop;
  cdts::commutator_columns<masks::point_pair>(plane_target, J_p, J_coop);
  // Stacked individual residuals Π ∧ X_k, each depending on its own arm only.
  constexpr Mask ind = product_mask_v<ProductKind::outer, masks::plane, masks::point>;
  const Multivector<double, ind> E1 = plane_target ^ X1, E2 = plane_target ^ X2;
  Eigen::Matrix<double, 2 * mask_size(ind), 13> J_ind = decltype(J_ind)::Zero();
  cdts::outer_right_columns<masks::point>(plane_target, J_x1, J_ind.block<mask_size(ind), 7>(0, 0));
  cdts::outer_right_columns<masks::point>(plane_target, J_x2,
                                          J_ind.block<mask_size(ind), 6>(mask_size(ind), 7));
  Eigen::VectorXd r_coop = test::coefficients(E);
  Eigen::VectorXd r_ind(2 * mask_size(ind));
  r_ind << test::coefficients(E1), test::coefficients(E2);

  const auto gauss_newton_step = [](const Eigen::MatrixXd& J, const Eigen::VectorXd& r) {
    return Eigen::VectorXd(-J.completeOrthogonalDecomposition().pseudoInverse() *
                           r);  // minimum-norm GN step
  };
  const Eigen::VectorXd step_coop = gauss_newton_step(J_coop, r_coop);
  const Eigen::VectorXd step_ind = gauss_newton_step(J_ind, r_ind);
  ASSERT_TRUE(step_coop.allFinite() && step_ind.allFinite());
  const double difference = (step_coop - step_ind).norm() / step_ind.norm();
  EXPECT_GT(difference, 0.1) << "cooperative and stacked steps should differ";
  // Both blocks of the pointpair Jacobian mix in the other arm's point: arm 1's block depends on
  // X2.
  Eigen::Matrix<double, 10, 13> J_p_moved;
  const Point<double> X2_moved = point(1.0, 2.0, 3.0);
  (void)cdts::cooperative_pointpair(X1, J_x1, X2_moved, J_x2, &J_p_moved);
  EXPECT_GT((J_p_moved.leftCols<7>() - J_p.leftCols<7>()).norm(), 1e-3);
}

}  // namespace
}  // namespace conga
