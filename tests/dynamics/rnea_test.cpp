// Inverse dynamics: RNEA, gravity torque and nonlinear effects.
#include "conga/dynamics/rnea.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "conga/dynamics/crba.hpp"
#include "conga/dynamics/energy.hpp"
#include "dynamics/reference_fixture.hpp"
#include "dynamics/test_util.hpp"

#ifdef CONGA_HAVE_CERES
#include <ceres/jet.h>
#endif

namespace {

using conga::dynamics::Data;
using conga::dynamics::ExternalWrench;
using conga::dynamics::Model;
using conga::dynamics::WrenchFrame;
using conga::test::Mat7;
using conga::test::PandaVariant;
using conga::test::Vec7;

constexpr double kOracleTol = 1e-9;  // the README's suggested tolerance; we see ~1e-13

class RneaOracle : public ::testing::TestWithParam<PandaVariant> {};

TEST_P(RneaOracle, GravityNonlinearEffectsAndRneaMatchPinocchio) {
  const auto& ref = conga::test::pinocchio_reference();
  const auto model = conga::test::panda_dynamics_model<double>(GetParam());
  Data<double, 7> data(model);
  const Vec7 v = conga::test::ref_vector(ref["v_fixed"]);
  const Vec7 a = conga::test::ref_vector(ref["a_fixed"]);
  double worst = 0;
  for (const auto& name : conga::test::reference_configs()) {
    SCOPED_TRACE(name);
    const auto& c = ref["variants"][conga::test::variant_key(GetParam())]["configs"][name];
    const Vec7 q = conga::test::ref_vector(c["q"]);
    const Vec7 g = gravity_torque(model, data, q);
    const Vec7 h = nonlinear_effects(model, data, q, v);
    const Vec7 tau = rnea(model, data, q, v, a);
    const Vec7 g_ref = conga::test::ref_vector(c["gravity_torque"]);
    const Vec7 h_ref = conga::test::ref_vector(c["nonlinear_effects"]);
    const Vec7 tau_ref = conga::test::ref_vector(c["rnea"]);
    EXPECT_LT((g - g_ref).cwiseAbs().maxCoeff(), kOracleTol) << g.transpose();
    EXPECT_LT((h - h_ref).cwiseAbs().maxCoeff(), kOracleTol) << h.transpose();
    EXPECT_LT((tau - tau_ref).cwiseAbs().maxCoeff(), kOracleTol) << tau.transpose();
    worst = std::max({worst, (g - g_ref).cwiseAbs().maxCoeff(), (h - h_ref).cwiseAbs().maxCoeff(),
                      (tau - tau_ref).cwiseAbs().maxCoeff()});
  }
  RecordProperty("worst_abs_error", std::to_string(worst));
  std::cout << "[ rnea vs pinocchio " << conga::test::variant_key(GetParam())
            << " ] worst |Δ| = " << worst << " N·m\n";
}

INSTANTIATE_TEST_SUITE_P(Panda,
                         RneaOracle,
                         ::testing::Values(PandaVariant::arm_hand, PandaVariant::arm_only),
                         [](const auto& info) {
                           return std::string(conga::test::variant_key(info.param));
                         });

// Rotating the base and gravity by the same rotation is a rigid motion of the whole experiment:
// nothing the joints feel may change.
TEST(Rnea, RotatingBaseAndGravityTogetherLeavesTorquesUnchanged) {
  std::mt19937 rng(5);
  auto model = conga::test::panda_dynamics_model<double>();
  const auto reference = model;
  Data<double, 7> data(model), data_ref(reference);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Matrix3d R = conga::test::random_rotation(rng);
    const Eigen::Matrix3d base = conga::test::random_rotation(rng);
    const Eigen::Vector3d g0(0, 0, -9.81);
    auto tilted = reference;
    tilted.set_base(base, Eigen::Vector3d(0.3, -0.2, 1.0));
    tilted.set_gravity(g0);
    model.set_base(R * base, Eigen::Vector3d(-1.0, 2.0, 0.5));
    model.set_gravity(R * g0);
    const Vec7 q = conga::test::random_panda_q(rng);
    const Vec7 v = conga::test::random_vector(rng, 2.0);
    const Vec7 a = conga::test::random_vector(rng, 5.0);
    Data<double, 7> d1(tilted), d2(model);
    const Vec7 t1 = rnea(tilted, d1, q, v, a);
    const Vec7 t2 = rnea(model, d2, q, v, a);
    EXPECT_LT((t1 - t2).cwiseAbs().maxCoeff(), 1e-12);
  }
}

