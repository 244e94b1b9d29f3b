#pragma once
/// Inverse dynamics by the recursive Newton–Euler algorithm, and its two special cases
/// g(q) = rnea(q, 0, 0) and C(q, q̇) q̇ + g(q) = rnea(q, q̇, 0).
///
/// τ = M(q) q̈ + C(q, q̇) q̇ + g(q) − Jᵀ w_ext. Rigid-body terms only: joint friction is kept apart
/// (friction.hpp); add `friction_torque(friction, q̇)` to obtain motor torques.
///
/// Gravity is the model's WORLD gravity turned into base axes (Model::gravity_in_base), and enters
/// as a fictitious upward acceleration of the base (a_base = −g): the base pose is then correct by
/// construction, however the base is tilted or rotated. The outputs are written to data.tau;
/// nothing is allocated. A Data of another model, a wrongly sized or a non-finite input throws
/// std::invalid_argument; the `try_` forms are noexcept and return a Status instead
/// (status.hpp, docs/conventions.md §4).
///
/// Pitfall: the returned reference IS data.tau. Passing it back as an input is safe; holding it
/// across another call on the same Data is not (`rnea(m, d, ...) - gravity_torque(m, d, q)`
/// subtracts data.tau from itself): copy it into a vector first.
#include <type_traits>

#include "conga/dynamics/data.hpp"
#include "conga/dynamics/external_wrench.hpp"
#include "conga/dynamics/joint_transform.hpp"
#include "conga/dynamics/model.hpp"
#include "conga/dynamics/status.hpp"

namespace conga::dynamics {
namespace detail {

/// "No q̇ / q̈" for rnea_sweep's pointer arguments (a typed null: nullptr deduces no vector type).
template <class T, int N>
constexpr const JointVector<T, N>* no_joint_vector() noexcept {
  return nullptr;
}

/// One RNEA sweep in body frames with spatial quantities as (angular, linear) 3-vector pairs.
/// kVelocity / kAcceleration drop the q̇ and q̈ terms at compile time, so g(q) costs a third of
/// a full rnea. kTransformsReady: data.rotation/translation already hold the transforms of q
/// (forward dynamics computes them once for both of its passes).
/// Inputs are read in the forward pass and data.tau is written in the backward pass only, so an
/// input may be data.tau itself. No checks: the public entry points run them first.
template <bool kVelocity,
          bool kAcceleration,
          bool kTransformsReady = false,
          class T,
          int N,
          class Q,
          class Qd = JointVector<T, N>,
          class Qdd = JointVector<T, N>>
inline const JointVector<T, N>& rnea_sweep(const Model<T, N>& model,
                                           Data<T, N>& data,
                                           const Q& q,
                                           const Qd* qd,
                                           const Qdd* qdd,
                                           const std::type_identity_t<ExternalWrench<T>>* ext) {
  const int n = model.dof();
  // Base: at rest, accelerating upwards at −g (gravity in base axes).
  Vector3<T> w_parent = Vector3<T>::Zero();
  Vector3<T> v_parent = Vector3<T>::Zero();
  Vector3<T> dw_parent = Vector3<T>::Zero();
  Vector3<T> dv_parent = -model.gravity_in_base();

  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Body<T>& body = model.bodies()[k];
    Matrix3<T>& E = data.rotation[k];
    Vector3<T>& p = data.translation[k];
    if constexpr (!kTransformsReady) joint_transform(model, i, q[i], E, p);
    const Vector3<T>& a = body.axis;
    const bool revolute = body.type == JointType::revolute;

    // Motion transform parent → body: [ω; v] ↦ [Eᵀω; Eᵀ(v + ω × p)]; the same for accelerations.
    Vector3<T> w, v, dw, dv;
    if constexpr (kVelocity) {
      w = rotate_transpose(E, w_parent);
      v = rotate_transpose(E, Vector3<T>(v_parent + cross(w_parent, p)));
    }
    if constexpr (kVelocity || kAcceleration) {
      dw = rotate_transpose(E, dw_parent);
      dv = rotate_transpose(E, Vector3<T>(dv_parent + cross(dw_parent, p)));
    } else {
      dv = rotate_transpose(E, dv_parent);  // ω = v = dω = 0 along the whole chain
    }
    if constexpr (kVelocity) {
      const T qdi = (*qd)[i];
      // S q̇ and the velocity-product term v_i × (S q̇) of the spatial acceleration.
      if (revolute && model.joint_cache(i).axis_is_z) {
        // a = e_z: x × e_z = (x_y, −x_x, 0).
        w[2] += qdi;
        dw[0] += qdi * w[1];
        dw[1] -= qdi * w[0];
        dv[0] += qdi * v[1];
        dv[1] -= qdi * v[0];
      } else if (revolute) {
        w += qdi * a;
        dw += qdi * cross(w, a);
        dv += qdi * cross(v, a);
      } else {
        v += qdi * a;
        dv += qdi * cross(w, a);
      }
    }
    if constexpr (kAcceleration) {
      const T qddi = (*qdd)[i];
      if (revolute)
        dw += qddi * a;
      else
        dv += qddi * a;
    }

    // Newton–Euler for body i about its origin: F = I A + V ×* (I V).
    const SpatialInertia<T>& I = body.inertia;
    Vector3<T> moment, force;
    if constexpr (kVelocity || kAcceleration) {
      moment = rotate(I.rotational, dw) + cross(I.first_moment, dv);
      force = I.mass * dv - cross(I.first_moment, dw);
    } else {
      moment = cross(I.first_moment, dv);
      force = I.mass * dv;
    }
    if constexpr (kVelocity) {
      const Vector3<T> angular_momentum = rotate(I.rotational, w) + cross(I.first_moment, v);
      const Vector3<T> linear_momentum = I.mass * v - cross(I.first_moment, w);
      moment += cross(w, angular_momentum) + cross(v, linear_momentum);
      force += cross(w, linear_momentum);
      data.angular_velocity[k] = w;
      data.linear_velocity[k] = v;
      w_parent = w;
      v_parent = v;
    }
    if constexpr (kVelocity || kAcceleration) {
      data.angular_acceleration[k] = dw;
      dw_parent = dw;
    }
    data.linear_acceleration[k] = dv;
    dv_parent = dv;
    data.moment[k] = moment;
    data.force[k] = force;
  }

