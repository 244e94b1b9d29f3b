#pragma once
/// parent_T_i(q_i) for every body, the first step of every algorithm.
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "conga/dynamics/data.hpp"
#include "conga/dynamics/model.hpp"
#include "conga/dynamics/sin_cos.hpp"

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
    sin_cos(qi, s, c_q);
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

/// Every joint-space input of a public algorithm passes here: a run-time sized argument must
/// match the model (fixed sizes are checked by the type system) and every entry must be finite,
/// else std::invalid_argument names the argument and the entry. Costs N isfinite() tests — a few
/// nanoseconds — and turns a NaN that would silently poison the outputs into a clear error.
template <class T, int N>
inline void check_input(const Model<T, N>& model, const JointVector<T, N>& x, const char* what) {
  using std::isfinite;
  if constexpr (N == Eigen::Dynamic) {
    if (x.size() != model.dof())
      throw std::invalid_argument(std::string("conga::dynamics: ") + what + " has " +
                                  std::to_string(x.size()) + " entries, the model has " +
                                  std::to_string(model.dof()) + " joints");
  }
  bool finite = true;
  if constexpr (std::is_floating_point_v<T>) {
    // x − x is 0 for finite x and NaN otherwise: one vectorised pass, no branch per entry.
    T sum(0);
    for (int i = 0; i < model.dof(); ++i) sum += x[i] - x[i];
    finite = sum == T(0);
  } else {
    for (int i = 0; i < model.dof(); ++i) finite = finite && isfinite(x[i]);
  }
  if (!finite) {
    for (int i = 0; i < model.dof(); ++i)
      if (!isfinite(x[i]))
        throw std::invalid_argument(std::string("conga::dynamics: ") + what + "[" +
                                    std::to_string(i) + "] is not finite");
  }
}

}  // namespace detail

/// Fill data.rotation / data.translation with parent_T_i(q_i) for all bodies.
template <class T, int N>
inline void update_joint_transforms(const Model<T, N>& model,
                                    Data<T, N>& data,
                                    const std::type_identity_t<JointVector<T, N>>& q) {
  detail::check_input(model, q, "q");
  for (int i = 0; i < model.dof(); ++i)
    detail::joint_transform(model, i, q[i], data.rotation[static_cast<std::size_t>(i)],
                            data.translation[static_cast<std::size_t>(i)]);
}

}  // namespace conga::dynamics