// A tilted base with gravity left alone: predicted by two computations that do not use the base
// pose at all — (1) the tilt folded into joint 1's origin of a model with an identity base,
// (2) the untilted model with gravity rotated the opposite way, g_base = Rᵀ g.
TEST(Rnea, TiltedBaseMatchesTiltFoldedIntoTheChainAndCounterRotatedGravity) {
  std::mt19937 rng(6);
  const auto upright = conga::test::panda_dynamics_model<double>();
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Matrix3d R = conga::test::random_rotation(rng);
    const Eigen::Vector3d t(0.1, 0.5, 1.0);
    auto tilted = upright;
    tilted.set_base(R, t);

    auto bodies = upright.bodies();
    bodies[0].origin_rotation = R * bodies[0].origin_rotation;
    bodies[0].origin_translation = R * bodies[0].origin_translation + t;
    const Model<double, 7> folded(bodies);

    auto counter = upright;
    counter.set_gravity(R.transpose() * upright.gravity());

    const Vec7 q = conga::test::random_panda_q(rng);
    const Vec7 v = conga::test::random_vector(rng, 2.0);
    const Vec7 a = conga::test::random_vector(rng, 5.0);
    Data<double, 7> d1(tilted), d2(folded), d3(counter), d4(upright);
    const Vec7 tau_tilted = rnea(tilted, d1, q, v, a);
    EXPECT_LT((tau_tilted - rnea(folded, d2, q, v, a)).cwiseAbs().maxCoeff(), 1e-11);
    EXPECT_LT((tau_tilted - rnea(counter, d3, q, v, a)).cwiseAbs().maxCoeff(), 1e-12);
    // ... and the tilt really matters (a peer seeding gravity in the first body's frame would
    // return the upright torques here).
    if (Eigen::AngleAxisd(R).angle() > 0.2) {
      EXPECT_GT((tau_tilted - rnea(upright, d4, q, v, a)).cwiseAbs().maxCoeff(), 0.1);
    }
  }
}

// g(q) = ∂U/∂q with U = −Σ m g·c in world coordinates: independent of RNEA, and it sees the
// whole base pose.
TEST(Rnea, GravityTorqueIsTheGradientOfPotentialEnergyForTiltedBases) {
  std::mt19937 rng(7);
  auto model = conga::test::panda_dynamics_model<double>();
  Data<double, 7> data(model);
  for (int trial = 0; trial < 30; ++trial) {
    model.set_base(conga::test::random_rotation(rng), Eigen::Vector3d(0.2, 0.1, 0.9));
    const Vec7 q = conga::test::random_panda_q(rng);
    const Vec7 g = gravity_torque(model, data, q);
    Vec7 grad;
    const double h = 1e-6;
    for (int i = 0; i < 7; ++i) {
      Vec7 qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      grad[i] = (potential_energy(model, data, qp) - potential_energy(model, data, qm)) / (2 * h);
    }
    EXPECT_LT((g - grad).cwiseAbs().maxCoeff(), 1e-7);
  }
}

