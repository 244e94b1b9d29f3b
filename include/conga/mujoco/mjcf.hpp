#pragma once
/// The dual-Panda scene as MJCF text, generated from conga's own robot description: no file is
/// read and no asset downloaded (docs/mujoco.md).
///
/// What the generated model holds:
///  - each arm as a chain of bodies whose frames are conga's joint frames (body pos/quat = the
///    joint's origin motor, a hinge about z), with conga's inertials (mass, com, full inertia
///    about the com in link axes) and no armature, damping or joint friction, so that MuJoCo's
///    rigid-body dynamics must equal conga's;
///  - franka_ros' collision capsules (robots/franka_panda_capsules.hpp) on every link;
///  - one torque motor per arm joint, gear 1, its control range the Panda's effort limit;
///  - optionally the two fingers of each hand as slide joints, coupled to move symmetrically and
///    pressed shut with a constant grip force, and the plate: a free body (conga's
///    PlateParameters: a homogeneous box) with a thin handle tab at each short edge that the
///    fingers close on. The plate is held only by contact and friction.
///
/// Why tabs: the experiment's hands point down (the controller keeps the absolute frame's z
/// axis vertical, eq. 25), so a Panda hand's fingers close horizontally and cannot pinch a
/// horizontal plate's 1 cm thickness. Each tab stands on the plate's edge under one hand, its
/// faces normal to the fingers' closing direction; it has no mass of its own.
#include <Eigen/Core>
#include <string>

#include "conga/robots/dual_panda_rig.hpp"
#include "conga/sim/plant.hpp"
#include "conga/sim/rigid_plate_plant.hpp"

namespace conga::mujoco {

/// How the plate hangs in the hands. Lengths in the hand frame (z along the fingers, y the
/// fingers' closing axis) [m].
struct GraspGeometry {
  double tab_thickness = 0.01;  ///< along the closing axis (hand y): the fingers open by half
  double tab_width = 0.04;      ///< along hand x
  double tab_top = 0.085;       ///< hand z of the tab's upper end (the hand's capsule ends at 0.08)
  double plate_top = 0.125;     ///< hand z of the plate's upper face (below the finger tips, 0.118)
  double grip_force = 70.0;     ///< per finger [N] (the Panda hand's continuous grasp force)
  double friction = 1.0;        ///< sliding friction coefficient of finger–tab contacts
};

struct SceneOptions {
  int arms = 2;               ///< 1: arm 1 alone (the dynamics oracle's model)
  bool with_table = true;     ///< the table box under the arms
  bool with_plate = true;     ///< the plate and its tabs (needs finger_joints)
  bool finger_joints = true;  ///< false: the fingers are welded shut into link 7 (conga's arm_hand)
  bool contacts = true;       ///< false: MuJoCo's contact flag off (no collisions at all)
  double time_step = 0.001;   ///< [s]
  Eigen::Vector3d gravity = Eigen::Vector3d(0.0, 0.0, -9.81);
  sim::PlateParameters plate;
  GraspGeometry grasp;
  /// The configuration at which the fingers close on the tabs: the tabs are placed in the plate
  /// frame so that they sit between the fingers there (MujocoPlant fills in
  /// sim::plate_grasp_configuration(rig) by default). It is also the model's qpos0.
  sim::DualVector grasp_configuration = sim::DualVector::Zero();
};

/// Where the plate sits when the hands are at q: level, x from hand 1 to hand 2 (horizontal part),
/// its centre midway between the two points at hand z = plate_top + thickness/2 under the hands.
[[nodiscard]] sim::Pose plate_pose_at(const robots::DualArmRig<double, 7, 7>& rig,
                                      const sim::DualVector& q,
                                      const SceneOptions& options);

/// The MJCF text of the scene. Names: `arm{1,2}_link{0..7}`, `arm{1,2}_joint{1..7}` (actuators
/// `arm{1,2}_motor{1..7}`), `arm{1,2}_finger_{left,right}` (bodies and slide joints,
/// actuators `arm{1,2}_grip_{left,right}`), `plate` (body, free joint `plate_free`), `table`.
/// Throws std::invalid_argument for options it cannot express (a plate without finger joints,
/// arms outside {1, 2}, non-positive sizes).
[[nodiscard]] std::string dual_panda_mjcf(const robots::DualArmRig<double, 7, 7>& rig,
                                          const SceneOptions& options);

}  // namespace conga::mujoco
