#pragma once
/// Circles C = X1 ∧ X2 ∧ X3 (outer-product form).
///
/// Readers, for a circle of centre c, radius r and carrier plane Π = C ∧ e∞:
///   centre ∝ C e∞ C (a point), r² = −⟨C C̃⟩ / ⟨(e∞⌋C)(e∞⌋C)~⟩, normal from dual(Π).
#include <array>
#include <cmath>

#include "conga/algebra/detail/scaled_norm.hpp"
#include "conga/algebra/plane.hpp"
#include "conga/algebra/point.hpp"

namespace conga {

template <class T>
[[nodiscard]] constexpr Circle<T> circle(const Point<T>& a, const Point<T>& b, const Point<T>& c) {
  return a ^ b ^ c;
}

/// The circle of given centre, unit normal and radius. Oriented so that circle_normal() returns
/// `normal`.
template <class T>
[[nodiscard]] Circle<T> circle(const std::array<T, 3>& center,
                               const std::array<T, 3>& normal,
                               const T& radius) {
  using std::abs;
  using std::sqrt;
  // Two unit vectors u, v spanning the plane with (u, v, n) right-handed.
  const T len = detail::length3(normal[0], normal[1], normal[2]);
  const std::array<T, 3> n{normal[0] / len, normal[1] / len, normal[2] / len};
  std::array<T, 3> helper{T(1), T(0), T(0)};
  if (abs(n[0]) > T(0.9)) helper = {T(0), T(1), T(0)};
  std::array<T, 3> u{helper[1] * n[2] - helper[2] * n[1], helper[2] * n[0] - helper[0] * n[2],
                     helper[0] * n[1] - helper[1] * n[0]};
  const T ul = detail::length3(u[0], u[1], u[2]);
  for (auto& x : u) x /= ul;
  const std::array<T, 3> v{n[1] * u[2] - n[2] * u[1], n[2] * u[0] - n[0] * u[2],
                           n[0] * u[1] - n[1] * u[0]};
  auto at = [&](const T& a, const T& b) {
    return point(center[0] + radius * (a * u[0] + b * v[0]),
                 center[1] + radius * (a * u[1] + b * v[1]),
                 center[2] + radius * (a * u[2] + b * v[2]));
  };
  return at(T(1), T(0)) ^ at(T(0), T(1)) ^ at(T(-1), T(0));
}

template <class T>
[[nodiscard]] std::array<T, 3> circle_center(const Circle<T>& C) {
  const Point<T> c = grade<1>(C * infinity<T>() * C);
  return position(c);
}

/// Radius; an imaginary circle gives −sqrt(−r²).
template <class T>
[[nodiscard]] T circle_radius(const Circle<T>& C) {
  using std::sqrt;
  const PointPair<T> e = left_contraction(infinity<T>(), C);
  const T r2 = -squared_norm(C) / squared_norm(e);
  return r2 >= T(0) ? sqrt(r2) : -sqrt(-r2);
}

/// Unit normal of the circle's plane (orientation follows the circle's).
template <class T>
[[nodiscard]] std::array<T, 3> circle_normal(const Circle<T>& C) {
  return plane_equation(Plane<T>(C ^ infinity<T>())).normal;
}

}  // namespace conga
