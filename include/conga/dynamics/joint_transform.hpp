#pragma once
/// parent_T_i(q_i) for every body, the first step of every algorithm.
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "conga/common/detail/sincos.hpp"
#include "conga/dynamics/data.hpp"
#include "conga/dynamics/model.hpp"
#include "conga/dynamics/status.hpp"

namespace conga::dynamics {
namespace detail {

/// Rotation and translation of body i in its parent at joint position qi.
/// Revolute: R = R0 + sin(qi)·A + (1 − cos(qi))·B (Rodrigues multiplied through by R0, see
/// Model::JointCache), p = p0. Prismatic: R = R0, p = p0 + qi·R0·axis.
template <class T, int N>
[[gnu::always_inline]] inline void joint_transform(
    const Model<T, N>& model, int i, const T& qi, Matrix3<T>& rotation, Vector3<T>& translation) {
  const Body<T>& b = model.bodies()[static_cast<std::size_t>(i)];
  const auto& c = model.joint_cache(i);
  if (b.type == JointType::revolute) {
    T s, c_q;
    conga::detail::sincos(qi, s, c_q);
    const T versine = T(1) - c_q;
    for (int k = 0; k < 9; ++k)
      rotation.data()[k] = b.origin_rotation.data()[k] + s * c.rotation_sin.data()[k] +
                           versine * c.rotation_versine.data()[k];
    translation = b.origin_translation;
  } else {
    rotation = b.origin_rotation;
    translation = b.origin_translation + qi * c.slide_direction;
  }
}

template <class T, int N, class Q>
inline void joint_transforms_unchecked(const Model<T, N>& model, Data<T, N>& data, const Q& q) {
  for (int i = 0; i < model.dof(); ++i)
    joint_transform(model, i, q[i], data.rotation[static_cast<std::size_t>(i)],
                    data.translation[static_cast<std::size_t>(i)]);
}
}  // namespace detail

/// Fill data.rotation / data.translation with parent_T_i(q_i) for all bodies.
template <class T, int N, class Dq>
inline void update_joint_transforms(const Model<T, N>& model,
                                    Data<T, N>& data,
                                    const Eigen::MatrixBase<Dq>& q) {
  detail::check_data(model, data, "update_joint_transforms");
  detail::check_input(model, q, "q");
  detail::joint_transforms_unchecked(model, data, q);
}

}  // namespace conga::dynamics
