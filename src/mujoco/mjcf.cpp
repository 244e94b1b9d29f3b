#include "conga/mujoco/mjcf.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include <Eigen/Eigenvalues>

#include "conga/algebra/eigen.hpp"
#include "conga/robots/franka_panda_capsules.hpp"

namespace conga::mujoco {
namespace {

using Vector3 = Eigen::Vector3d;
using Matrix3 = Eigen::Matrix3d;

// franka_ros' finger inertial (the value robots/franka_panda.hpp merges twice into link 7 for
// PandaVariant::arm_hand): with finger joints each finger is a body of its own, so it is taken
// out of link 7 again.
constexpr double finger_mass = 0.015;
const Vector3 finger_inertia_diagonal(2.375e-06, 2.375e-06, 7.5e-07);
constexpr double finger_range = 0.04;  // each finger's travel [m]

std::string number(double x) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", x);
  return text;
}
std::string vec(const Vector3& v) {
  return number(v.x()) + " " + number(v.y()) + " " + number(v.z());
}
std::string quat(const Eigen::Quaterniond& q) {
  return number(q.w()) + " " + number(q.x()) + " " + number(q.y()) + " " + number(q.z());
}
std::string pose_attributes(const Vector3& p, const Eigen::Quaterniond& q) {
  return "pos=\"" + vec(p) + "\" quat=\"" + quat(q) + "\"";
}
std::string pose_attributes(const Motor<double>& M) {
  return pose_attributes(translation_vector(M), to_quaternion(M).normalized());
}

/// Parallel-axis term m (|c|² 1 − c cᵀ): the inertia of a point mass m at c about the origin.
Matrix3 point_inertia(double m, const Vector3& c) {
  return m * (c.squaredNorm() * Matrix3::Identity() - c * c.transpose());
}

/// `total` with the rigid part (mass m, com c, inertia I about c, all in total's axes) removed:
/// the inverse of kinematics' combine().
LinkInertial<double> without(const LinkInertial<double>& total,
                             double m,
                             const Vector3& c,
                             const Matrix3& I) {
  LinkInertial<double> out;
  out.mass = total.mass - m;
  out.com = (total.mass * total.com - m * c) / out.mass;
  const Matrix3 about_origin =
      total.inertia + point_inertia(total.mass, total.com) - I - point_inertia(m, c);
  out.inertia = about_origin - point_inertia(out.mass, out.com);
  return out;
}

/// The inertial in principal axes: MuJoCo stores a body's inertia as a diagonal in a principal
/// frame, and when given `fullinertia` it diagonalises with its own iterative 3×3 eigensolver,
/// whose tolerance left 3e-8 kg·m² in the mass matrix (4e-7 N·m in inverse dynamics at the
/// Panda's acceleration limits). Eigen's self-adjoint solver is exact to rounding, so we give
/// MuJoCo the principal frame (`quat`) and moments (`diaginertia`) ourselves.
std::string inertial_element(const LinkInertial<double>& I) {
  const Eigen::SelfAdjointEigenSolver<Matrix3> eig(I.inertia);
  Matrix3 axes = eig.eigenvectors();
  if (axes.determinant() < 0.0) axes.col(2) = -axes.col(2);  // a rotation, not a reflection
  const Eigen::Quaterniond frame(axes);
  return "<inertial pos=\"" + vec(I.com) + "\" quat=\"" + quat(frame.normalized()) + "\" mass=\"" +
         number(I.mass) + "\" diaginertia=\"" + vec(eig.eigenvalues()) + "\"/>";
}

// Contact groups (MuJoCo collides two geoms when contype of one meets conaffinity of the other):
// arms touch the table and the plate, fingers the plate, the plate everything; arms never touch
// arms (the capsules of neighbouring links overlap at many postures, and the rig keeps the two
// arms 1 m apart).
constexpr int arm_bit = 1, finger_bit = 2, plate_bit = 4, table_bit = 8;

std::string capsule_element(const std::string& name,
                            const Motor<double>& in_body,
                            const robots::PandaCapsule& c,
                            int contype,
                            int conaffinity,
                            const std::string& extra) {
  const Matrix3 R = to_quaternion(in_body).normalized().toRotationMatrix();
  const Vector3 t = translation_vector(in_body);
  const Vector3 p1 = R * Vector3(c.p1[0], c.p1[1], c.p1[2]) + t;
  const Vector3 p2 = R * Vector3(c.p2[0], c.p2[1], c.p2[2]) + t;
  return "<geom name=\"" + name + "\" type=\"capsule\" fromto=\"" + vec(p1) + " " + vec(p2) +
         "\" size=\"" + number(c.radius) + "\" contype=\"" + std::to_string(contype) +
         "\" conaffinity=\"" + std::to_string(conaffinity) + "\"" + extra + "/>";
}

void add_capsules(std::ostringstream& xml,
                  const std::string& prefix,
                  std::string_view body,
                  const Motor<double>& in_body,
                  int contype,
                  int conaffinity,
                  const std::string& extra = "") {
  int k = 0;
  for (const robots::PandaCapsule& c : robots::franka_panda_capsules)
    if (c.body == body)
      xml << capsule_element(
                 prefix + "_" + std::string(body.substr(6)) + "_capsule" + std::to_string(k++),
                 in_body, c, contype, conaffinity, extra)
          << "\n";
}

int frame_of(const Chain<double, 7>& arm, std::string_view name) {
  const int i = arm.frame_index(name);
  if (i < 0)
    throw std::invalid_argument("conga::mujoco::dual_panda_mjcf: the arm has no frame '" +
                                std::string(name) + "' (use the arm_hand Panda)");
  return i;
}

void add_arm(std::ostringstream& xml,
             const Chain<double, 7>& arm,
             int number_of_arm,
             const SceneOptions& o) {
  const std::string prefix = "arm" + std::to_string(number_of_arm);
  const int arm_contype = arm_bit, arm_conaffinity = plate_bit | table_bit;
  xml << "<body name=\"" << prefix << "_link0\" " << pose_attributes(arm.base()) << ">\n";
  xml << inertial_element(arm.base_inertial()) << "\n";
  add_capsules(xml, prefix, "panda_link0", identity_motor<double>(), arm_contype, arm_conaffinity);
  const Motor<double> hand =
      arm.frames()[static_cast<std::size_t>(frame_of(arm, "panda_hand"))].offset;
  const Motor<double> finger =
      arm.frames()[static_cast<std::size_t>(frame_of(arm, "panda_leftfinger"))].offset;
  for (int i = 0; i < 7; ++i) {
    const Joint<double>& j = arm.joint(i);
    const std::string n = std::to_string(i + 1);
    xml << "<body name=\"" << prefix << "_link" << n << "\" " << pose_attributes(j.origin) << ">\n";
    LinkInertial<double> inertial = j.inertial;
    if (i == 6 && o.finger_joints) {
      const Matrix3 R = to_quaternion(finger).normalized().toRotationMatrix();
      const Vector3 c = translation_vector(finger);
      const Matrix3 I = R * finger_inertia_diagonal.asDiagonal() * R.transpose();
      inertial = without(without(inertial, finger_mass, c, I), finger_mass, c, I);
    }
    xml << inertial_element(inertial) << "\n";
    xml << "<joint name=\"" << prefix << "_joint" << n << "\" type=\"hinge\" axis=\"" << vec(j.axis)
        << "\" limited=\"true\" range=\"" << number(j.limits.lower) << " " << number(j.limits.upper)
        << "\"/>\n";
    add_capsules(xml, prefix, "panda_link" + n, identity_motor<double>(), arm_contype,
                 arm_conaffinity);
  }
  // Link 7 carries the hand (welded) and the fingers.
  add_capsules(xml, prefix, "panda_hand", hand, arm_contype, arm_conaffinity);
  if (o.finger_joints) {
    for (const char* side : {"left", "right"}) {
      const bool left = std::string_view(side) == "left";
      xml << "<body name=\"" << prefix << "_finger_" << side << "\" " << pose_attributes(finger)
          << ">\n";
      xml << "<inertial pos=\"0 0 0\" mass=\"" << number(finger_mass) << "\" diaginertia=\""
          << vec(finger_inertia_diagonal) << "\"/>\n";
      // Opening moves the left finger along +y of the hand, the right one along −y.
      xml << "<joint name=\"" << prefix << "_finger_" << side << "\" type=\"slide\" axis=\"0 "
          << (left ? "1" : "-1") << " 0\" limited=\"true\" range=\"0 " << number(finger_range)
          << "\"/>\n";
      add_capsules(xml, prefix, left ? "panda_leftfinger" : "panda_rightfinger",
                   identity_motor<double>(), finger_bit, plate_bit, " class=\"grip\"");
      xml << "</body>\n";
    }
  } else {
    add_capsules(xml, prefix, "panda_leftfinger", finger, arm_contype, arm_conaffinity);
    add_capsules(xml, prefix, "panda_rightfinger", finger, arm_contype, arm_conaffinity);
  }
  for (int i = 0; i < 8; ++i) xml << "</body>\n";
}

Motor<double> hand_motor(const Chain<double, 7>& arm, const Eigen::Matrix<double, 7, 1>& q) {
  return arm.frame_motor(q, "panda_hand");
}

}  // namespace

