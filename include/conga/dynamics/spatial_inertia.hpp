#pragma once
/// Rigid-body inertia in the compact form used by every dynamics algorithm.
///
/// A rigid body's inertia is the symmetric linear map from its twist (a motor-algebra bivector,
/// see docs/math/dynamics.md) to its momentum (a wrench, the bivector's dual). Of the 21 numbers
/// of a symmetric 6×6 matrix only 10 are free: the mass m, the first moment h = m·c and the
/// rotational inertia Ī about the frame origin. We store exactly those 10, so applying the map,
/// moving it to another frame and adding two bodies cost a few dozen flops instead of 6×6 products.
#include <cmath>
#include <stdexcept>
#include <string>

#include "conga/dynamics/types.hpp"

namespace conga::dynamics {

/// Inertia of a rigid body about the origin of a frame F, in F's axes.
///
/// Invariants (checked by `validate`): mass ≥ 0 and finite; `rotational` symmetric; a body of zero
/// mass has zero first moment. Units: kg, kg·m, kg·m².
template <class T>
struct SpatialInertia {
  T mass = T(0);                                 ///< m [kg]
  Vector3<T> first_moment = Vector3<T>::Zero();  ///< h = m·c, c the centre of mass in F [kg·m]
  Matrix3<T> rotational = Matrix3<T>::Zero();    ///< Ī about F's origin, F's axes [kg·m²]

  /// From URDF-style data: mass, centre of mass `com` in F, inertia tensor about the centre of
  /// mass with axes parallel to F. Ī = I_c + m([c]×)ᵀ[c]× (parallel-axis theorem).
  static SpatialInertia from_com(const T& mass,
                                 const Vector3<T>& com,
                                 const Matrix3<T>& inertia_about_com) {
    SpatialInertia I;
    I.mass = mass;
    I.first_moment = mass * com;
    const Matrix3<T> C = detail::skew(com);
    I.rotational = inertia_about_com - mass * (C * C);
    I.validate("SpatialInertia::from_com");
    return I;
  }

  /// Centre of mass in F. A massless body has none: returns zero (documented finite result).
  Vector3<T> com() const {
    if (!(mass > T(0))) return Vector3<T>::Zero();
    return first_moment / mass;
  }

  /// Inertia tensor about the centre of mass, axes of F: I_c = Ī + [h]×[h]×/m.
  Matrix3<T> inertia_about_com() const {
    if (!(mass > T(0))) return rotational;
    const Matrix3<T> H = detail::skew(first_moment);
    return rotational + (H * H) / mass;
  }

  /// Momentum of the body moving with twist [v; ω] (v: velocity of F's origin, ω: angular
  /// velocity, both in F's axes): [p; L] = [m v − h × ω; Ī ω + h × v], linear first.
  Vector6<T> momentum(const Vector6<T>& twist) const {
    const Vector3<T> v = twist.template head<3>();
    const Vector3<T> w = twist.template tail<3>();
    Vector6<T> out;
    out.template head<3>() = mass * v - detail::cross(first_moment, w);
    out.template tail<3>() = rotational * w + detail::cross(first_moment, v);
    return out;
  }

  /// The same map as a 6×6 matrix acting on [v; ω] (linear first, the team's row order):
  /// [[m·1, −[h]×], [[h]×, Ī]]. For tests and interop; the algorithms never build it.
  Matrix6<T> matrix() const {
    Matrix6<T> M;
    const Matrix3<T> H = detail::skew(first_moment);
    M.template topLeftCorner<3, 3>() = mass * Matrix3<T>::Identity();
    M.template topRightCorner<3, 3>() = -H;
    M.template bottomLeftCorner<3, 3>() = H;
    M.template bottomRightCorner<3, 3>() = rotational;
    return M;
  }

