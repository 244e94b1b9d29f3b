#pragma once
/// The Panda's collision capsules per body, in each body's frame, as plain data that every
/// consumer shares: the MuJoCo scene (conga::mujoco) collides with them.
///
/// Provenance: franka_ros' collision model (`panda_collision.urdf` as exported by
/// example-robot-data 6.0.0, Apache-2.0), the same numbers conga::render draws
/// (src/render/panda_geometry.cpp). Frames: `panda_link0…7` (the chain's link frames),
/// `panda_hand` (flange · RotZ(−π/4)) and the finger frames (hand · TransZ(0.0584), each finger
/// then displaced along ±y by its opening).
#include <array>
#include <string_view>

namespace conga::robots {

/// A capsule: the segment p1–p2 [m] swept by a sphere of `radius` [m].
struct PandaCapsule {
  std::string_view body;  ///< URDF link name, e.g. "panda_link3"
  std::array<double, 3> p1;
  std::array<double, 3> p2;
  double radius;
};

/// The 13 capsules of the 11 bodies panda_link0 … panda_link7, panda_hand, panda_leftfinger,
/// panda_rightfinger (the flange carries none).
inline constexpr std::array<PandaCapsule, 13> franka_panda_capsules{{
    {"panda_link0", {-0.06, 0, 0.06}, {-0.09, 0, 0.06}, 0.09},
    {"panda_link1", {0, 0, -0.05}, {0, 0, -0.333}, 0.09},
    {"panda_link2", {0, 0, 0.06}, {0, 0, -0.06}, 0.09},
    {"panda_link3", {0, 0, -0.07}, {0, 0, -0.22}, 0.09},
    {"panda_link4", {0, 0, 0.06}, {0, 0, -0.06}, 0.09},
    {"panda_link5", {0, 0, -0.21}, {0, 0, -0.31}, 0.09},
    {"panda_link5", {0, 0.08, -0.06}, {0, 0.08, -0.20}, 0.055},
    {"panda_link6", {0, 0, 0.01}, {0, 0, -0.07}, 0.08},
    {"panda_link7", {0, 0, 0.08}, {0, 0, -0.06}, 0.07},
    {"panda_link7", {0.04354, 0.04354, 0.09}, {0.03646, 0.03646, 0.09}, 0.045},
    {"panda_hand", {0, -0.075, 0.03}, {0, 0.075, 0.03}, 0.05},
    {"panda_leftfinger", {0, 0.015, 0.015}, {0, 0.015, 0.045}, 0.015},
    {"panda_rightfinger", {0, -0.015, 0.015}, {0, -0.015, 0.045}, 0.015},
}};

}  // namespace conga::robots
