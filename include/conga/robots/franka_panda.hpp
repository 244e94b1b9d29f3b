#pragma once
/// conga's built-in Franka Emika Panda (FER): a Chain<T, 7> that needs no file at run time.
///
/// Numbers (also in robots/franka_panda/panda.urdf, which a test compares against this model):
/// - joint origins and axes of franka_description (= Franka's modified-DH frames);
/// - joint limits of Franka's FCI documentation ("Limits for Panda"): position, velocity,
///   acceleration, jerk, torque and torque rate;
/// - inertials of links 1–7: the feasible parameters p̂ of Gaz et al., IEEE RA-L 4(4), 2019
///   ("set A"), com in the link frame, inertia about the com in link axes;
/// - link0, hand and finger inertials: franka_ros' approximate values.
///
/// Frames: base link `panda_link0` (= the chain's base frame), moving links `panda_link1…7`, and
/// fixed frames on link 7: `panda_link8` (flange = link7 · Trans(0, 0, 0.107)), `panda_hand`
/// (flange · RotZ(−π/4)), `panda_hand_tcp` (hand · Trans(0, 0, 0.1034), libfranka's default
/// F_T_EE) and, with the hand, `panda_leftfinger` / `panda_rightfinger` (hand · Trans(0, 0,
/// 0.0584), fingers closed).
#include <cmath>
#include <numbers>
#include <string>

#include <Eigen/Core>

#include "conga/algebra/motor.hpp"
#include "conga/kinematics/chain.hpp"

