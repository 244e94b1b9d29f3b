#pragma once
/// The joint-space mass matrix M(q) by the composite rigid body algorithm.
///
/// Worked in body frames, from the tip inwards (docs/math/dynamics.md §5): the composite inertia
/// I^c_i of bodies i..n−1, about body i's origin in its axes, is the ten-number SpatialInertia;
/// the wrench F_i = I^c_i S_i that moves it along joint i's axis at unit rate is read off it (for a
/// z axis it is a column of the 6×6, i.e. loads); the wrenches of all the joints beyond i are then
/// carried one frame inwards together, and M_{i−1,c} = S_{i−1}ᵀ F_c is one component of each
/// (again for a z axis). Only the upper triangle is computed; it is mirrored.
#include <type_traits>

#include "conga/dynamics/data.hpp"
#include "conga/dynamics/joint_transform.hpp"
#include "conga/dynamics/model.hpp"
#include "conga/dynamics/status.hpp"

namespace conga::dynamics {

namespace detail {

/// CRBA on the joint transforms already in data.rotation / data.translation.
///
/// data.composite_force holds the wrenches F_c (row c: angular n, then linear f) of the joints
/// c ≥ i, all in body i's frame, while joint i is processed. Its columns are the six components,
/// so the inner loop over c reads and writes contiguous arrays (vectorised for double).
template <class T, int N>
inline const JointMatrix<T, N>& mass_matrix_from_transforms(const Model<T, N>& model,
                                                            Data<T, N>& data) {
  const int n = model.dof();
  auto& M = data.mass_matrix;
  auto& F = data.composite_force;
  T* const nx = F.col(0).data();
  T* const ny = F.col(1).data();
  T* const nz = F.col(2).data();
  T* const fx = F.col(3).data();
  T* const fy = F.col(4).data();
  T* const fz = F.col(5).data();

  for (int i = n - 1; i >= 0; --i) {
    const auto k = static_cast<std::size_t>(i);
    const Body<T>& body = model.bodies()[k];
    // I^c_i = I_i + ᶦX_{i+1}* I^c_{i+1} ᶦ⁺¹X_i, the second term added when joint i+1 was done.
    const SpatialInertia<T>& Ic = i == n - 1 ? body.inertia : data.composite[k];
    const Vector3<T>& h = Ic.first_moment;
    const Vector3<T>& a = body.axis;

    // F_i = I^c_i S_i = [Ī ω + h × v; m v − h × ω] at unit rate along the joint axis.
    if (body.type == JointType::revolute) {
      if (model.joint_cache(i).axis_is_z) {  // ω = e_z: Ī's third column and (−h_y, h_x, 0)
        nx[i] = Ic.rotational(0, 2);
        ny[i] = Ic.rotational(1, 2);
        nz[i] = Ic.rotational(2, 2);
        fx[i] = -h.y();
        fy[i] = h.x();
        fz[i] = T(0);
        M(i, i) = nz[i];
      } else {
        const Vector3<T> moment = rotate(Ic.rotational, a);
        const Vector3<T> force = cross(a, h);
        nx[i] = moment.x();
        ny[i] = moment.y();
        nz[i] = moment.z();
        fx[i] = force.x();
        fy[i] = force.y();
        fz[i] = force.z();
        M(i, i) = a.dot(moment);
      }
    } else {
      const Vector3<T> moment = cross(h, a);
      nx[i] = moment.x();
      ny[i] = moment.y();
      nz[i] = moment.z();
      fx[i] = Ic.mass * a.x();
      fy[i] = Ic.mass * a.y();
      fz[i] = Ic.mass * a.z();
      M(i, i) = Ic.mass;  // |a| = 1
    }
    if (i == 0) break;

    // Every F_c (c ≥ i) into the parent's frame by the force transform
    // [n; f] ↦ [E n + p × E f; E f], then M_{i−1,c} = S_{i−1}ᵀ F_c.
    const Matrix3<T>& E = data.rotation[k];
    const Vector3<T>& p = data.translation[k];
    const T e00 = E(0, 0), e01 = E(0, 1), e02 = E(0, 2);
    const T e10 = E(1, 0), e11 = E(1, 1), e12 = E(1, 2);
    const T e20 = E(2, 0), e21 = E(2, 1), e22 = E(2, 2);
    const T px = p.x(), py = p.y(), pz = p.z();
    for (int c = i; c < n; ++c) {
      const T gx = e00 * fx[c] + e01 * fy[c] + e02 * fz[c];
      const T gy = e10 * fx[c] + e11 * fy[c] + e12 * fz[c];
      const T gz = e20 * fx[c] + e21 * fy[c] + e22 * fz[c];
      const T mx = e00 * nx[c] + e01 * ny[c] + e02 * nz[c] + (py * gz - pz * gy);
      const T my = e10 * nx[c] + e11 * ny[c] + e12 * nz[c] + (pz * gx - px * gz);
      const T mz = e20 * nx[c] + e21 * ny[c] + e22 * nz[c] + (px * gy - py * gx);
      nx[c] = mx;
      ny[c] = my;
      nz[c] = mz;
      fx[c] = gx;
      fy[c] = gy;
      fz[c] = gz;
    }
    const auto kp = k - 1;
    const Body<T>& parent = model.bodies()[kp];
    const Vector3<T>& u = parent.axis;
    if (parent.type == JointType::revolute && model.joint_cache(i - 1).axis_is_z) {
      for (int c = i; c < n; ++c) M(i - 1, c) = nz[c];
    } else if (parent.type == JointType::revolute) {
      for (int c = i; c < n; ++c) M(i - 1, c) = u.x() * nx[c] + u.y() * ny[c] + u.z() * nz[c];
    } else {
      for (int c = i; c < n; ++c) M(i - 1, c) = u.x() * fx[c] + u.y() * fy[c] + u.z() * fz[c];
    }
    for (int c = i; c < n; ++c) M(c, i - 1) = M(i - 1, c);

    // I^c_{i−1} = I_{i−1} + (I^c_i moved to the parent's origin and axes).
    data.composite[kp] = parent.inertia + Ic.transformed(E, p);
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