// C(q, q̇) q̇ from the Euler–Lagrange equations, by finite differences of M(q) alone:
// C q̇ = Ṁ q̇ − ½ ∂(q̇ᵀ M q̇)/∂q.
TEST(Rnea, VelocityTermsMatchEulerLagrangeFromTheMassMatrix) {
  std::mt19937 rng(8);
  const auto model = conga::test::panda_dynamics_model<double>();
  Data<double, 7> data(model);
  for (int trial = 0; trial < 30; ++trial) {
    const Vec7 q = conga::test::random_panda_q(rng);
    const Vec7 v = conga::test::random_vector(rng, 2.0);
    // Copy: both calls return a reference to data.tau.
    const Vec7 nle = nonlinear_effects(model, data, q, v);
    const Vec7 coriolis = nle - gravity_torque(model, data, q);
    const double h = 1e-6;
    Mat7 Mdot = Mat7::Zero();
    Vec7 grad;
    for (int k = 0; k < 7; ++k) {
      Vec7 qp = q, qm = q;
      qp[k] += h;
      qm[k] -= h;
      const Mat7 Mp = mass_matrix(model, data, qp);
      const Mat7 Mm = mass_matrix(model, data, qm);
      Mdot += v[k] * (Mp - Mm) / (2 * h);
      grad[k] = 0.5 * v.dot((Mp - Mm) * v) / (2 * h);
    }
    const Vec7 expected = Mdot * v - grad;
    EXPECT_LT((coriolis - expected).cwiseAbs().maxCoeff(), 1e-7);
  }
}

// External wrench w on the tool: τ(w) − τ(0) = −Jᵀ w, with J from finite differences of an
// independent forward kinematics, in both wrench frames.
TEST(Rnea, ExternalWrenchEntersAsMinusJacobianTransposeTimesWrench) {
  std::mt19937 rng(9);
  auto model = conga::test::panda_dynamics_model<double>();
  Eigen::Matrix3d tool_R = conga::test::rotation_rpy<double>(0, 0, -M_PI / 4);
  model.set_tool(tool_R, Eigen::Vector3d(0, 0, 0.107) + tool_R * Eigen::Vector3d(0, 0, 0.1034));
  Data<double, 7> data(model);
  for (int trial = 0; trial < 20; ++trial) {
    model.set_base(conga::test::random_rotation(rng), Eigen::Vector3d(0.0, 0.4, 1.0));
    const Vec7 q = conga::test::random_panda_q(rng);
    const Vec7 v = conga::test::random_vector(rng, 2.0);
    const Vec7 a = conga::test::random_vector(rng, 5.0);
    Eigen::Matrix<double, 6, 1> w;
    for (int i = 0; i < 6; ++i) w[i] = std::uniform_real_distribution<double>(-20, 20)(rng);
    const Eigen::MatrixXd J = conga::test::tool_jacobian_world_aligned_fd(model, q);
    const Eigen::Matrix3d Rt = conga::test::world_T_tool(model, q).linear();
    Eigen::MatrixXd J_body(6, 7);
    J_body.topRows<3>() = Rt.transpose() * J.topRows<3>();
    J_body.bottomRows<3>() = Rt.transpose() * J.bottomRows<3>();
    const Vec7 tau0 = rnea(model, data, q, v, a);
    const ExternalWrench<double> world{w, WrenchFrame::world_aligned};
    const ExternalWrench<double> body{w, WrenchFrame::body};
    const Vec7 tau_world = rnea(model, data, q, v, a, &world);
    const Vec7 tau_body = rnea(model, data, q, v, a, &body);
    EXPECT_LT((tau_world - tau0 + J.transpose() * w).cwiseAbs().maxCoeff(), 1e-7);
    EXPECT_LT((tau_body - tau0 + J_body.transpose() * w).cwiseAbs().maxCoeff(), 1e-7);
    // nonlinear_effects takes the same wrench.
    const Vec7 h_world = nonlinear_effects(model, data, q, v, &world);
    const Vec7 h_free = nonlinear_effects(model, data, q, v);
    EXPECT_LT((h_world - h_free + J.transpose() * w).cwiseAbs().maxCoeff(), 1e-7);
  }
}

