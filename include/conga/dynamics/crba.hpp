#pragma once
/// The joint-space mass matrix M(q) by the composite rigid body algorithm.
///
/// Worked in the base frame, where no transforms are needed between bodies: each body's inertia is
/// moved once to the base origin, composites are plain sums from the tip inwards, and
/// M_ji = S_jᵀ (I^c_i S_i) for j ≤ i, with S_i joint i's motion axis (a twist, i.e. a motor-algebra
/// bivector, docs/math/dynamics.md §4) in base coordinates.
#include <type_traits>

#include "conga/dynamics/data.hpp"
#include "conga/dynamics/joint_transform.hpp"
#include "conga/dynamics/model.hpp"
#include "conga/dynamics/status.hpp"

namespace conga::dynamics {

namespace detail {

/// CRBA on the joint transforms already in data.rotation / data.translation.
template <class T, int N>
inline const JointMatrix<T, N>& mass_matrix_from_transforms(const Model<T, N>& model,
                                                            Data<T, N>& data) {
  const int n = model.dof();

  // Forward: base_T_i, composite seeds and the joint axes in base coordinates.
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Body<T>& body = model.bodies()[k];
    if (i == 0) {
      data.base_rotation[k] = data.rotation[k];
      data.base_translation[k] = data.translation[k];
    } else {
      data.base_translation[k] =
          data.base_translation[k - 1] + rotate(data.base_rotation[k - 1], data.translation[k]);
      data.base_rotation[k] = multiply(data.base_rotation[k - 1], data.rotation[k]);
    }
    data.composite[k] = body.inertia.transformed(data.base_rotation[k], data.base_translation[k]);
    // A z axis (every joint of a DH-built arm) is the third column of base_R_i.
    const Vector3<T> axis = model.joint_cache(i).axis_is_z
                                ? Vector3<T>(data.base_rotation[k].col(2))
                                : rotate(data.base_rotation[k], body.axis);
    if (body.type == JointType::revolute) {
      // Rotation about the line through o_i along u: at the base origin the velocity is o_i × u.
      data.base_axis_angular[k] = axis;
      data.base_axis_linear[k] = cross(data.base_translation[k], axis);
    } else {
      data.base_axis_angular[k].setZero();
      data.base_axis_linear[k] = axis;
    }
  }

  // Backward: composites, then the column block of M belonging to joint i.
  for (int i = n - 1; i >= 0; --i) {
    const auto k = static_cast<std::size_t>(i);
    if (i < n - 1) data.composite[k] += data.composite[k + 1];
    const SpatialInertia<T>& Ic = data.composite[k];
    const Vector3<T>& sw = data.base_axis_angular[k];
    const Vector3<T>& sv = data.base_axis_linear[k];
    // Wrench needed to move the composite along S_i at unit rate: [Ī ω + h × v; m v − h × ω].
    const Vector3<T> moment = rotate(Ic.rotational, sw) + cross(Ic.first_moment, sv);
    const Vector3<T> force = Ic.mass * sv - cross(Ic.first_moment, sw);
    for (int j = 0; j <= i; ++j) {
      const auto l = static_cast<std::size_t>(j);
      const T mji = data.base_axis_angular[l].dot(moment) + data.base_axis_linear[l].dot(force);
      data.mass_matrix(j, i) = mji;
      data.mass_matrix(i, j) = mji;
    }
  }
  return data.mass_matrix;
}

}  // namespace detail

/// M(q), full symmetric, into data.mass_matrix (also returned). Units kg·m² (revolute rows).
/// Independent of gravity and of the base pose.
template <class T, int N, class Dq>
inline const JointMatrix<T, N>& mass_matrix(const Model<T, N>& model,
                                            Data<T, N>& data,
                                            const Eigen::MatrixBase<Dq>& q) {
  detail::check_data(model, data, "mass_matrix");
  detail::check_input(model, q, "q");
  detail::joint_transforms_unchecked(model, data, q);
  return detail::mass_matrix_from_transforms(model, data);
}

/// mass_matrix without exceptions: data.mass_matrix holds M(q) on Status::ok, zeros otherwise.
template <class T, int N, class Dq>
[[nodiscard]] inline Status try_mass_matrix(const Model<T, N>& model,
                                            Data<T, N>& data,
                                            const Eigen::MatrixBase<Dq>& q) noexcept {
  const Status s =
      detail::first_failure({detail::data_status(model, data), detail::input_status(model, q)});
  if (s != Status::ok) {
    data.mass_matrix.setZero();
    return s;
  }
  detail::joint_transforms_unchecked(model, data, q);
  detail::mass_matrix_from_transforms(model, data);
  return Status::ok;
}

}  // namespace conga::dynamics
