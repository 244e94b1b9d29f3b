#pragma once
/// Names of the frames a geometric (twist) Jacobian can be expressed in.
#include <string_view>

namespace conga {

/// Frames of a geometric Jacobian 6×N, rows [linear; angular] (docs/conventions.md):
/// - `world_aligned`: the velocity of the frame's origin and the angular velocity, both in world
///   axes (Pinocchio's LOCAL_WORLD_ALIGNED);
/// - `body`: the same two vectors expressed in the frame's own axes (Pinocchio's LOCAL).
enum class JacobianFrame : unsigned char { world_aligned, body };

[[nodiscard]] constexpr std::string_view to_string(JacobianFrame frame) noexcept {
  return frame == JacobianFrame::world_aligned ? "world_aligned" : "body";
}

}  // namespace conga
