#pragma once
/// \file
/// Render/collision capsules of the Franka Emika Panda, per link, in each link's frame.
///
/// Provenance: the numbers are franka_ros' collision model (`panda_collision.urdf` as exported by
/// example-robot-data 6.0.0, Apache-2.0), as tabulated in the team's reference sheet
/// franka_panda.md §5. Link frames are the URDF frames `panda_link0..7` (identical to the modified
/// DH frames), `panda_hand` (flange · RotZ(−π/4)) and the two finger frames (hand · TransZ(0.0584),
/// then ±y by the finger opening).

#include <string_view>
#include <vector>

#include "conga/render/robot.hpp"

namespace conga::render {

struct NamedLinkCapsules {
  std::string_view link_name;  ///< URDF link name, e.g. "panda_link3"
  std::vector<Capsule> capsules;
};

/// The 11 Panda bodies that carry capsules, in the order panda_link0 … panda_link7, panda_hand,
/// panda_leftfinger, panda_rightfinger. The flange (panda_link8) carries none.
[[nodiscard]] const std::vector<NamedLinkCapsules>& panda_capsules();

/// The capsules of one Panda body by URDF link name; empty for a name without capsules.
[[nodiscard]] std::vector<Capsule> panda_capsules(std::string_view link_name);

}  // namespace conga::render