  if (ext != nullptr) {
    Vector3<T> moment, force;
    external_wrench_on_last_body(model, data, *ext, moment, force);
    data.moment[static_cast<std::size_t>(n - 1)] -= moment;
    data.force[static_cast<std::size_t>(n - 1)] -= force;
  }

  // Backward: τ_i = S_iᵀ F_i, and F_i is transmitted to the parent through the force transform
  // [n; f] ↦ [E n + p × E f; E f].
  for (int i = n - 1; i >= 0; --i) {
    const auto k = static_cast<std::size_t>(i);
    const Body<T>& body = model.bodies()[k];
    data.tau[i] = body.type == JointType::revolute ? body.axis.dot(data.moment[k])
                                                   : body.axis.dot(data.force[k]);
    if (i > 0) {
      const Vector3<T> f = rotate(data.rotation[k], data.force[k]);
      data.force[k - 1] += f;
      data.moment[k - 1] +=
          rotate(data.rotation[k], data.moment[k]) + cross(data.translation[k], f);
    }
  }
  return data.tau;
}

/// g(q): the sweep without q̇ and q̈ in a function of its own, which conga::precompiled holds
/// (below). Flattened because the other dynamics kernels, compiled on their own in one unit, had
/// Eigen's small fixed-size assignments left out of line by g++ (its unit-growth limit;
/// docs/benchmarks.md, compile time).
template <class T, int N, class Q>
[[gnu::flatten]] const JointVector<T, N>& gravity_sweep(const Model<T, N>& model,
                                                        Data<T, N>& data,
                                                        const Q& q) {
  return rnea_sweep<false, false>(model, data, q, no_joint_vector<T, N>(), no_joint_vector<T, N>(),
                                  nullptr);
}

}  // namespace detail

// gravity_sweep is compiled once in conga::precompiled (src/precompiled/dynamics.cpp) for double
// and 7, 6 or a run-time number of joints, at its one argument type (status.hpp,
// joint_vector_argument): a unit that links it (CONGA_PRECOMPILED) compiles no sweep for
// gravity_torque. The other dynamics kernels stay in the headers (docs/benchmarks.md, compile
// time: the residuals in conga::precompiled).
#define CONGA_DYNAMICS_GRAVITY_INSTANTIATION(PREFIX, N)       \
  PREFIX const JointVector<double, N>& detail::gravity_sweep( \
      const Model<double, N>&, Data<double, N>&, const JointVector<double, N>&);
#if defined(CONGA_PRECOMPILED)
CONGA_DYNAMICS_GRAVITY_INSTANTIATION(extern template, 7)
CONGA_DYNAMICS_GRAVITY_INSTANTIATION(extern template, 6)
CONGA_DYNAMICS_GRAVITY_INSTANTIATION(extern template, Eigen::Dynamic)
#endif

