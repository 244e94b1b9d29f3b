#pragma once
/// Forward dynamics by the articulated-body algorithm (Featherstone), O(n).
///
/// q̈ = M(q)⁻¹ (τ − C(q, q̇) q̇ − g(q) + Jᵀ w_ext) without forming M. Kept beside the CRBA +
/// Cholesky route of forward_dynamics.hpp: both are measured in benchmarks/dynamics/ and the
/// faster one at 7 joints is what `forward_dynamics` uses (docs/math/dynamics.md §6). Spatial
/// 6-vectors here are angular first, [ω; v] — the order of the motor bivector coefficients
/// {e23, e31, e12, e1∞, e2∞, e3∞}.
#include <stdexcept>
#include <string>
#include <type_traits>

#include "conga/dynamics/data.hpp"
#include "conga/dynamics/external_wrench.hpp"
#include "conga/dynamics/joint_transform.hpp"
#include "conga/dynamics/model.hpp"
#include "conga/dynamics/status.hpp"

namespace conga::dynamics {
namespace detail {

/// Angular-first 6×6 of a rigid-body inertia: [[Ī, [h]×], [−[h]×, m·1]].
template <class T>
inline void inertia_matrix_angular_first(const SpatialInertia<T>& I, Matrix6<T>& out) {
  const Matrix3<T> H = skew(I.first_moment);
  out.template topLeftCorner<3, 3>() = I.rotational;
  out.template topRightCorner<3, 3>() = H;
  out.template bottomLeftCorner<3, 3>() = -H;
  out.template bottomRightCorner<3, 3>() = I.mass * Matrix3<T>::Identity();
}

/// parent += X* Ia X*ᵀ for a symmetric angular-first [[A, B], [Bᵀ, C]] given in the child, where
/// the child has orientation E and origin p in the parent. Rotating first and shifting second:
/// B'' = B' + P C', A'' = A' + P B'ᵀ − B'' P, C'' = C' with primes = E(·)Eᵀ and P = [p]×.
template <class T>
inline void add_articulated_to_parent(const Matrix6<T>& Ia,
                                      const Matrix3<T>& E,
                                      const Vector3<T>& p,
                                      Matrix6<T>& parent) {
  const Matrix3<T> A = E * Ia.template topLeftCorner<3, 3>() * E.transpose();
  const Matrix3<T> B = E * Ia.template topRightCorner<3, 3>() * E.transpose();
  const Matrix3<T> C = E * Ia.template bottomRightCorner<3, 3>() * E.transpose();
  const Matrix3<T> P = skew(p);
  const Matrix3<T> B2 = B + P * C;
  const Matrix3<T> A2 = A + P * B.transpose() - B2 * P;
  parent.template topLeftCorner<3, 3>() += A2;
  parent.template topRightCorner<3, 3>() += B2;
  parent.template bottomLeftCorner<3, 3>() += B2.transpose();
  parent.template bottomRightCorner<3, 3>() += C;
}

/// The three ABA passes, without checks. Inputs are read in passes 1–2 and data.qdd is written in
/// pass 3 only, so an input may be data.qdd itself. Returns the first joint whose articulated
/// inertia about its axis is not positive (M singular; data.qdd untouched), or −1.
template <class T, int N, class Q, class Qd, class Tau>
inline int aba_passes(const Model<T, N>& model,
                      Data<T, N>& data,
                      const Q& q,
                      const Qd& qd,
                      const Tau& tau,
                      const ExternalWrench<T>* external_wrench) {
  using detail::cross;
  const int n = model.dof();

  // Pass 1 (out): velocities, velocity-product accelerations c_i, rigid inertias and bias forces.
  Vector3<T> w_parent = Vector3<T>::Zero();
  Vector3<T> v_parent = Vector3<T>::Zero();
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Body<T>& body = model.bodies()[k];
    Matrix3<T>& E = data.rotation[k];
    Vector3<T>& p = data.translation[k];
    detail::joint_transform(model, i, q[i], E, p);
    Vector3<T> w = E.transpose() * w_parent;
    Vector3<T> v = E.transpose() * (v_parent + cross(w_parent, p));
    const Vector3<T>& a = body.axis;
    Vector6<T>& c = data.bias_acceleration[k];
    if (body.type == JointType::revolute) {
      w += qd[i] * a;
      c.template head<3>() = qd[i] * cross(w, a);
      c.template tail<3>() = qd[i] * cross(v, a);
    } else {
      v += qd[i] * a;
      c.template head<3>().setZero();
      c.template tail<3>() = qd[i] * cross(w, a);
    }
    data.angular_velocity[k] = w;
    data.linear_velocity[k] = v;
    w_parent = w;
    v_parent = v;

    const SpatialInertia<T>& I = body.inertia;
    detail::inertia_matrix_angular_first(I, data.articulated_inertia[k]);
    const Vector3<T> L = I.rotational * w + cross(I.first_moment, v);
    const Vector3<T> P = I.mass * v - cross(I.first_moment, w);
    data.bias_force[k].template head<3>() = cross(w, L) + cross(v, P);
    data.bias_force[k].template tail<3>() = cross(w, P);
  }
  if (external_wrench != nullptr) {
    Vector3<T> moment, force;
    detail::external_wrench_on_last_body(model, data, *external_wrench, moment, force);
    const auto last = static_cast<std::size_t>(n - 1);
    data.bias_force[last].template head<3>() -= moment;
    data.bias_force[last].template tail<3>() -= force;
  }

