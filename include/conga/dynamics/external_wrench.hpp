#pragma once
/// An external wrench acting on the chain's tool (end-effector) frame.
///
/// Sign: the wrench is exerted BY the environment ON the robot. Inverse dynamics then returns
/// τ = M q̈ + C q̇ + g − Jᵀ w (the motors need less torque when the environment pushes along the
/// motion), and forward dynamics accelerates the chain along Jᵀ w — Pinocchio's `fext` convention.
/// J is the tool's geometric Jacobian in the same frame as w (rows [linear; angular]).
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "conga/dynamics/data.hpp"
#include "conga/dynamics/model.hpp"
#include "conga/dynamics/types.hpp"

namespace conga::dynamics {

/// Frame in which an external wrench's components are given. In both the force acts at the tool
/// origin and the moment is about the tool origin; only the axes differ (the names follow
/// Pinocchio's LOCAL and LOCAL_WORLD_ALIGNED, as for our geometric Jacobians).
enum class WrenchFrame : std::uint8_t {
  body,           ///< tool axes
  world_aligned,  ///< world axes (not base axes: a tilted base tilts nothing here)
};

template <class T>
struct ExternalWrench {
  Vector6<T> wrench = Vector6<T>::Zero();  ///< [force (N); moment about the tool origin (N·m)]
  WrenchFrame frame = WrenchFrame::body;
};

namespace detail {

/// The external wrench as (moment about the last body's origin, force), in the last body's axes.
/// Needs data.rotation / data.translation of the current q; the wrench is checked by the caller.
template <class T, int N>
inline void external_wrench_on_last_body(const Model<T, N>& model,
                                         const Data<T, N>& data,
                                         const ExternalWrench<T>& ext,
                                         Vector3<T>& moment,
                                         Vector3<T>& force) {
  Vector3<T> f_tool = ext.wrench.template head<3>();
  Vector3<T> n_tool = ext.wrench.template tail<3>();
  if (ext.frame == WrenchFrame::world_aligned) {
    // world_R_tool = world_R_base · Π parent_R_i · last_R_tool; bring both parts to tool axes.
    Matrix3<T> world_R_tool = model.base_rotation();
    for (int i = 0; i < model.dof(); ++i)
      world_R_tool = world_R_tool * data.rotation[static_cast<std::size_t>(i)];
    world_R_tool = world_R_tool * model.tool_rotation();
    f_tool = world_R_tool.transpose() * f_tool;
    n_tool = world_R_tool.transpose() * n_tool;
  }
  force = model.tool_rotation() * f_tool;
  moment = model.tool_rotation() * n_tool + cross(model.tool_translation(), force);
}

}  // namespace detail
}  // namespace conga::dynamics
