#pragma once
/// The Franka Emika Panda as a dynamics::Model, two ways:
///  - `panda_dynamics_model<T>(variant)`: from conga's built-in robot, `conga::robots::
///    franka_panda<T>(flange, variant)`, through `dynamics::model_from_chain` — what the tests use;
///  - `panda_dynamics_model_from_sheet<T>(variant)`: built here straight from the numbers of the
///    project's reference sheet (franka_panda.md §1.2 joint origins, §4.1 set A inertials), with
///    the hand merged by SpatialInertia arithmetic rather than the kinematics module's `combine`.
///    from_chain_test checks that the two agree, so a slip in either is caught.
/// Variants as in the Pinocchio oracle: `arm_only` (links 1–7) and `arm_hand` (hand + both
/// fingers at finger q = 0 welded to link 7; docs/math/dynamics.md §7 derives the merge).
/// Tool frame: the flange (panda_link8).
#include <Eigen/Geometry>
#include <cmath>

#include "conga/dynamics/from_chain.hpp"
#include "conga/dynamics/model.hpp"
#include "conga/robots/franka_panda.hpp"

namespace conga::test {

using PandaVariant = conga::robots::PandaVariant;

template <class T>
dynamics::Matrix3<T> rotation_rpy(double roll, double pitch, double yaw) {
  // URDF fixed-axis roll-pitch-yaw: R = Rz(yaw) Ry(pitch) Rx(roll).
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  return R.cast<T>();
}

inline dynamics::SpatialInertia<double> urdf_inertia(double m,
                                                     double cx,
                                                     double cy,
                                                     double cz,
                                                     double ixx,
                                                     double ixy,
                                                     double ixz,
                                                     double iyy,
                                                     double iyz,
                                                     double izz) {
  Eigen::Matrix3d I;
  I << ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz;
  return dynamics::SpatialInertia<double>::from_com(m, Eigen::Vector3d(cx, cy, cz), I);
}

/// Inertia of hand + two closed fingers about link 7's origin, in link 7's axes.
inline dynamics::SpatialInertia<double> panda_hand_in_link7() {
  // link7 → link8 (flange): Trans(0, 0, 0.107); link8 → hand: RotZ(−π/4).
  const Eigen::Matrix3d R_7_hand = rotation_rpy<double>(0, 0, -M_PI / 4);
  const Eigen::Vector3d p_7_hand(0, 0, 0.107);
  const auto hand = urdf_inertia(0.73, -0.01, 0, 0.03, 0.001, 0, 0, 0.0025, 0, 0.0017);
  // Both fingers: hand → finger Trans(0, 0, 0.0584) at finger q = 0, centre of mass at the finger
  // frame's origin (the right finger's frame is not rotated either; its inertia is symmetric in
  // x/y anyway).
  const auto finger = urdf_inertia(0.015, 0, 0, 0, 2.375e-06, 0, 0, 2.375e-06, 0, 7.5e-07);
  const Eigen::Vector3d p_hand_finger(0, 0, 0.0584);
  const auto finger_in_hand = finger.transformed(Eigen::Matrix3d::Identity(), p_hand_finger);
  return (hand + finger_in_hand + finger_in_hand).transformed(R_7_hand, p_7_hand);
}

template <class T>
dynamics::Model<T, 7> panda_dynamics_model_from_sheet(
    PandaVariant variant = PandaVariant::arm_hand) {
  using dynamics::Body;
  const double h = M_PI / 2;
  struct Origin {
    double x, y, z, roll;
  };
  // §1.2: every Panda joint origin has rpy = (roll, 0, 0) and axis z.
  const Origin origins[7] = {{0, 0, 0.333, 0},  {0, 0, 0, -h},           {0, -0.316, 0, h},
                             {0.0825, 0, 0, h}, {-0.0825, 0.384, 0, -h}, {0, 0, 0, h},
                             {0.088, 0, 0, h}};
  // §4.1 set A (Gaz et al. 2019 p̂): m, c, Ixx Ixy Ixz Iyy Iyz Izz about the CoM.
  const dynamics::SpatialInertia<double> links[7] = {
      urdf_inertia(4.970684, 3.875e-03, 2.081e-03, -4.762e-02, 7.0337e-01, -1.3900e-04, 6.7720e-03,
                   7.0661e-01, 1.9169e-02, 9.1170e-03),
      urdf_inertia(0.646926, -3.141e-03, -2.872e-02, 3.495e-03, 7.9620e-03, -3.9250e-03, 1.0254e-02,
                   2.8110e-02, 7.0400e-04, 2.5995e-02),
      urdf_inertia(3.228604, 2.7518e-02, 3.9252e-02, -6.6502e-02, 3.7242e-02, -4.7610e-03,
                   -1.1396e-02, 3.6155e-02, -1.2805e-02, 1.0830e-02),
      urdf_inertia(3.587895, -5.317e-02, 1.04419e-01, 2.7454e-02, 2.5853e-02, 7.7960e-03,
                   -1.3320e-03, 1.9552e-02, 8.6410e-03, 2.8323e-02),
      urdf_inertia(1.225946, -1.1953e-02, 4.1065e-02, -3.8437e-02, 3.5549e-02, -2.1170e-03,
                   -4.0370e-03, 2.9474e-02, 2.2900e-04, 8.6270e-03),
      urdf_inertia(1.666555, 6.0149e-02, -1.4117e-02, -1.0517e-02, 1.9640e-03, 1.0900e-04,
                   -1.1580e-03, 4.3540e-03, 3.4100e-04, 5.4330e-03),
      urdf_inertia(7.35522e-01, 1.0517e-02, -4.252e-03, 6.1597e-02, 1.2516e-02, -4.2800e-04,
                   -1.1960e-03, 1.0027e-02, -7.4100e-04, 4.8150e-03),
  };
  typename dynamics::Model<T, 7>::Bodies bodies{};
  for (int i = 0; i < 7; ++i) {
    Body<double> b;
    b.type = dynamics::JointType::revolute;
    b.axis = Eigen::Vector3d::UnitZ();
    b.origin_rotation = rotation_rpy<double>(origins[i].roll, 0, 0);
    b.origin_translation = Eigen::Vector3d(origins[i].x, origins[i].y, origins[i].z);
    b.inertia = links[i];
    if (i == 6 && variant == PandaVariant::arm_hand) b.inertia += panda_hand_in_link7();
    bodies[static_cast<std::size_t>(i)] = b.template cast<T>();
  }
  dynamics::Model<T, 7> model(bodies);
  // Tool = flange (panda_link8); the tests that need another frame set their own.
  model.set_tool(dynamics::Matrix3<T>::Identity(), dynamics::Vector3<T>(T(0), T(0), T(0.107)));
  return model;
}

template <class T>
dynamics::Model<T, 7> panda_dynamics_model(PandaVariant variant = PandaVariant::arm_hand) {
  return dynamics::model_from_chain(
      conga::robots::franka_panda<T>(conga::robots::PandaEndEffector::flange, variant));
}

}  // namespace conga::test