  // Pass 2 (in): articulated inertias and bias forces.
  for (int i = n - 1; i >= 0; --i) {
    const auto k = static_cast<std::size_t>(i);
    const Body<T>& body = model.bodies()[k];
    const Matrix6<T>& IA = data.articulated_inertia[k];
    const Vector6<T>& pA = data.bias_force[k];
    Vector6<T>& U = data.joint_force_column[k];
    T D, u;
    if (body.type == JointType::revolute && model.joint_cache(i).axis_is_z) {
      U = IA.col(2);
      D = U[2];
      u = tau[i] - pA[2];
    } else if (body.type == JointType::revolute) {
      U = IA.template leftCols<3>() * body.axis;
      D = body.axis.dot(U.template head<3>());
      u = tau[i] - body.axis.dot(pA.template head<3>());
    } else {
      U = IA.template rightCols<3>() * body.axis;
      D = body.axis.dot(U.template tail<3>());
      u = tau[i] - body.axis.dot(pA.template tail<3>());
    }
    if (!(D > T(0))) return i;
    const T Dinv = T(1) / D;
    data.inverse_joint_inertia[i] = Dinv;
    data.joint_bias[i] = u;
    if (i > 0) {
      const Matrix6<T> Ia = IA - (Dinv * U) * U.transpose();
      const Vector6<T> pa = pA + Ia * data.bias_acceleration[k] + (u * Dinv) * U;
      const Matrix3<T>& E = data.rotation[k];
      const Vector3<T>& p = data.translation[k];
      detail::add_articulated_to_parent(Ia, E, p, data.articulated_inertia[k - 1]);
      const Vector3<T> f = E * pa.template tail<3>();
      data.bias_force[k - 1].template head<3>() += E * pa.template head<3>() + cross(p, f);
      data.bias_force[k - 1].template tail<3>() += f;
    }
  }

  // Pass 3 (out): accelerations, starting from the base's fictitious −g.
  Vector3<T> dw_parent = Vector3<T>::Zero();
  Vector3<T> dv_parent = -model.gravity_in_base();
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Body<T>& body = model.bodies()[k];
    const Matrix3<T>& E = data.rotation[k];
    const Vector3<T>& p = data.translation[k];
    Vector6<T>& A = data.acceleration6[k];
    A.template head<3>() = E.transpose() * dw_parent;
    A.template tail<3>() = E.transpose() * (dv_parent + cross(dw_parent, p));
    A += data.bias_acceleration[k];
    const T qdd =
        data.inverse_joint_inertia[i] * (data.joint_bias[i] - data.joint_force_column[k].dot(A));
    data.qdd[i] = qdd;
    if (body.type == JointType::revolute)
      A.template head<3>() += qdd * body.axis;
    else
      A.template tail<3>() += qdd * body.axis;
    dw_parent = A.template head<3>();
    dv_parent = A.template tail<3>();
  }
  return -1;
}

}  // namespace detail

/// q̈ by the articulated-body algorithm, into data.qdd (also returned). Throws
/// std::invalid_argument for a Data of another model or a non-finite or wrongly sized input, and
/// std::runtime_error when a joint moves no inertia (the articulated inertia about its axis is
/// not positive, M is singular).
template <class T, int N, class Dq, class Dqd, class Dtau>
inline const JointVector<T, N>& aba(const Model<T, N>& model,
                                    Data<T, N>& data,
                                    const Eigen::MatrixBase<Dq>& q,
                                    const Eigen::MatrixBase<Dqd>& qd,
                                    const Eigen::MatrixBase<Dtau>& tau,
                                    const ExternalWrench<T>* external_wrench = nullptr) {
  detail::check_data(model, data, "aba");
  detail::check_input(model, q, "q");
  detail::check_input(model, qd, "qd");
  detail::check_input(model, tau, "tau");
  detail::check_wrench(external_wrench);
  const int joint =
      detail::aba_passes(model, data, q.derived(), qd.derived(), tau.derived(), external_wrench);
  if (joint >= 0)
    throw std::runtime_error("conga::dynamics::aba: joint " + std::to_string(joint) +
                             " moves no inertia (articulated inertia about its axis is not "
                             "positive)");
  return data.qdd;
}

/// aba without exceptions: data.qdd holds q̈ on Status::ok, zeros otherwise.
template <class T, int N, class Dq, class Dqd, class Dtau>
[[nodiscard]] inline Status try_aba(const Model<T, N>& model,
                                    Data<T, N>& data,
                                    const Eigen::MatrixBase<Dq>& q,
                                    const Eigen::MatrixBase<Dqd>& qd,
                                    const Eigen::MatrixBase<Dtau>& tau,
                                    const ExternalWrench<T>* external_wrench = nullptr) noexcept {
  Status s =
      detail::first_failure({detail::data_status(model, data), detail::input_status(model, q),
                             detail::input_status(model, qd), detail::input_status(model, tau),
                             detail::wrench_status(external_wrench)});
  if (s == Status::ok && detail::aba_passes(model, data, q.derived(), qd.derived(), tau.derived(),
                                            external_wrench) >= 0)
    s = Status::not_positive_definite;
  if (s != Status::ok) data.qdd.setZero();
  return s;
}

}  // namespace conga::dynamics
