#pragma once
/// Reading a serial chain out of a URDF file or string (compiled component `conga::urdf`).
#include <conga/urdf/chain_description.hpp>
#include <conga/urdf/load_error.hpp>

#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <string_view>

namespace conga::urdf {

/// What to read out of a URDF. The defaults take the whole tree from its root to its only leaf.
struct LoadOptions {
  /// First link of the chain; empty means the URDF's root link (the one link without a parent).
  std::string root_link;
  /// Last link of the chain; empty means the only leaf below the root. With several leaves (a
  /// gripper with fingers, say) the loader throws and lists them: name the tip.
  std::string tip_link;
  /// Movable joints to treat as fixed at the given position (rad or m), anywhere in the tree. A
  /// locked joint on the path disappears from the chain; the bodies behind a locked joint are
  /// merged like those behind a fixed joint. A mimic joint whose leader is locked is locked too,
  /// at multiplier · value + offset, unless it is listed itself. Each name must be a movable joint
  /// of the URDF and each value within that joint's limits.
  std::map<std::string, double, std::less<>> lock_joints;
  /// Links to leave out together with everything below them: no frame, no mass (to read the bare
  /// arm out of a URDF that carries a hand, say). They must not be on the root→tip path.
  std::set<std::string, std::less<>> exclude_links;
};

/// Reads the chain from a URDF file. Throws LoadError (naming the file and the element) on a
/// missing or unreadable file and on every kind of bad content listed in docs/urdf.md.
///
/// Thread safety: loads are serialised by a process-wide mutex, because capturing urdfdom's
/// console output swaps console_bridge's global output handler for the duration of a parse.
[[nodiscard]] ChainDescription load_chain_description(const std::filesystem::path& file,
                                                      const LoadOptions& options = {});

/// Reads the chain from URDF text in memory. `source_name` stands for the file name in messages
/// and in `ChainDescription::source`.
[[nodiscard]] ChainDescription load_chain_description_from_string(
    std::string_view urdf_xml,
    const LoadOptions& options = {},
    std::string_view source_name = "<string>");

}  // namespace conga::urdf