  /// This inertia (given about frame B, in B's axes) expressed about frame A, where B has
  /// orientation R and origin p in A (A_T_B = (R, p)).
  /// h_A = R h + m p;  Ī_A = R Ī Rᵀ − m[p]×[p]× − [p]×[R h]× − [R h]×[p]×, evaluated with
  /// [a]×[b]× = b aᵀ − (a·b) 1 as  R Ī Rᵀ + (m|p|² + 2 p·Rh) 1 − h_A pᵀ − p (R h)ᵀ  (symmetric; the
  /// upper triangle is computed and mirrored: the CRBA's hot spot).
  SpatialInertia transformed(const Matrix3<T>& R, const Vector3<T>& p) const {
    SpatialInertia out;
    out.mass = mass;
    const Vector3<T> h = detail::rotate(R, first_moment);
    out.first_moment = h + mass * p;
    const Matrix3<T> RI = detail::multiply(R, rotational);
    const T shift = mass * p.squaredNorm() + T(2) * p.dot(h);
    for (int r = 0; r < 3; ++r)
      for (int c = r; c < 3; ++c) {
        T v = RI(r, 0) * R(c, 0) + RI(r, 1) * R(c, 1) + RI(r, 2) * R(c, 2) -
              out.first_moment[r] * p[c] - p[r] * h[c];
        if (r == c) v += shift;
        out.rotational(r, c) = v;
        out.rotational(c, r) = v;
      }
    return out;
  }

  /// Two bodies rigidly joined, both given about the same frame.
  SpatialInertia operator+(const SpatialInertia& other) const {
    SpatialInertia out;
    out.mass = mass + other.mass;
    out.first_moment = first_moment + other.first_moment;
    out.rotational = rotational + other.rotational;
    return out;
  }
  SpatialInertia& operator+=(const SpatialInertia& other) {
    mass += other.mass;
    first_moment += other.first_moment;
    rotational += other.rotational;
    return *this;
  }

  /// Same body with another scalar type (double → float, double → ceres::Jet, ...).
  template <class U>
  SpatialInertia<U> cast() const {
    SpatialInertia<U> out;
    out.mass = U(mass);
    out.first_moment = first_moment.template cast<U>();
    out.rotational = rotational.template cast<U>();
    return out;
  }

  /// Throws std::invalid_argument naming `what` and the offending quantity when the invariants
  /// above do not hold.
  void validate(const std::string& what) const {
    using std::abs;
    using std::isfinite;
    if (!isfinite(mass) || mass < T(0))
      throw std::invalid_argument(what + ": mass must be finite and >= 0");
    for (int i = 0; i < 3; ++i) {
      if (!isfinite(first_moment[i]))
        throw std::invalid_argument(what + ": centre of mass / first moment is not finite");
      for (int j = 0; j < 3; ++j)
        if (!isfinite(rotational(i, j)))
          throw std::invalid_argument(what + ": inertia tensor is not finite");
    }
    const T scale = T(1) + abs(rotational(0, 0)) + abs(rotational(1, 1)) + abs(rotational(2, 2));
    for (int i = 0; i < 3; ++i)
      for (int j = i + 1; j < 3; ++j)
        if (abs(rotational(i, j) - rotational(j, i)) > T(1e-9) * scale)
          throw std::invalid_argument(what + ": inertia tensor is not symmetric");
    if (mass == T(0) && first_moment.squaredNorm() > T(0))
      throw std::invalid_argument(what + ": a massless body cannot have a first moment");
  }

  /// True when some mass distribution has this inertia: mass ≥ 0 and the second moment of mass
  /// about the centre, Σ = ∫ r rᵀ dm = ½ tr(I_c)·1 − I_c, is positive semi-definite (checked on
  /// all its principal minors, up to −tol). Σ ⪰ 0 is equivalent to "I_c ⪰ 0 and its principal
  /// moments satisfy the triangle inequalities". Not enforced by `validate`: identified models are
  /// sometimes slightly infeasible, and the algorithms do not need it.
  bool is_physically_consistent(double tol = 1e-12) const {
    if (!(mass >= T(0))) return false;
    const Matrix3<T> Ic = inertia_about_com();
    const Matrix3<T> S = T(0.5) * Ic.trace() * Matrix3<T>::Identity() - Ic;
    const T t(-tol);
    if (S(0, 0) < t || S(1, 1) < t || S(2, 2) < t) return false;
    if (S(0, 0) * S(1, 1) - S(0, 1) * S(1, 0) < t) return false;
    if (S(1, 1) * S(2, 2) - S(1, 2) * S(2, 1) < t) return false;
    if (S(0, 0) * S(2, 2) - S(0, 2) * S(2, 0) < t) return false;
    return !(S.determinant() < t);
  }
};

}  // namespace conga::dynamics
