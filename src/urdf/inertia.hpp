#pragma once
// Private to conga_urdf: moving, merging and checking rigid-body mass properties.
#include <conga/urdf/chain_description.hpp>

#include <Eigen/Geometry>
#include <optional>
#include <string>

namespace conga::urdf::detail {

/// Mass properties of one body in some frame: mass, centre of mass, inertia about the centre of
/// mass with that frame's axes.
struct MassProperties {
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
};

/// The same body seen from the frame in which `frame_pose` is the pose of its current frame:
/// c' = R c + p, I' = R I Rᵀ (a rotation of the axes; the reference point stays the centre of
/// mass, so no parallel-axis term).
[[nodiscard]] MassProperties transformed(const MassProperties& body,
                                         const Eigen::Isometry3d& frame_pose);

/// Two bodies in the same frame welded into one: masses add, the centre of mass is the
/// mass-weighted mean, and each inertia is moved from its own centre of mass to the common one
/// with the parallel-axis theorem, I += m (|d|² 1 − d dᵀ), d = c_k − c.
/// A result of zero mass has com = 0 (its rotational inertia, if any, is kept).
[[nodiscard]] MassProperties merged(const MassProperties& a, const MassProperties& b);

/// Why `body` is not a physical rigid body, or nothing when it is: mass finite and ≥ 0, inertia
/// finite, symmetric positive semi-definite, principal moments obeying the triangle inequality
/// (each ≤ the sum of the other two). Tolerances are relative to the largest principal moment.
[[nodiscard]] std::optional<std::string> physical_inconsistency(const MassProperties& body);

}  // namespace conga::urdf::detail
