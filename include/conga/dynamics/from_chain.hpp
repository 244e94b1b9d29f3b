#pragma once
/// A dynamics::Model from a kinematics Chain: the bridge between the two modules.
///
/// The chain already holds everything the dynamics needs — per moving joint its type, unit axis
/// and origin motor (fixed joints folded in), per moving link the inertial {mass, com, inertia
/// about the com} in the link frame (bodies welded by fixed joints merged in), and the base and
/// tool motors. This header turns motors into (R, p) pairs, inertials into SpatialInertia, and
/// is the only dynamics header that includes the kinematics and algebra modules.
#include <stdexcept>
#include <string>

#include "conga/algebra/eigen.hpp"
#include "conga/dynamics/model.hpp"
#include "conga/dynamics/spatial_inertia.hpp"
#include "conga/kinematics/chain.hpp"

namespace conga::dynamics {

namespace detail {
template <class T>
inline void rotation_translation(const Motor<T>& M, Matrix3<T>& R, Vector3<T>& p) {
  // M = T(p) R; the chain validated it as a unit motor.
  R = to_quaternion(M).toRotationMatrix();
  p = translation_vector(M);
}
}  // namespace detail

/// The dynamics model of `chain`: same joints, link inertias, base (world ← base link) and tool
/// (last link ← end effector). Gravity defaults to (0, 0, −9.81) m/s² in world axes; change it
/// with Model::set_gravity. Throws std::invalid_argument (naming the chain and the joint) if a
/// link inertial is not valid for the dynamics (see SpatialInertia::validate).
template <class T, int N>
[[nodiscard]] Model<T, N> model_from_chain(const Chain<T, N>& chain) {
  typename Model<T, N>::Bodies bodies{};
  if constexpr (N == Eigen::Dynamic) bodies.resize(static_cast<std::size_t>(chain.dof()));
  for (int i = 0; i < chain.dof(); ++i) {
    const Joint<T>& joint = chain.joint(i);
    const std::string what =
        "dynamics::model_from_chain: chain '" + chain.name() + "', joint '" + joint.name + "'";
    Body<T>& b = bodies[static_cast<std::size_t>(i)];
    if (joint.type == JointType::fixed)
      throw std::invalid_argument(what + ": a fixed joint was not folded by the chain");
    b.type = joint.type;
    b.axis = joint.axis;
    detail::rotation_translation(joint.origin, b.origin_rotation, b.origin_translation);
    const LinkInertial<T>& in = joint.inertial;
    try {
      b.inertia = SpatialInertia<T>::from_com(in.mass, in.com, in.inertia);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(what + ": " + e.what());
    }
  }
  Model<T, N> model(std::move(bodies));
  Matrix3<T> R;
  Vector3<T> p;
  detail::rotation_translation(chain.base(), R, p);
  model.set_base(R, p);
  detail::rotation_translation(chain.tool(), R, p);
  model.set_tool(R, p);
  return model;
}

#if defined(CONGA_PRECOMPILED)
// Compiled once in conga::precompiled (src/precompiled/dynamics.cpp): the model's construction
// (inertias, base and tool checks) is about 1 s of g++ in each unit that makes one.
extern template Model<double, 7> model_from_chain<double, 7>(const Chain<double, 7>&);
extern template Model<double, 6> model_from_chain<double, 6>(const Chain<double, 6>&);
extern template Model<double, Eigen::Dynamic> model_from_chain<double, Eigen::Dynamic>(
    const Chain<double, Eigen::Dynamic>&);
#endif

}  // namespace conga::dynamics