sim::Pose plate_pose_at(const robots::DualArmRig<double, 7, 7>& rig,
                        const sim::DualVector& q,
                        const SceneOptions& o) {
  const double below = o.grasp.plate_top + 0.5 * o.plate.thickness;
  Vector3 under[2];
  for (int i = 0; i < 2; ++i) {
    const Motor<double> H = hand_motor(i == 0 ? rig.arm1 : rig.arm2, q.segment<7>(7 * i));
    under[i] = to_quaternion(H).normalized() * Vector3(0.0, 0.0, below) + translation_vector(H);
  }
  sim::Pose pose;
  pose.position = 0.5 * (under[0] + under[1]);
  Vector3 x = under[1] - under[0];
  x.z() = 0.0;
  if (x.norm() < 1e-9) x = Vector3::UnitX();
  x.normalize();
  const Vector3 z = Vector3::UnitZ();
  Matrix3 R;
  R << x, z.cross(x), z;
  pose.orientation = Eigen::Quaterniond(R).normalized();
  return pose;
}

std::string dual_panda_mjcf(const robots::DualArmRig<double, 7, 7>& rig, const SceneOptions& o) {
  const auto fail = [](const std::string& what) {
    throw std::invalid_argument("conga::mujoco::dual_panda_mjcf: " + what);
  };
  if (o.arms != 1 && o.arms != 2) fail("arms must be 1 or 2");
  if (o.with_plate && (!o.finger_joints || o.arms != 2))
    fail("the plate needs two arms with finger joints");
  if (!(o.time_step > 0.0) || !std::isfinite(o.time_step)) fail("time_step must be finite and > 0");
  if (!o.gravity.allFinite()) fail("gravity must be finite");
  const GraspGeometry& g = o.grasp;
  if (!(g.tab_thickness > 0.0) || !(g.tab_width > 0.0) || !(g.plate_top > g.tab_top) ||
      !(g.grip_force >= 0.0) || !(g.friction > 0.0) || !std::isfinite(g.grip_force) ||
      !std::isfinite(g.plate_top) || !std::isfinite(g.friction) ||
      !(g.tab_thickness < 2.0 * finger_range))
    fail(
        "grasp geometry: sizes > 0, plate_top > tab_top, grip_force >= 0, friction > 0, "
        "tab thinner than the fingers' full opening");
  sim::RigidPlatePlantOptions plate_check;
  plate_check.plate = o.plate;
  if (const std::string p = plate_check.problem(); !p.empty()) fail(p);

  std::ostringstream xml;
  xml << "<mujoco model=\"conga_dual_panda\">\n";
  // No inertia from geoms: every body's inertia is conga's, given explicitly.
  xml << "<compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n";
  // Elliptic friction cones with a high impratio make friction nearly hard, so a plate held by
  // friction creeps far less than with MuJoCo's default pyramidal, soft cones.
  xml << "<option timestep=\"" << number(o.time_step) << "\" gravity=\"" << vec(o.gravity)
      << "\" integrator=\"Euler\" cone=\"elliptic\" impratio=\"10\">\n";
  xml << "<flag contact=\"" << (o.contacts ? "enable" : "disable") << "\"/>\n</option>\n";
  xml << "<default><joint armature=\"0\" damping=\"0\" frictionloss=\"0\"/>"
         "<geom contype=\"0\" conaffinity=\"0\" condim=\"3\"/>\n";
  // Finger–tab contacts. MuJoCo's contacts are soft, with a stiffness proportional to the
  // contact's effective mass, here the 15 g finger: with the defaults (time constant 0.02 s,
  // impedance 0.9–0.95) a 70 N grip pushed the fingers 15 mm into the tab within 20 ms and
  // the plate slid out. A time constant of 4 Δt and an impedance of 0.99–0.999 make the contact
  // stiff enough for the grip (penetration ≈ 0.1 mm) and friction nearly hard; condim 4 adds
  // torsional friction about the contact normal.
  xml << "<default class=\"grip\"><geom condim=\"4\" friction=\"" << number(g.friction)
      << " 0.005 0.0001\" solref=\"" << number(4.0 * o.time_step)
      << " 1\" solimp=\"0.99 0.999 0.001\"/><equality solref=\"" << number(4.0 * o.time_step)
      << " 1\" solimp=\"0.99 0.999 0.001\"/></default>\n</default>\n";
  xml << "<worldbody>\n";
  if (o.with_table) {
    xml << "<geom name=\"table\" type=\"box\" pos=\"" << vec(rig.table.center) << "\" size=\""
        << vec(0.5 * rig.table.size) << "\" contype=\"" << table_bit << "\" conaffinity=\""
        << (arm_bit | plate_bit) << "\"/>\n";
  }
  add_arm(xml, rig.arm1, 1, o);
  if (o.arms == 2) add_arm(xml, rig.arm2, 2, o);
  if (o.with_plate) {
    const sim::Pose plate = plate_pose_at(rig, o.grasp_configuration, o);
    const sim::PlateParameters& p = o.plate;
    xml << "<body name=\"plate\" " << pose_attributes(plate.position, plate.orientation) << ">\n";
    xml << "<freejoint name=\"plate_free\"/>\n";
    xml << "<inertial pos=\"0 0 0\" mass=\"" << number(p.mass) << "\" diaginertia=\""
        << vec(p.inertia().diagonal()) << "\"/>\n";
    const int plate_conaffinity = arm_bit | finger_bit | table_bit;
    xml << "<geom name=\"plate_box\" type=\"box\" size=\""
        << vec(0.5 * Vector3(p.length, p.width, p.thickness)) << "\" contype=\"" << plate_bit
        << "\" conaffinity=\"" << plate_conaffinity << "\"/>\n";
    // One tab under each hand, its centre between the fingers at the grasp configuration.
    for (int i = 0; i < 2; ++i) {
      const Motor<double> H =
          hand_motor(i == 0 ? rig.arm1 : rig.arm2, o.grasp_configuration.segment<7>(7 * i));
      const Eigen::Quaterniond hand_q = to_quaternion(H).normalized();
      const Vector3 centre_in_hand(0.0, 0.0, 0.5 * (g.tab_top + g.plate_top));
      const Vector3 centre = hand_q * centre_in_hand + translation_vector(H);
      const Eigen::Quaterniond in_plate = plate.orientation.conjugate() * hand_q;
      const Vector3 at = plate.orientation.conjugate() * (centre - plate.position);
      xml << "<geom name=\"plate_tab" << i + 1 << "\" type=\"box\" "
          << pose_attributes(at, in_plate.normalized()) << " size=\""
          << vec(0.5 * Vector3(g.tab_width, g.tab_thickness, g.plate_top - g.tab_top))
          << "\" contype=\"" << plate_bit << "\" conaffinity=\"" << finger_bit
          << "\" class=\"grip\"/>\n";
    }
    xml << "</body>\n";
  }
  xml << "</worldbody>\n";
  if (o.with_table) {
    // Link 1's capsule reaches down to the base plate (z from 0 to 0.283 in link 0, radius
    // 0.09): it overlaps the table top at every posture, by design of franka_ros' model.
    xml << "<contact>\n";
    for (int a = 1; a <= o.arms; ++a)
      xml << "<exclude body1=\"world\" body2=\"arm" << a << "_link1\"/>\n";
    xml << "</contact>\n";
  }
  xml << "<actuator>\n";
  for (int a = 1; a <= o.arms; ++a) {
    const Chain<double, 7>& arm = a == 1 ? rig.arm1 : rig.arm2;
    for (int i = 0; i < 7; ++i) {
      const std::string n = std::to_string(i + 1);
      const double limit = arm.joint(i).limits.effort;
      xml << "<motor name=\"arm" << a << "_motor" << n << "\" joint=\"arm" << a << "_joint" << n
          << "\" gear=\"1\" ctrllimited=\"true\" ctrlrange=\"" << number(-limit) << " "
          << number(limit) << "\"/>\n";
    }
    if (o.finger_joints)
      for (const char* side : {"left", "right"})
        xml << "<motor name=\"arm" << a << "_grip_" << side << "\" joint=\"arm" << a << "_finger_"
            << side << "\" gear=\"1\" ctrllimited=\"true\" ctrlrange=\"-"
            << number(std::max(g.grip_force, 1e-9)) << " 0\"/>\n";  // MuJoCo refuses an empty range
  }
  xml << "</actuator>\n";
  if (o.finger_joints) {
    // The Panda hand's fingers move symmetrically (one motor, a rack): the right finger's
    // opening equals the left's, so a pinched tab stays centred in the hand.
    xml << "<equality>\n";
    for (int a = 1; a <= o.arms; ++a)
      xml << "<joint class=\"grip\" joint1=\"arm" << a << "_finger_left\" joint2=\"arm" << a
          << "_finger_right\" polycoef=\"0 1 0 0 0\"/>\n";
    xml << "</equality>\n";
  }
  xml << "</mujoco>\n";
  return xml.str();
}

}  // namespace conga::mujoco
