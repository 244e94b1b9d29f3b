#pragma once
/// \file
/// Robots from kinematic chains: the world pose of every body that carries capsules, from the
/// chain's forward kinematics at a configuration q, and add_robot() to draw it.
///
/// Bodies are matched by name: the chain's base link, its moving links (link_names()) and its
/// fixed frames (frames()), e.g. for conga::robots::franka_panda() `panda_link0`, `panda_link1…7`,
/// `panda_hand`, `panda_leftfinger`, `panda_rightfinger` (fingers as the chain has them: closed).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "conga/algebra/eigen.hpp"
#include "conga/kinematics/chain.hpp"
#include "conga/render/panda_geometry.hpp"
#include "conga/render/robot.hpp"
#include "conga/render/scene.hpp"

namespace conga::render {

/// World poses of the bodies of `capsules` at configuration q. A body the chain does not have is
/// left out and its name appended to `missing_bodies` (when given). Throws std::invalid_argument
/// when q has the wrong size (the chain's check); non-finite q gives non-finite poses, which
/// Scene::add_robot then skips with a warning.
template <int N, class Derived>
[[nodiscard]] std::vector<RobotLink> robot_links(
    const Chain<double, N>& chain,
    const Eigen::MatrixBase<Derived>& q,
    const std::vector<NamedLinkCapsules>& capsules = panda_capsules(),
    std::vector<std::string>* missing_bodies = nullptr) {
  const auto link_motors = chain.link_motors(q);
  const std::vector<std::string> link_names = chain.link_names();
  std::vector<RobotLink> links;
  links.reserve(capsules.size());
  for (const NamedLinkCapsules& body : capsules) {
    Motor<double> pose = chain.base();
    bool found = body.link_name == chain.base_link();
    for (std::size_t i = 0; !found && i < link_names.size(); ++i) {
      if (link_names[i] == body.link_name) {
        pose = link_motors[i];
        found = true;
      }
    }
    if (!found) {
      const int frame = chain.frame_index(body.link_name);
      if (frame >= 0) {
        pose = chain.frame_motor(link_motors, frame);
        found = true;
      }
    }
    if (!found) {
      if (missing_bodies != nullptr) missing_bodies->emplace_back(body.link_name);
      continue;
    }
    links.push_back({to_isometry(pose), body.capsules});
  }
  return links;
}

/// Draws the chain at configuration q with the given capsules (default: the Panda's). Bodies the
/// chain lacks are reported in scene.warnings(); the rest is drawn.
template <int N, class Derived>
void add_robot(Scene& scene,
               const Chain<double, N>& chain,
               const Eigen::MatrixBase<Derived>& q,
               const RobotStyle& style,
               const std::vector<NamedLinkCapsules>& capsules = panda_capsules()) {
  std::vector<std::string> missing;
  const std::vector<RobotLink> links = robot_links(chain, q, capsules, &missing);
  for (const std::string& name : missing) {
    scene.add_warning("add_robot: robot '" + style.name + "': chain '" + chain.name() +
                      "' has no body '" + name + "'; its capsules are not drawn");
  }
  scene.add_robot(links, style);
}

}  // namespace conga::render
