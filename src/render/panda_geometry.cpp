#include "conga/render/panda_geometry.hpp"

namespace conga::render {

// Numbers copied from franka_panda.md §5 (franka_ros collision model via example-robot-data
// 6.0.0, Apache-2.0): segment end points p1, p2 in the link frame [m], radius [m].
const std::vector<NamedLinkCapsules>& panda_capsules() {
  using V = Eigen::Vector3d;
  static const std::vector<NamedLinkCapsules> table = {
      {"panda_link0", {{V(-0.06, 0, 0.06), V(-0.09, 0, 0.06), 0.09}}},
      {"panda_link1", {{V(0, 0, -0.05), V(0, 0, -0.333), 0.09}}},
      {"panda_link2", {{V(0, 0, 0.06), V(0, 0, -0.06), 0.09}}},
      {"panda_link3", {{V(0, 0, -0.07), V(0, 0, -0.22), 0.09}}},
      {"panda_link4", {{V(0, 0, 0.06), V(0, 0, -0.06), 0.09}}},
      {"panda_link5",
       {{V(0, 0, -0.21), V(0, 0, -0.31), 0.09}, {V(0, 0.08, -0.06), V(0, 0.08, -0.20), 0.055}}},
      {"panda_link6", {{V(0, 0, 0.01), V(0, 0, -0.07), 0.08}}},
      {"panda_link7",
       {{V(0, 0, 0.08), V(0, 0, -0.06), 0.07},
        {V(0.04354, 0.04354, 0.09), V(0.03646, 0.03646, 0.09), 0.045}}},
      {"panda_hand", {{V(0, -0.075, 0.03), V(0, 0.075, 0.03), 0.05}}},
      {"panda_leftfinger", {{V(0, 0.015, 0.015), V(0, 0.015, 0.045), 0.015}}},
      {"panda_rightfinger", {{V(0, -0.015, 0.015), V(0, -0.015, 0.045), 0.015}}},
  };
  return table;
}

std::vector<Capsule> panda_capsules(std::string_view link_name) {
  for (const auto& link : panda_capsules()) {
    if (link.link_name == link_name) return link.capsules;
  }
  return {};
}

}  // namespace conga::render