TEST(Rnea, RunTimeSizedModelGivesTheSameTorquesAndChecksSizes) {
  const auto fixed = conga::test::panda_dynamics_model<double>();
  std::vector<conga::dynamics::Body<double>> bodies(fixed.bodies().begin(), fixed.bodies().end());
  Model<double> dynamic(bodies);
  dynamic.set_tool(fixed.tool_rotation(), fixed.tool_translation());
  Data<double, 7> df(fixed);
  Data<double> dd(dynamic);
  std::mt19937 rng(10);
  for (int trial = 0; trial < 10; ++trial) {
    const Vec7 q = conga::test::random_panda_q(rng);
    const Vec7 v = conga::test::random_vector(rng, 2.0);
    const Vec7 a = conga::test::random_vector(rng, 5.0);
    const Eigen::VectorXd qx = q, vx = v, ax = a;
    EXPECT_LT((rnea(fixed, df, q, v, a) - rnea(dynamic, dd, qx, vx, ax)).cwiseAbs().maxCoeff(),
              1e-14);
    EXPECT_LT(
        (gravity_torque(fixed, df, q) - gravity_torque(dynamic, dd, qx)).cwiseAbs().maxCoeff(),
        1e-14);
  }
  const Eigen::VectorXd short_q = Eigen::VectorXd::Zero(6);
  const Eigen::VectorXd ok = Eigen::VectorXd::Zero(7);
  EXPECT_THROW(rnea(dynamic, dd, short_q, ok, ok), std::invalid_argument);
  EXPECT_THROW(rnea(dynamic, dd, ok, short_q, ok), std::invalid_argument);
  EXPECT_THROW(gravity_torque(dynamic, dd, short_q), std::invalid_argument);
}

// gravity_torque copies a block, a map or a run-time sized vector into a JointVector before the
// sweep (status.hpp, joint_vector_argument: the one argument type conga::precompiled holds): each
// form gives the plain vector's torques to the last bit, and a wrong size is still refused.
TEST(Rnea, GravityOfABlockAMapOrARunTimeVectorIsThePlainVectorsToTheBit) {
  std::mt19937 rng(47);
  const auto model = conga::test::panda_dynamics_model<double>();
  Data<double, 7> data(model);
  Eigen::Matrix<double, 14, 1> dual;
  dual << conga::test::random_panda_q(rng), conga::test::random_panda_q(rng);
  const Vec7 q = dual.tail<7>();
  const Vec7 expected = conga::dynamics::gravity_torque(model, data, q);
  const Eigen::Map<const Vec7> mapped(dual.data() + 7);
  const Eigen::VectorXd run_time = q;
  EXPECT_EQ(Vec7(conga::dynamics::gravity_torque(model, data, dual.tail<7>())), expected);
  EXPECT_EQ(Vec7(conga::dynamics::gravity_torque(model, data, mapped)), expected);
  ASSERT_EQ(conga::dynamics::try_gravity_torque(model, data, run_time),
            conga::dynamics::Status::ok);
  EXPECT_EQ(data.tau, expected);
  const Eigen::VectorXd too_short = q.head<6>();
  EXPECT_THROW(conga::dynamics::gravity_torque(model, data, too_short), std::invalid_argument);
  EXPECT_EQ(conga::dynamics::try_gravity_torque(model, data, too_short),
            conga::dynamics::Status::wrong_size);
  EXPECT_TRUE(data.tau.isZero());
}

