#pragma once
/// Mass properties of one rigid link: data only, the dynamics module interprets them.
#include <stdexcept>
#include <string>
#include <type_traits>

#include <Eigen/Core>

#include "conga/common/detail/scalar.hpp"
#include "conga/kinematics/motor_parts.hpp"

namespace conga {

/// Mass, centre of mass and inertia tensor of one link, all expressed in the link's own frame
/// (for a moving link: the frame of the joint that moves it, i.e. the URDF child-link frame).
/// Invariants (checked by `validate`): mass ≥ 0 and finite; com finite; `inertia` symmetric,
/// positive semi-definite, taken about the centre of mass with axes parallel to the link frame
/// (the URDF `<inertial>` convention with rpy = 0). Units: kg, m, kg·m².
template <class T>
struct LinkInertial {
  T mass = T(0);
  Eigen::Matrix<T, 3, 1> com = Eigen::Matrix<T, 3, 1>::Zero();
  Eigen::Matrix<T, 3, 3> inertia = Eigen::Matrix<T, 3, 3>::Zero();

  template <class U>
  [[nodiscard]] LinkInertial<U> cast() const {
    LinkInertial<U> out;
    out.mass = U(mass);
    out.com = com.template cast<U>();
    out.inertia = inertia.template cast<U>();
    return out;
  }
};

namespace detail {

/// A 3×3 (kRows = kCols = 3) or 3×1 argument of `combine`: compile-time sizes are checked at
/// compile time, run-time sizes before any coefficient is read (conventions §4).
template <int kRows, int kCols, class T, class Derived>
void check_combine_argument(const Eigen::MatrixBase<Derived>& x, const char* name) {
  static_assert(std::is_same_v<typename Derived::Scalar, T>,
                "conga::combine: the pose's scalar type differs from the inertials' (cast one)");
  static_assert(Derived::RowsAtCompileTime == Eigen::Dynamic || Derived::RowsAtCompileTime == kRows,
                "conga::combine: R_ab must be 3x3 and p_ab 3x1");
  static_assert(Derived::ColsAtCompileTime == Eigen::Dynamic || Derived::ColsAtCompileTime == kCols,
                "conga::combine: R_ab must be 3x3 and p_ab 3x1");
  if (x.rows() != kRows || x.cols() != kCols)
    throw std::invalid_argument(std::string("conga::combine: ") + name + " is " +
                                std::to_string(x.rows()) + "x" + std::to_string(x.cols()) +
                                ", expected " + std::to_string(kRows) + "x" +
                                std::to_string(kCols));
}

}  // namespace detail

/// The inertial of two rigidly joined bodies, in the frame of `a`. `b` is given in its own frame,
/// whose pose in a's frame is (rotation R_ab, translation p_ab). Parallel-axis theorem:
/// I = I_a + m_a [c_a − c]ₓᵀ[c_a − c]ₓ + R I_b Rᵀ + m_b [c_b' − c]ₓᵀ[c_b' − c]ₓ about the joint
/// centre of mass c. Two massless bodies give a massless body at the origin.
/// R_ab must be 3×3 and p_ab 3×1: fixed sizes that differ do not compile, run-time sizes that
/// differ throw std::invalid_argument before anything is read.
template <class T, class DerivedR, class DerivedP>
[[nodiscard]] LinkInertial<T> combine(const LinkInertial<T>& a,
                                      const LinkInertial<T>& b,
                                      const Eigen::MatrixBase<DerivedR>& R_ab_in,
                                      const Eigen::MatrixBase<DerivedP>& p_ab_in) {
  using Vec3 = Eigen::Matrix<T, 3, 1>;
  using Mat3 = Eigen::Matrix<T, 3, 3>;
  detail::check_combine_argument<3, 3, T>(R_ab_in, "R_ab");
  detail::check_combine_argument<3, 1, T>(p_ab_in, "p_ab");
  const Mat3 R = R_ab_in;
  const Vec3 p = p_ab_in;
  const T mass = a.mass + b.mass;
  LinkInertial<T> out;
  out.mass = mass;
  if (!(detail::value_of(mass) > 0.0)) return out;
  // Written coefficient by coefficient: as Eigen expressions (a sum of four 3×3 products and
  // outer products) this one function cost about 0.5 s of g++ in every unit that builds a chain.
  Vec3 cb, c;
  for (int i = 0; i < 3; ++i)
    cb[i] = R(i, 0) * b.com[0] + R(i, 1) * b.com[1] + R(i, 2) * b.com[2] + p[i];
  for (int i = 0; i < 3; ++i) c[i] = (a.mass * a.com[i] + b.mass * cb[i]) / mass;
  Mat3 RI;  // R I_b
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      RI(i, j) = R(i, 0) * b.inertia(0, j) + R(i, 1) * b.inertia(1, j) + R(i, 2) * b.inertia(2, j);
  // Inertia of a point mass m at offset d about the origin: m (|d|² 1 − d dᵀ).
  const Vec3 da = a.com - c, db = cb - c;
  const T da2 = da[0] * da[0] + da[1] * da[1] + da[2] * da[2];
  const T db2 = db[0] * db[0] + db[1] * db[1] + db[2] * db[2];
  out.com = c;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const T delta = i == j ? T(1) : T(0);
      const T rotated = RI(i, 0) * R(j, 0) + RI(i, 1) * R(j, 1) + RI(i, 2) * R(j, 2);
      out.inertia(i, j) = a.inertia(i, j) + a.mass * (delta * da2 - da[i] * da[j]) + rotated +
                          b.mass * (delta * db2 - db[i] * db[j]);
    }
  return out;
}

/// The same, with the pose of b's frame in a's frame given as a unit motor.
template <class T>
[[nodiscard]] LinkInertial<T> combine(const LinkInertial<T>& a,
                                      const LinkInertial<T>& b,
                                      const Motor<T>& a_from_b) {
  return combine(a, b, detail::rotation_of(a_from_b), detail::translation_of(a_from_b));
}

}  // namespace conga
