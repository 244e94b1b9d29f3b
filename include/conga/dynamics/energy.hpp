#pragma once
/// Kinetic and potential energy of the chain, computed body by body (not from M(q)), so that
/// ½ q̇ᵀ M q̇ = kinetic_energy and g(q) = ∂potential_energy/∂q are independent checks.
#include <type_traits>

#include "conga/dynamics/data.hpp"
#include "conga/dynamics/joint_transform.hpp"
#include "conga/dynamics/model.hpp"
#include "conga/dynamics/status.hpp"

namespace conga::dynamics {

/// T = Σ_i ½ V_iᵀ I_i V_i over the body twists V_i [J]. Uses data.rotation/translation and the
/// velocity fields as scratch.
template <class T, int N, class Dq, class Dqd>
inline T kinetic_energy(const Model<T, N>& model,
                        Data<T, N>& data,
                        const Eigen::MatrixBase<Dq>& q,
                        const Eigen::MatrixBase<Dqd>& qd) {
  using detail::cross;
  detail::check_data(model, data, "kinetic_energy");
  detail::check_input(model, q, "q");
  detail::check_input(model, qd, "qd");
  Vector3<T> w = Vector3<T>::Zero();
  Vector3<T> v = Vector3<T>::Zero();
  T energy(0);
  for (int i = 0; i < model.dof(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Body<T>& body = model.bodies()[k];
    Matrix3<T>& E = data.rotation[k];
    Vector3<T>& p = data.translation[k];
    detail::joint_transform(model, i, q[i], E, p);
    const Vector3<T> w_body =
        E.transpose() * w +
        (body.type == JointType::revolute ? Vector3<T>(qd[i] * body.axis) : Vector3<T>::Zero());
    const Vector3<T> v_body =
        E.transpose() * (v + cross(w, p)) +
        (body.type == JointType::prismatic ? Vector3<T>(qd[i] * body.axis) : Vector3<T>::Zero());
    w = w_body;
    v = v_body;
    data.angular_velocity[k] = w;
    data.linear_velocity[k] = v;
    const SpatialInertia<T>& I = body.inertia;
    const Vector3<T> L = I.rotational * w + cross(I.first_moment, v);
    const Vector3<T> P = I.mass * v - cross(I.first_moment, w);
    energy += T(0.5) * (w.dot(L) + v.dot(P));
  }
  return energy;
}

/// U = −Σ_i m_i g · c_i over the bodies' centres of mass c_i in WORLD coordinates [J], so it
/// depends on the whole base pose (its translation adds a constant). Zero at U's reference is
/// the world origin.
template <class T, int N, class Dq>
inline T potential_energy(const Model<T, N>& model,
                          Data<T, N>& data,
                          const Eigen::MatrixBase<Dq>& q) {
  detail::check_data(model, data, "potential_energy");
  detail::check_input(model, q, "q");
  Matrix3<T> R = Matrix3<T>::Identity();
  Vector3<T> o = Vector3<T>::Zero();
  Vector3<T> first_moment_base = Vector3<T>::Zero();  // Σ m_i c_i in base coordinates
  T total_mass(0);
  for (int i = 0; i < model.dof(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    detail::joint_transform(model, i, q[i], data.rotation[k], data.translation[k]);
    o += R * data.translation[k];
    R = R * data.rotation[k];
    const SpatialInertia<T>& I = model.bodies()[k].inertia;
    first_moment_base += R * I.first_moment + I.mass * o;
    total_mass += I.mass;
  }
  const Vector3<T> first_moment_world =
      model.base_rotation() * first_moment_base + total_mass * model.base_translation();
  return -model.gravity().dot(first_moment_world);
}

}  // namespace conga::dynamics
