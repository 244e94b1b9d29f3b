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

/// Rotation and translation of body i in its parent at joint position qi, given sin qi and cos qi
/// (not read for a prismatic joint).
/// Revolute: R = R0 + sin(qi)·A + (1 − cos(qi))·B (Rodrigues multiplied through by R0, see
/// Model::JointCache), p = p0. Prismatic: R = R0, p = p0 + qi·R0·axis.
template <class T, int N>
[[gnu::always_inline]] inline void joint_transform_from_sincos(const Model<T, N>& model,
                                                               int i,
                                                               const T& qi,
                                                               const T& s,
                                                               const T& c_q,
                                                               Matrix3<T>& rotation,
                                                               Vector3<T>& translation) {
  const Body<T>& b = model.bodies()[static_cast<std::size_t>(i)];
  const auto& c = model.joint_cache(i);
  if (b.type == JointType::revolute) {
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

/// The same, computing sin and cos of qi itself (one joint at a time: the RNEA's forward pass).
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

/// All joint transforms. For double the sines and cosines of up to 8 joints are computed first in
/// one loop of the branch-free kernel, which the compiler vectorises (a prismatic joint's value is
/// evaluated too and ignored), then the rare angles out of the kernel's range are redone.
template <class T, int N, class Q>
inline void joint_transforms_unchecked(const Model<T, N>& model, Data<T, N>& data, const Q& q) {
  const int n = model.dof();
  if constexpr (std::is_same_v<T, double>) {
    constexpr int kBlock = 8;
    for (int b = 0; b < n; b += kBlock) {
      const int m = n - b < kBlock ? n - b : kBlock;
      double s[kBlock], c[kBlock];
      for (int j = 0; j < m; ++j) conga::detail::sincos_reduced(double(q[b + j]), s[j], c[j]);
      for (int j = 0; j < m; ++j)
        if (!conga::detail::sincos_in_range(double(q[b + j]))) {
          s[j] = std::sin(double(q[b + j]));
          c[j] = std::cos(double(q[b + j]));
        }
      for (int j = 0; j < m; ++j) {
        const auto k = static_cast<std::size_t>(b + j);
        joint_transform_from_sincos(model, b + j, double(q[b + j]), s[j], c[j], data.rotation[k],
                                    data.translation[k]);
      }
    }
  } else {
    for (int i = 0; i < n; ++i)
      joint_transform(model, i, q[i], data.rotation[static_cast<std::size_t>(i)],
                      data.translation[static_cast<std::size_t>(i)]);
  }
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