TEST(Rnea, NonFiniteInputThrowsNamingTheEntry) {
  const auto model = conga::test::panda_dynamics_model<double>();
  Data<double, 7> data(model);
  Vec7 bad = Vec7::Zero();
  bad[3] = std::numeric_limits<double>::quiet_NaN();
  const auto message = [&](auto&& call) {
    try {
      call();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  EXPECT_EQ(message([&] { rnea(model, data, bad, Vec7::Zero(), Vec7::Zero()); }),
            "conga::dynamics: q[3] is not finite");
  EXPECT_EQ(message([&] { rnea(model, data, Vec7::Zero(), bad, Vec7::Zero()); }),
            "conga::dynamics: qd[3] is not finite");
  EXPECT_EQ(message([&] { rnea(model, data, Vec7::Zero(), Vec7::Zero(), bad); }),
            "conga::dynamics: qdd[3] is not finite");
  EXPECT_EQ(message([&] { gravity_torque(model, data, bad); }),
            "conga::dynamics: q[3] is not finite");
  ExternalWrench<double> ext;
  ext.wrench[5] = INFINITY;
  EXPECT_EQ(message([&] { rnea(model, data, Vec7::Zero(), Vec7::Zero(), Vec7::Zero(), &ext); }),
            "conga::dynamics: external wrench entry 5 is not finite");
}

TEST(Rnea, FloatAgreesWithDouble) {
  const auto model = conga::test::panda_dynamics_model<double>();
  const auto model_f = model.cast<float>();
  Data<double, 7> data(model);
  Data<float, 7> data_f(model_f);
  std::mt19937 rng(11);
  double worst = 0;
  for (int trial = 0; trial < 50; ++trial) {
    const Vec7 q = conga::test::random_panda_q(rng);
    const Vec7 v = conga::test::random_vector(rng, 2.0);
    const Vec7 a = conga::test::random_vector(rng, 5.0);
    const Vec7 tau = rnea(model, data, q, v, a);
    const Eigen::Matrix<float, 7, 1> tau_f =
        rnea(model_f, data_f, q.cast<float>(), v.cast<float>(), a.cast<float>());
    worst = std::max(worst, conga::test::mixed_error(tau_f.cast<double>(), tau));
  }
  // float carries ~7 digits; a few dozen roundings per torque.
  EXPECT_LT(worst, 2e-5);
  std::cout << "[ float vs double rnea ] worst mixed error " << worst << "\n";
}

#ifdef CONGA_HAVE_CERES
// ceres::Jet: values equal double, and the derivatives of g(q) equal finite differences.
TEST(Rnea, JetGivesDoubleValuesAndCorrectDerivatives) {
  using Jet = ceres::Jet<double, 7>;
  const auto model = conga::test::panda_dynamics_model<double>();
  const auto model_j = model.cast<Jet>();
  Data<double, 7> data(model);
  Data<Jet, 7> data_j(model_j);
  std::mt19937 rng(12);
  for (int trial = 0; trial < 10; ++trial) {
    const Vec7 q = conga::test::random_panda_q(rng);
    const Vec7 v = conga::test::random_vector(rng, 2.0);
    const Vec7 a = conga::test::random_vector(rng, 5.0);
    Eigen::Matrix<Jet, 7, 1> qj, vj, aj;
    for (int i = 0; i < 7; ++i) {
      qj[i] = Jet(q[i], i);
      vj[i] = Jet(v[i]);
      aj[i] = Jet(a[i]);
    }
    const Eigen::Matrix<Jet, 7, 1> tau_j = rnea(model_j, data_j, qj, vj, aj);
    const Vec7 tau = rnea(model, data, q, v, a);
    Mat7 dtau_dq_fd;
    for (int k = 0; k < 7; ++k) {
      Vec7 qp = q, qm = q;
      qp[k] += 1e-6;
      qm[k] -= 1e-6;
      const Vec7 tp = rnea(model, data, qp, v, a);
      const Vec7 tm = rnea(model, data, qm, v, a);
      dtau_dq_fd.col(k) = (tp - tm) / 2e-6;
    }
    for (int i = 0; i < 7; ++i) {
      EXPECT_NEAR(tau_j[i].a, tau[i], 1e-12);
      for (int k = 0; k < 7; ++k) EXPECT_NEAR(tau_j[i].v[k], dtau_dq_fd(i, k), 1e-6);
    }
  }
}
#endif

}  // namespace

namespace {
// Issue 15: a 5-entry Eigen::VectorXd given to a 7-joint fixed-size model was converted to a
// 7-vector before any size check: Release read past its end and returned numbers.
TEST(Rnea, FixedSizeModelRejectsAWronglySizedRunTimeVector) {
  const auto model = conga::test::panda_dynamics_model<double>();
  Data<double, 7> data(model);
  const Eigen::VectorXd short_q = Eigen::VectorXd::Zero(5);
  const Vec7 ok = Vec7::Zero();
  EXPECT_THROW(rnea(model, data, short_q, ok, ok), std::invalid_argument);
  EXPECT_THROW(rnea(model, data, ok, short_q, ok), std::invalid_argument);
  EXPECT_THROW(rnea(model, data, ok, ok, short_q), std::invalid_argument);
  EXPECT_THROW(gravity_torque(model, data, short_q), std::invalid_argument);
  EXPECT_THROW(nonlinear_effects(model, data, ok, short_q), std::invalid_argument);
}
}  // namespace
