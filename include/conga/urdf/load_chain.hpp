#pragma once
/// From a URDF to a `conga::Chain<T, N>`: the loader's ChainDescription handed to the kinematics
/// module through its public ChainDefinition. Header-only on top of the compiled loader (link
/// `conga::urdf`).
///
/// What carries over: joint names, types (continuous → revolute with infinite position limits),
/// origins, unit axes, position/velocity/effort limits, each moving link's merged inertial, the
/// base body's inertial, the base and tool motors, and every rigidly carried frame (flange, hand,
/// locked fingers…) as a named FrameDescription. What cannot: acceleration, jerk and effort-rate
/// limits (URDF has none; they stay +∞ — the built-in conga::robots::franka_panda carries them).
#include <conga/algebra/eigen.hpp>
#include <conga/kinematics/chain.hpp>
#include <conga/urdf/chain_description.hpp>
#include <conga/urdf/load_chain_description.hpp>
#include <conga/urdf/load_error.hpp>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>

namespace conga::urdf {

namespace detail {

inline Motor<double> to_motor(const Eigen::Isometry3d& pose) {
  return motor_from_isometry(pose);
}

inline LinkInertial<double> to_inertial(const BodyInertia& body) {
  LinkInertial<double> out;
  out.mass = body.mass;
  out.com = body.com;
  out.inertia = body.inertia;
  return out;
}

}  // namespace detail

/// The chain of `description` as a `Chain<T, N>`. Throws LoadError (naming the description's
/// source) when N is fixed and differs from the number of movable joints, when there is no
/// movable joint at all, or when the kinematics module rejects the definition.
template <class T = double, int N = Eigen::Dynamic>
[[nodiscard]] Chain<T, N> to_chain(const ChainDescription& description) {
  using detail::to_inertial;
  using detail::to_motor;
  const std::string element = "chain " + description.root_link + " -> " + description.tip_link;
  const int dof = static_cast<int>(description.dof());
  if (dof == 0) {
    throw LoadError(description.source, element,
                    "has no movable joint; a conga::Chain needs at least one");
  }
  if (N != Eigen::Dynamic && dof != N) {
    throw LoadError(description.source, element,
                    "has " + std::to_string(dof) + " movable joints, but a Chain<T, " +
                        std::to_string(N) + "> was asked for");
  }

  ChainDefinition<double> definition;
  definition.name = description.robot_name;
  definition.base_link = description.root_link;
  definition.base = to_motor(description.base);
  definition.tool = to_motor(description.tool);
  definition.tool_name = description.tip_link;
  definition.base_inertial = to_inertial(description.base_body);
  for (const JointDescription& joint : description.joints) {
    conga::JointLimits<double> limits;
    limits.lower = joint.limits.lower;
    limits.upper = joint.limits.upper;
    limits.velocity = joint.limits.velocity;
    limits.effort = joint.limits.effort;
    const Motor<double> origin = to_motor(joint.origin);
    if (joint.type == JointDescription::Type::prismatic) {
      definition.joints.push_back(conga::Joint<double>::prismatic(
          joint.name, origin, joint.axis, limits, to_inertial(joint.body), joint.child_link));
    } else {  // revolute and continuous (whose limits are already ±∞)
      definition.joints.push_back(conga::Joint<double>::revolute(
          joint.name, origin, joint.axis, limits, to_inertial(joint.body), joint.child_link));
    }
  }
  // The chain already names its base link, its moving links and its tool: the other carried
  // links become fixed frames.
  for (const FrameDescription& frame : description.frames) {
    if (frame.name == description.root_link || frame.name == description.tip_link) continue;
    bool moving_link = false;
    for (const JointDescription& joint : description.joints) {
      moving_link = moving_link || joint.child_link == frame.name;
    }
    if (moving_link) continue;
    definition.frames.push_back(
        conga::FixedFrame<double>{frame.name, frame.body, to_motor(frame.offset)});
  }

  try {
    Chain<double, N> chain(std::move(definition));
    if constexpr (std::is_same_v<T, double>) {
      return chain;
    } else {
      return chain.template cast<T>();
    }
  } catch (const std::invalid_argument& error) {
    throw LoadError(description.source, element,
                    std::string("rejected by conga::Chain: ") + error.what());
  }
}

/// Loads a URDF file straight into a `Chain<T, N>` (see load_chain_description for the options
/// and errors, and to_chain for what carries over).
template <class T = double, int N = Eigen::Dynamic>
[[nodiscard]] Chain<T, N> load_chain(const std::filesystem::path& file,
                                     const LoadOptions& options = {}) {
  return to_chain<T, N>(load_chain_description(file, options));
}

/// The same from URDF text in memory.
template <class T = double, int N = Eigen::Dynamic>
[[nodiscard]] Chain<T, N> load_chain_from_string(std::string_view urdf_xml,
                                                 const LoadOptions& options = {},
                                                 std::string_view source_name = "<string>") {
  return to_chain<T, N>(load_chain_description_from_string(urdf_xml, options, source_name));
}

// The double chains of 6, 7 and a run-time number of joints are compiled once, in conga::urdf
// (src/urdf/load_chain.cpp), which every user of this header links already: a translation unit
// that loads one does not compile the chain's construction (about 1 s of g++) again. Other
// scalars and sizes instantiate from the definitions above.
#define CONGA_URDF_LOAD_CHAIN_INSTANTIATION(PREFIX, N)                                             \
  PREFIX Chain<double, N> to_chain<double, N>(const ChainDescription&);                            \
  PREFIX Chain<double, N> load_chain<double, N>(const std::filesystem::path&, const LoadOptions&); \
  PREFIX Chain<double, N> load_chain_from_string<double, N>(std::string_view, const LoadOptions&,  \
                                                            std::string_view);
CONGA_URDF_LOAD_CHAIN_INSTANTIATION(extern template, Eigen::Dynamic)
CONGA_URDF_LOAD_CHAIN_INSTANTIATION(extern template, 6)
CONGA_URDF_LOAD_CHAIN_INSTANTIATION(extern template, 7)

}  // namespace conga::urdf
