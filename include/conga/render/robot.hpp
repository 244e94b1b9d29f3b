#pragma once
/// \file
/// A robot as the renderer sees it: rigid links at world poses, each carrying capsules in its own
/// frame. Independent of how the poses were computed (forward kinematics, a log file, a test).

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "conga/render/color.hpp"

namespace conga::render {

/// The set of points within `radius` of the segment p1–p2 (metres, in the owning link's frame).
/// p1 == p2 gives a sphere.
struct Capsule {
  Eigen::Vector3d p1 = Eigen::Vector3d::Zero();
  Eigen::Vector3d p2 = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

/// One rigid link: its world pose (link frame → world) and its capsules in the link frame.
struct RobotLink {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  std::vector<Capsule> capsules;
};

/// How a robot is drawn. color.a < 1 draws it translucent: only its nearest surface is blended
/// over what lies behind (one layer per robot, not one per overlapping capsule).
struct RobotStyle {
  Color color = colors::robot_final;
  std::string name = "robot";  ///< used in warning messages
};

}  // namespace conga::render
