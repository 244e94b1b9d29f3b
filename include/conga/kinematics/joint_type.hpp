#pragma once
/// The kind of a joint: one enum for the whole library (the dynamics' `dynamics::JointType` is
/// this type). The URDF loader's `urdf::JointDescription::Type` names what the file says and maps
/// onto it in `urdf::load_chain`: revolute → revolute, continuous → revolute with position limits
/// ±∞, prismatic → prismatic (docs/conventions.md §2).
#include <string_view>

namespace conga {

/// What a joint does with its coordinate q. A `Chain` folds fixed joints, so its moving joints
/// and the bodies of a `dynamics::Model` are revolute or prismatic; the Model refuses `fixed`.
enum class JointType : unsigned char {
  revolute,   ///< rotation by q [rad] about `axis` (continuous: revolute without position limits)
  prismatic,  ///< translation by q [m] along `axis`
  fixed,      ///< no motion; folded into the next origin (or the tool) by `Chain`
};

[[nodiscard]] constexpr std::string_view to_string(JointType type) noexcept {
  switch (type) {
    case JointType::revolute:
      return "revolute";
    case JointType::prismatic:
      return "prismatic";
    case JointType::fixed:
      return "fixed";
  }
  return "unknown";
}

}  // namespace conga