namespace conga::robots {

/// Which frame is the chain's end effector (its tool motor).
enum class PandaEndEffector {
  flange,  ///< panda_link8
  hand,    ///< panda_hand
  tcp,     ///< panda_hand_tcp (default)
};

/// Which bodies carry mass (matches the two variants of the Pinocchio oracle).
enum class PandaVariant {
  /// Links 1–7 plus the hand and both fingers (locked closed) merged rigidly into link 7; moving
  /// mass 16.822132 kg.
  arm_hand,
  /// Links 1–7 only; the flange and any tool are massless; moving mass 16.062132 kg.
  arm_only,
};

/// q_home = [0, −π/4, 0, −3π/4, 0, π/2, π/4] [rad] (libfranka's "move to start").
template <class T = double>
[[nodiscard]] Eigen::Matrix<T, 7, 1> franka_panda_home() {
  constexpr double pi = std::numbers::pi;
  Eigen::Matrix<T, 7, 1> q;
  q << T(0), T(-pi / 4), T(0), T(-3 * pi / 4), T(0), T(pi / 2), T(pi / 4);
  return q;
}

namespace detail {

/// URDF origin (xyz, roll about x only or yaw about z only: the Panda uses no other).
inline Motor<double> origin_roll(double x, double y, double z, double roll) {
  return motor(rotor(1.0, 0.0, 0.0, roll), x, y, z);
}
inline Motor<double> origin_yaw(double x, double y, double z, double yaw) {
  return motor(rotor(0.0, 0.0, 1.0, yaw), x, y, z);
}

inline LinkInertial<double> inertial(double m,
                                     double cx,
                                     double cy,
                                     double cz,
                                     double ixx,
                                     double ixy,
                                     double ixz,
                                     double iyy,
                                     double iyz,
                                     double izz) {
  LinkInertial<double> I;
  I.mass = m;
  I.com = Eigen::Vector3d(cx, cy, cz);
  I.inertia << ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz;
  return I;
}

/// The double-precision Panda that franka_panda<T>() returns (or casts). A template only so that
/// its body, which builds a whole chain and merges inertials, is compiled where a Panda is made,
/// not in every translation unit that includes this header: it was 1.2 s of the 3.2 s that
/// `#include <conga/conga.hpp>` with an empty main cost clang (docs/benchmarks.md, compile time).
template <class = void>
Chain<double, 7> make_panda(PandaEndEffector ee, PandaVariant variant) {
  constexpr double pi = std::numbers::pi;
  using Limits = JointLimits<double>;
  // FCI "Limits for Panda": q_min, q_max, q̇_max, q̈_max, τ_max, q⃛_max, τ̇_max.
  const double lower[7] = {-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973};
  const double upper[7] = {2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973};
  const double velocity[7] = {2.1750, 2.1750, 2.1750, 2.1750, 2.6100, 2.6100, 2.6100};
  const double acceleration[7] = {15, 7.5, 10, 12.5, 15, 20, 20};
  const double jerk[7] = {7500, 3750, 5000, 6250, 7500, 10000, 10000};
  const double effort[7] = {87, 87, 87, 87, 12, 12, 12};
  const double effort_rate[7] = {1000, 1000, 1000, 1000, 1000, 1000, 1000};
  // franka_description joint origins (xyz, roll).
  const Motor<double> origins[7] = {origin_roll(0, 0, 0.333, 0),
                                    origin_roll(0, 0, 0, -pi / 2),
                                    origin_roll(0, -0.316, 0, pi / 2),
                                    origin_roll(0.0825, 0, 0, pi / 2),
                                    origin_roll(-0.0825, 0.384, 0, -pi / 2),
                                    origin_roll(0, 0, 0, pi / 2),
                                    origin_roll(0.088, 0, 0, pi / 2)};
  // Gaz et al. 2019, p̂ (set A): m, c, Ixx Ixy Ixz Iyy Iyz Izz.
  const LinkInertial<double> links[7] = {
      inertial(4.970684, 3.875e-03, 2.081e-03, -4.762e-02, 7.0337e-01, -1.3900e-04, 6.7720e-03,
               7.0661e-01, 1.9169e-02, 9.1170e-03),
      inertial(0.646926, -3.141e-03, -2.872e-02, 3.495e-03, 7.9620e-03, -3.9250e-03, 1.0254e-02,
               2.8110e-02, 7.0400e-04, 2.5995e-02),
      inertial(3.228604, 2.7518e-02, 3.9252e-02, -6.6502e-02, 3.7242e-02, -4.7610e-03, -1.1396e-02,
               3.6155e-02, -1.2805e-02, 1.0830e-02),
      inertial(3.587895, -5.317e-02, 1.04419e-01, 2.7454e-02, 2.5853e-02, 7.7960e-03, -1.3320e-03,
               1.9552e-02, 8.6410e-03, 2.8323e-02),
      inertial(1.225946, -1.1953e-02, 4.1065e-02, -3.8437e-02, 3.5549e-02, -2.1170e-03, -4.0370e-03,
               2.9474e-02, 2.2900e-04, 8.6270e-03),
      inertial(1.666555, 6.0149e-02, -1.4117e-02, -1.0517e-02, 1.9640e-03, 1.0900e-04, -1.1580e-03,
               4.3540e-03, 3.4100e-04, 5.4330e-03),
      inertial(0.735522, 1.0517e-02, -4.252e-03, 6.1597e-02, 1.2516e-02, -4.2800e-04, -1.1960e-03,
               1.0027e-02, -7.4100e-04, 4.8150e-03)};

  ChainDefinition<double> def;
  def.name = "franka_panda";
  def.base_link = "panda_link0";
  def.base_inertial = inertial(0.629769, -0.041018, -0.00014, 0.049974, 0.00315, 8.2904e-07,
                               0.00015, 0.00388, 8.2299e-06, 0.004285);
  for (int i = 0; i < 7; ++i) {
    const Limits limits{lower[i],  upper[i], velocity[i],   acceleration[i],
                        effort[i], jerk[i],  effort_rate[i]};
    const std::string n = std::to_string(i + 1);
    def.joints.push_back(Joint<double>::revolute("panda_joint" + n, origins[i],
                                                 Eigen::Vector3d::UnitZ(), limits, links[i],
                                                 "panda_link" + n));
  }

  // Fixed frames on link 7 (body index 6).
  const Motor<double> flange = origin_roll(0, 0, 0.107, 0);
  const Motor<double> hand = flange * origin_yaw(0, 0, 0, -pi / 4);
  const Motor<double> tcp = hand * origin_roll(0, 0, 0.1034, 0);
  const Motor<double> finger = hand * origin_roll(0, 0, 0.0584, 0);
  def.frames.push_back({"panda_link8", 6, flange});
  def.frames.push_back({"panda_hand", 6, hand});
  def.frames.push_back({"panda_hand_tcp", 6, tcp});
  if (variant == PandaVariant::arm_hand) {
    def.frames.push_back({"panda_leftfinger", 6, finger});
    def.frames.push_back({"panda_rightfinger", 6, finger});
    // Hand and fingers welded to link 7: the Pinocchio oracle's `arm_hand` (fingers locked at
    // q = 0, i.e. at the hand's z = 0.0584).
    const LinkInertial<double> hand_inertial =
        inertial(0.73, -0.01, 0, 0.03, 0.001, 0, 0, 0.0025, 0, 0.0017);
    const LinkInertial<double> finger_inertial =
        inertial(0.015, 0, 0, 0, 2.375e-06, 0, 0, 2.375e-06, 0, 7.5e-07);
    LinkInertial<double>& link7 = def.joints[6].inertial;
    link7 = combine(link7, hand_inertial, hand);
    link7 = combine(link7, finger_inertial, finger);
    link7 = combine(link7, finger_inertial, finger);
  }
  switch (ee) {
    case PandaEndEffector::flange:
      def.tool = flange;
      def.tool_name = "panda_link8";
      break;
    case PandaEndEffector::hand:
      def.tool = hand;
      def.tool_name = "panda_hand";
      break;
    case PandaEndEffector::tcp:
      def.tool = tcp;
      def.tool_name = "panda_hand_tcp";
      break;
  }
  return Chain<double, 7>(std::move(def));
}

#if defined(CONGA_PRECOMPILED)
// Compiled once in conga::precompiled (src/precompiled/robots.cpp).
extern template Chain<double, 7> make_panda<>(PandaEndEffector, PandaVariant);
#endif

}  // namespace detail

/// The Panda as a Chain<T, 7> with the base at the world origin (set_base() to mount it).
template <class T = double>
[[nodiscard]] Chain<T, 7> franka_panda(PandaEndEffector ee = PandaEndEffector::tcp,
                                       PandaVariant variant = PandaVariant::arm_hand) {
  if constexpr (std::is_same_v<T, double>) {
    return detail::make_panda<>(ee, variant);
  } else {
    return detail::make_panda<>(ee, variant).template cast<T>();
  }
}

}  // namespace conga::robots
