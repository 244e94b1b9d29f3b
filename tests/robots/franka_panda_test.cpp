// Tests of conga/robots/franka_panda.hpp: the built-in Panda against the Pinocchio oracle
// (tests/data/panda_pinocchio_reference.json, see its README), the reference numbers of the limits
// and inertials, and its Jacobians against central differences inside and at the joint limits.
#include "conga/robots/franka_panda.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

#include "common/jacobian_tester.hpp"
#include "conga/algebra/eigen.hpp"
#if defined(CONGA_TEST_HAVE_CERES)
#include <ceres/jet.h>
#endif

namespace conga {
namespace {

using robots::franka_panda;
using robots::PandaEndEffector;
using robots::PandaVariant;

constexpr double kOracleTol = 1e-9;  // the oracle README's suggested tolerance

const nlohmann::json& oracle() {
  static const nlohmann::json data = [] {
    std::ifstream in(std::string(CONGA_TEST_DATA_DIR) + "/panda_pinocchio_reference.json");
    if (!in) throw std::runtime_error("cannot open tests/data/panda_pinocchio_reference.json");
    return nlohmann::json::parse(in);
  }();
  return data;
}

Eigen::MatrixXd matrix(const nlohmann::json& rows) {
  Eigen::MatrixXd M(rows.size(), rows[0].size());
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (std::size_t c = 0; c < rows[r].size(); ++c)
      M(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = rows[r][c].get<double>();
  return M;
}

Eigen::Matrix<double, 7, 1> vector7(const nlohmann::json& v) {
  Eigen::Matrix<double, 7, 1> q;
  for (int i = 0; i < 7; ++i) q[i] = v[static_cast<std::size_t>(i)].get<double>();
  return q;
}

/// The chain whose end effector is the oracle frame `frame`.
Chain<double, 7> chain_for_frame(const std::string& frame, PandaVariant variant) {
  if (frame == "panda_link8") return franka_panda(PandaEndEffector::flange, variant);
  if (frame == "panda_hand") return franka_panda(PandaEndEffector::hand, variant);
  if (frame == "panda_hand_tcp") return franka_panda(PandaEndEffector::tcp, variant);
  Chain<double, 7> chain = franka_panda(PandaEndEffector::flange, variant);
  chain.set_tool(identity_motor<double>(), "panda_link7");
  return chain;
}

class PandaOracle : public ::testing::TestWithParam<std::string> {};

TEST_P(PandaOracle, PosesAndWorldAlignedJacobiansMatchPinocchio) {
  const std::string variant_name = GetParam();
  const PandaVariant variant =
      variant_name == "arm_hand" ? PandaVariant::arm_hand : PandaVariant::arm_only;
  const auto& configs = oracle()["variants"][variant_name]["configs"];
  ASSERT_EQ(configs.size(), 5u);
  int checked = 0;
  for (const auto& [config_name, config] : configs.items()) {
    const Eigen::Matrix<double, 7, 1> q = vector7(config["q"]);
    for (const auto& [frame, pose] : config["frame_pose"].items()) {
      const Chain<double, 7> chain = chain_for_frame(frame, variant);
      Chain<double, 7>::GeometricJacobian J;
      const Motor<double> M = chain.end_effector(q, &J, JacobianFrame::world_aligned);
      const std::string what = variant_name + "/" + config_name + "/" + frame;
      EXPECT_LT((to_matrix(M) - matrix(pose)).cwiseAbs().maxCoeff(), kOracleTol) << what;
      EXPECT_LT((Eigen::MatrixXd(J) - matrix(config["frame_jacobian_world_aligned"][frame]))
                    .cwiseAbs()
                    .maxCoeff(),
                kOracleTol)
          << what;
      // The same frame reached by name on the default (TCP) chain.
      const Chain<double, 7> tcp_chain = franka_panda(PandaEndEffector::tcp, variant);
      EXPECT_LT((to_matrix(tcp_chain.frame_motor(q, frame)) - matrix(pose)).cwiseAbs().maxCoeff(),
                kOracleTol)
          << what;
      ++checked;
    }
    const Chain<double, 7> chain = franka_panda(PandaEndEffector::tcp, variant);
    const auto links = chain.link_motors(q);
    for (int i = 0; i < 7; ++i) {
      const std::string name = "panda_link" + std::to_string(i + 1);
      EXPECT_LT((to_matrix(links[static_cast<std::size_t>(i)]) - matrix(config["link_pose"][name]))
                    .cwiseAbs()
                    .maxCoeff(),
                kOracleTol)
          << variant_name << "/" << config_name << "/" << name;
    }
  }
  EXPECT_EQ(checked, variant == PandaVariant::arm_hand ? 20 : 10);
}

TEST_P(PandaOracle, MovingMassMatches) {
  const std::string variant_name = GetParam();
  const Chain<double, 7> chain =
      franka_panda(PandaEndEffector::tcp,
                   variant_name == "arm_hand" ? PandaVariant::arm_hand : PandaVariant::arm_only);
  double mass = 0;
  for (const auto& j : chain.joints()) mass += j.inertial.mass;
  EXPECT_NEAR(mass, oracle()["variants"][variant_name]["total_moving_mass"].get<double>(), 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Variants, PandaOracle, ::testing::Values("arm_hand", "arm_only"));

TEST(FrankaPanda, NamesFramesAndHome) {
  const Chain<double, 7> panda = franka_panda();
  EXPECT_EQ(panda.name(), "franka_panda");
  EXPECT_EQ(panda.base_link(), "panda_link0");
  EXPECT_EQ(panda.tool_name(), "panda_hand_tcp");
  EXPECT_EQ(panda.joint_names()[0], "panda_joint1");
  EXPECT_EQ(panda.link_names()[6], "panda_link7");
  for (const char* f :
       {"panda_link8", "panda_hand", "panda_hand_tcp", "panda_leftfinger", "panda_rightfinger"})
    EXPECT_GE(panda.frame_index(f), 0) << f;
  EXPECT_EQ(
      franka_panda(PandaEndEffector::tcp, PandaVariant::arm_only).frame_index("panda_leftfinger"),
      -1);
  // §2: at q_home the flange is at (0.30689, 0, 0.59028), the TCP at (0.30689, 0, 0.48688) with
  // its z axis pointing straight down.
  const auto q = robots::franka_panda_home();
  const Eigen::Isometry3d tcp = to_isometry(panda.end_effector(q));
  EXPECT_LT((tcp.translation() - Eigen::Vector3d(0.30689, 0, 0.48688)).norm(), 1e-5);
  EXPECT_LT((tcp.linear().col(2) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-12);
  const Eigen::Isometry3d flange = to_isometry(panda.frame_motor(q, "panda_link8"));
  EXPECT_LT((flange.translation() - Eigen::Vector3d(0.30689, 0, 0.59028)).norm(), 1e-5);
  EXPECT_TRUE(panda.within(q));
  EXPECT_FALSE(panda.within(Eigen::Matrix<double, 7, 1>::Zero()));  // q4 = 0 is out of range
}

TEST(FrankaPanda, LimitsAreTheFciTable) {
  const Chain<double, 7> panda = franka_panda();
  Eigen::Matrix<double, 7, 1> lower, upper, velocity, acceleration, jerk, effort, effort_rate;
  lower << -2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973;
  upper << 2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973;
  velocity << 2.1750, 2.1750, 2.1750, 2.1750, 2.6100, 2.6100, 2.6100;
  acceleration << 15, 7.5, 10, 12.5, 15, 20, 20;
  jerk << 7500, 3750, 5000, 6250, 7500, 10000, 10000;
  effort << 87, 87, 87, 87, 12, 12, 12;
  effort_rate.setConstant(1000);
  EXPECT_EQ(panda.lower_limits(), lower);
  EXPECT_EQ(panda.upper_limits(), upper);
  EXPECT_EQ(panda.velocity_limits(), velocity);
  EXPECT_EQ(panda.acceleration_limits(), acceleration);
  EXPECT_EQ(panda.jerk_limits(), jerk);
  EXPECT_EQ(panda.effort_limits(), effort);
  EXPECT_EQ(panda.effort_rate_limits(), effort_rate);
}

/// Spatial inertia 6×6 about the frame origin, [m·1, −m[c]×; m[c]×, I_c − m[c]×²], of an
/// inertial given in a frame with pose (R, p) relative to the target frame: an independent way
/// to add rigid bodies.
Eigen::Matrix<double, 6, 6> spatial(const LinkInertial<double>& I,
                                    const Eigen::Matrix3d& R,
                                    const Eigen::Vector3d& p) {
  const Eigen::Vector3d c = R * I.com + p;
  Eigen::Matrix3d C;
  C << 0, -c.z(), c.y(), c.z(), 0, -c.x(), -c.y(), c.x(), 0;
  Eigen::Matrix<double, 6, 6> S;
  S.topLeftCorner<3, 3>() = I.mass * Eigen::Matrix3d::Identity();
  S.topRightCorner<3, 3>() = -I.mass * C;
  S.bottomLeftCorner<3, 3>() = I.mass * C;
  S.bottomRightCorner<3, 3>() = R * I.inertia * R.transpose() - I.mass * C * C;
  return S;
}

TEST(FrankaPanda, InertialsAreSetAAndTheHandIsMergedIntoLinkSeven) {
  const Chain<double, 7> arm = franka_panda(PandaEndEffector::tcp, PandaVariant::arm_only);
  const Chain<double, 7> hand = franka_panda(PandaEndEffector::tcp, PandaVariant::arm_hand);
  // Spot values of Gaz et al. set A.
  EXPECT_EQ(arm.joint(0).inertial.mass, 4.970684);
  EXPECT_EQ(arm.joint(3).inertial.com.y(), 1.04419e-01);
  EXPECT_EQ(arm.joint(6).inertial.inertia(0, 2), -1.1960e-03);
  EXPECT_EQ(arm.joint(6).inertial.inertia(2, 0), -1.1960e-03);
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(arm.joint(i).inertial.mass, hand.joint(i).inertial.mass);
    EXPECT_EQ(arm.joint(i).inertial.inertia, hand.joint(i).inertial.inertia);
  }
  // Link 7 + hand (flange · RotZ(−π/4)) + two fingers 0.0584 up the hand's z axis.
  const Eigen::Matrix3d Rz =
      Eigen::AngleAxisd(-EIGEN_PI / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d flange(0, 0, 0.107);
  LinkInertial<double> hand_body, finger;
  hand_body.mass = 0.73;
  hand_body.com = Eigen::Vector3d(-0.01, 0, 0.03);
  hand_body.inertia = Eigen::Vector3d(0.001, 0.0025, 0.0017).asDiagonal();
  finger.mass = 0.015;
  finger.inertia = Eigen::Vector3d(2.375e-06, 2.375e-06, 7.5e-07).asDiagonal();
  const Eigen::Matrix<double, 6, 6> expected =
      spatial(arm.joint(6).inertial, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero()) +
      spatial(hand_body, Rz, flange) +
      2 * spatial(finger, Rz, flange + Eigen::Vector3d(0, 0, 0.0584));
  const Eigen::Matrix<double, 6, 6> ours =
      spatial(hand.joint(6).inertial, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
  EXPECT_LT((ours - expected).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_NEAR(hand.joint(6).inertial.mass, 0.735522 + 0.73 + 0.03, 1e-15);
}

TEST(FrankaPanda, JacobiansMatchCentralDifferencesInsideAndAtTheLimits) {
  for (PandaEndEffector ee :
       {PandaEndEffector::flange, PandaEndEffector::hand, PandaEndEffector::tcp}) {
    const Chain<double, 7> panda = franka_panda(ee);
    std::vector<Eigen::Matrix<double, 7, 1>> configs;
    std::mt19937 rng(42 + static_cast<unsigned>(ee));
    for (int trial = 0; trial < 200; ++trial) {
      Eigen::Matrix<double, 7, 1> q;
      for (int i = 0; i < 7; ++i)
        q[i] = std::uniform_real_distribution<double>(panda.joint(i).limits.lower,
                                                      panda.joint(i).limits.upper)(rng);
      configs.push_back(q);
    }
    for (int corner = 0; corner < 128; ++corner) {  // every corner of the limit box
      Eigen::Matrix<double, 7, 1> q;
      for (int i = 0; i < 7; ++i)
        q[i] = (corner >> i) & 1 ? panda.joint(i).limits.upper : panda.joint(i).limits.lower;
      configs.push_back(q);
    }
    for (std::size_t c = 0; c < configs.size(); ++c) {
      const Eigen::VectorXd q = configs[c];
      const std::string what =
          "ee " + std::to_string(static_cast<int>(ee)) + " config " + std::to_string(c);
      Chain<double, 7>::MotorJacobian J_m_q;
      (void)panda.end_effector(q, &J_m_q);
      EXPECT_TRUE(test::jacobian_near(J_m_q,
                                      test::central_difference(
                                          [&](const Eigen::VectorXd& x) {
                                            return Eigen::VectorXd(as_eigen(panda.end_effector(x)));
                                          },
                                          q),
                                      1e-7, what + " motor"));
      // Geometric: linear part = ∂t/∂q; angular part from ∂R/∂q Rᵀ (world) or Rᵀ ∂R/∂q (body).
      const Eigen::Isometry3d X = to_isometry(panda.end_effector(q));
      const Eigen::MatrixXd dt = test::central_difference(
          [&](const Eigen::VectorXd& x) {
            return Eigen::VectorXd(to_isometry(panda.end_effector(x)).translation());
          },
          q);
      const Eigen::MatrixXd dR = test::central_difference(
          [&](const Eigen::VectorXd& x) {
            const Eigen::Matrix3d R = to_isometry(panda.end_effector(x)).linear();
            return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(R.data(), 9));
          },
          q);
      Eigen::MatrixXd world(6, 7), body(6, 7);
      for (int i = 0; i < 7; ++i) {
        const Eigen::Matrix3d W =
            Eigen::Map<const Eigen::Matrix3d>(dR.col(i).data()) * X.linear().transpose();
        const Eigen::Vector3d w(W(2, 1), W(0, 2), W(1, 0));
        world.col(i) << dt.col(i), w;
        body.col(i) << X.linear().transpose() * dt.col(i), X.linear().transpose() * w;
      }
      EXPECT_TRUE(test::jacobian_near(panda.geometric_jacobian(q, JacobianFrame::world_aligned),
                                      world, 1e-7, what + " world_aligned"));
      EXPECT_TRUE(test::jacobian_near(panda.geometric_jacobian(q, JacobianFrame::body), body, 1e-7,
                                      what + " body"));
    }
  }
}

TEST(FrankaPanda, FloatAndJetModelsAgreeWithDouble) {
  const Chain<double, 7> panda = franka_panda();
  const Chain<float, 7> panda_f = franka_panda<float>();
  const auto q = robots::franka_panda_home();
  const auto qf = robots::franka_panda_home<float>();
  const Motor<double> M = panda.end_effector(q);
  const Motor<float> Mf = panda_f.end_effector(qf);
  for (int k = 0; k < 8; ++k) EXPECT_NEAR(Mf[k], M[k], 1e-6);
  EXPECT_FLOAT_EQ(panda_f.joint(6).inertial.mass, static_cast<float>(panda.joint(6).inertial.mass));
#if defined(CONGA_TEST_HAVE_CERES)
  using Jet = ceres::Jet<double, 7>;
  const Chain<Jet, 7> panda_j = franka_panda<Jet>();
  Eigen::Matrix<Jet, 7, 1> qj;
  for (int i = 0; i < 7; ++i) qj[i] = Jet(q[i], i);
  Chain<double, 7>::MotorJacobian J;
  (void)panda.end_effector(q, &J);
  const Motor<Jet> Mj = panda_j.end_effector(qj);
  for (int k = 0; k < 8; ++k)
    for (int i = 0; i < 7; ++i) EXPECT_NEAR(Mj[k].v[i], J(k, i), 1e-14);
#endif
}

}  // namespace
}  // namespace conga