/// τ = M(q) q̈ + C(q, q̇) q̇ + g(q) − Jᵀ w_ext, into data.tau (also returned).
/// Units: rad, rad/s, rad/s² (m, m/s, m/s² for prismatic joints) → N·m (N).
template <class T, int N, class Dq, class Dqd, class Dqdd>
inline const JointVector<T, N>& rnea(const Model<T, N>& model,
                                     Data<T, N>& data,
                                     const Eigen::MatrixBase<Dq>& q,
                                     const Eigen::MatrixBase<Dqd>& qd,
                                     const Eigen::MatrixBase<Dqdd>& qdd,
                                     const ExternalWrench<T>* external_wrench = nullptr) {
  detail::check_data(model, data, "rnea");
  detail::check_input(model, q, "q");
  detail::check_input(model, qd, "qd");
  detail::check_input(model, qdd, "qdd");
  detail::check_wrench(external_wrench);
  // The transforms first, the sines and cosines of all joints in one vectorised loop, then the
  // sweep: 349 → 250 ns for the Panda (docs/benchmarks.md, dynamics, 2026-12-24).
  detail::joint_transforms_unchecked(model, data, q.derived());
  return detail::rnea_sweep<true, true, true>(model, data, q.derived(), &qd.derived(),
                                              &qdd.derived(), external_wrench);
}

/// rnea without exceptions, for the control path: data.tau holds τ when the result is
/// Status::ok and zeros otherwise.
template <class T, int N, class Dq, class Dqd, class Dqdd>
[[nodiscard]] inline Status try_rnea(const Model<T, N>& model,
                                     Data<T, N>& data,
                                     const Eigen::MatrixBase<Dq>& q,
                                     const Eigen::MatrixBase<Dqd>& qd,
                                     const Eigen::MatrixBase<Dqdd>& qdd,
                                     const ExternalWrench<T>* external_wrench = nullptr) noexcept {
  const Status s =
      detail::first_failure({detail::data_status(model, data), detail::input_status(model, q),
                             detail::input_status(model, qd), detail::input_status(model, qdd),
                             detail::wrench_status(external_wrench)});
  if (s != Status::ok) {
    data.tau.setZero();
    return s;
  }
  detail::joint_transforms_unchecked(model, data, q.derived());  // as in rnea
  detail::rnea_sweep<true, true, true>(model, data, q.derived(), &qd.derived(), &qdd.derived(),
                                       external_wrench);
  return Status::ok;
}

/// Gravity torques g(q) = rnea(q, 0, 0), into data.tau.
template <class T, int N, class Dq>
inline const JointVector<T, N>& gravity_torque(const Model<T, N>& model,
                                               Data<T, N>& data,
                                               const Eigen::MatrixBase<Dq>& q) {
  detail::check_data(model, data, "gravity_torque");
  detail::check_input(model, q, "q");
  return detail::gravity_sweep(model, data, detail::joint_vector_argument<T, N>(q));
}

/// gravity_torque without exceptions: data.tau holds g(q) on Status::ok, zeros otherwise.
template <class T, int N, class Dq>
[[nodiscard]] inline Status try_gravity_torque(const Model<T, N>& model,
                                               Data<T, N>& data,
                                               const Eigen::MatrixBase<Dq>& q) noexcept {
  const Status s =
      detail::first_failure({detail::data_status(model, data), detail::input_status(model, q)});
  if (s != Status::ok) {
    data.tau.setZero();
    return s;
  }
  detail::gravity_sweep(model, data, detail::joint_vector_argument<T, N>(q));
  return Status::ok;
}

/// Nonlinear effects C(q, q̇) q̇ + g(q) (− Jᵀ w_ext if given) = rnea(q, q̇, 0), into data.tau.
template <class T, int N, class Dq, class Dqd>
inline const JointVector<T, N>& nonlinear_effects(
    const Model<T, N>& model,
    Data<T, N>& data,
    const Eigen::MatrixBase<Dq>& q,
    const Eigen::MatrixBase<Dqd>& qd,
    const ExternalWrench<T>* external_wrench = nullptr) {
  detail::check_data(model, data, "nonlinear_effects");
  detail::check_input(model, q, "q");
  detail::check_input(model, qd, "qd");
  detail::check_wrench(external_wrench);
  detail::joint_transforms_unchecked(model, data, q.derived());  // as in rnea
  return detail::rnea_sweep<true, false, true>(model, data, q.derived(), &qd.derived(),
                                               detail::no_joint_vector<T, N>(), external_wrench);
}

/// nonlinear_effects without exceptions: data.tau holds the result on Status::ok, zeros otherwise.
template <class T, int N, class Dq, class Dqd>
[[nodiscard]] inline Status try_nonlinear_effects(
    const Model<T, N>& model,
    Data<T, N>& data,
    const Eigen::MatrixBase<Dq>& q,
    const Eigen::MatrixBase<Dqd>& qd,
    const ExternalWrench<T>* external_wrench = nullptr) noexcept {
  const Status s = detail::first_failure(
      {detail::data_status(model, data), detail::input_status(model, q),
       detail::input_status(model, qd), detail::wrench_status(external_wrench)});
  if (s != Status::ok) {
    data.tau.setZero();
    return s;
  }
  detail::joint_transforms_unchecked(model, data, q.derived());  // as in rnea
  detail::rnea_sweep<true, false, true>(model, data, q.derived(), &qd.derived(),
                                        detail::no_joint_vector<T, N>(), external_wrench);
  return Status::ok;
}

}  // namespace conga::dynamics
