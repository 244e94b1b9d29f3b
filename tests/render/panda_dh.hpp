#pragma once
// Test-only Panda model: link poses from the modified DH table, so the render tests and benchmark
// do not wait for (or depend on) the kinematics module.
//
// Provenance: Franka's FCI documentation, as tabulated in the team's reference sheet
// franka_panda.md §1.1 (DH rows, flange 0.107, hand RotZ(−π/4), TCP 0.1034, fingers 0.0584), §2
// (home configuration) and §6 (dual-arm rig: bases at (0, ∓0.5, 1), table 1×2×1 m centred at
// (0, 0, 0.5)). Apache-2.0 sources; numbers only.
#include <array>
#include <numbers>
#include <vector>

#include <Eigen/Geometry>

#include "conga/render/panda_geometry.hpp"
#include "conga/render/robot.hpp"

namespace conga::render::test {

using JointVector = std::array<double, 7>;

inline constexpr double pi = std::numbers::pi;
inline const JointVector panda_home = {0.0, -pi / 4, 0.0, -3 * pi / 4, 0.0, pi / 2, pi / 4};

// Two further configurations of the dual-arm rig used by the golden images.
inline const JointVector arm1_config_b = {0.45, 0.15, -0.2, -1.9, 0.3, 2.0, 0.4};
inline const JointVector arm2_config_b = {-0.5, -0.35, 0.25, -2.4, -0.2, 2.3, 1.2};

inline Eigen::Isometry3d base_at(double x, double y, double z) {
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() = Eigen::Vector3d(x, y, z);
  return base;
}
inline const Eigen::Isometry3d rig_base1 = base_at(0.0, -0.5, 1.0);
inline const Eigen::Isometry3d rig_base2 = base_at(0.0, 0.5, 1.0);

/// ^{i−1}T_i = RotX(α_{i−1}) · TransX(a_{i−1}) · RotZ(θ_i) · TransZ(d_i)   (Craig convention)
inline Eigen::Isometry3d dh_craig(double a, double d, double alpha, double theta) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.rotate(Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX()));
  t.translate(Eigen::Vector3d(a, 0.0, 0.0));
  t.rotate(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()));
  t.translate(Eigen::Vector3d(0.0, 0.0, d));
  return t;
}

struct PandaPoses {
  std::array<Eigen::Isometry3d, 8> links;  ///< panda_link0 (= base) … panda_link7
  Eigen::Isometry3d flange;
  Eigen::Isometry3d hand;
  Eigen::Isometry3d left_finger;
  Eigen::Isometry3d right_finger;
  Eigen::Isometry3d tcp;
};

/// `finger_opening` is each finger's travel along ±y of the hand (0 … 0.04 m).
inline PandaPoses panda_poses(const Eigen::Isometry3d& base,
                              const JointVector& q,
                              double finger_opening = 0.0) {
  // a_{i−1}, d_i, α_{i−1} of franka_panda.md §1.1
  constexpr double dh[7][3] = {
      {0.0, 0.333, 0.0},         {0.0, 0.0, -pi / 2}, {0.0, 0.316, pi / 2}, {0.0825, 0.0, pi / 2},
      {-0.0825, 0.384, -pi / 2}, {0.0, 0.0, pi / 2},  {0.088, 0.0, pi / 2}};
  PandaPoses poses;
  poses.links[0] = base;
  for (int i = 0; i < 7; ++i) {
    poses.links[i + 1] = poses.links[i] * dh_craig(dh[i][0], dh[i][1], dh[i][2], q[i]);
  }
  poses.flange = poses.links[7] * dh_craig(0.0, 0.107, 0.0, 0.0);
  poses.hand = poses.flange * Eigen::AngleAxisd(-pi / 4, Eigen::Vector3d::UnitZ());
  poses.left_finger = poses.hand * Eigen::Translation3d(0.0, finger_opening, 0.0584);
  poses.right_finger = poses.hand * Eigen::Translation3d(0.0, -finger_opening, 0.0584);
  poses.tcp = poses.hand * Eigen::Translation3d(0.0, 0.0, 0.1034);
  return poses;
}

/// The Panda as the renderer wants it: every body with its capsules.
inline std::vector<RobotLink> panda_links(const Eigen::Isometry3d& base,
                                          const JointVector& q,
                                          double finger_opening = 0.0) {
  const PandaPoses poses = panda_poses(base, q, finger_opening);
  std::vector<RobotLink> links;
  for (const auto& body : panda_capsules()) {
    const std::string_view name = body.link_name;
    Eigen::Isometry3d pose;
    if (name == "panda_hand") {
      pose = poses.hand;
    } else if (name == "panda_leftfinger") {
      pose = poses.left_finger;
    } else if (name == "panda_rightfinger") {
      pose = poses.right_finger;
    } else {
      pose = poses.links[static_cast<std::size_t>(name.back() - '0')];
    }
    links.push_back({pose, body.capsules});
  }
  return links;
}

}  // namespace conga::render::test
