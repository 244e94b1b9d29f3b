#pragma once
/// Planes Π = X1 ∧ X2 ∧ X3 ∧ e∞ (outer-product form) and their dual n + d e∞ (n·x = d).
#include <array>
#include <cmath>

#include "conga/algebra/detail/scaled_norm.hpp"
#include "conga/algebra/operations.hpp"
#include "conga/algebra/point.hpp"

namespace conga {

template <class T>
[[nodiscard]] constexpr Plane<T> plane(const Point<T>& a, const Point<T>& b, const Point<T>& c) {
  return a ^ b ^ c ^ infinity<T>();
}

/// The plane n·x = d in inner-product form, n + d e∞ (n is used as given).
template <class T>
[[nodiscard]] constexpr DualPlane<T> dual_plane(const std::array<T, 3>& n, const T& d) {
  return DualPlane<T>{{n[0], n[1], n[2], d}};
}

/// The plane n·x = d (n normalised here) in outer-product form; dual(plane(n, d)) ∝ n + d e∞
/// with a positive factor, so normal() and distance() give back n and d.
template <class T>
[[nodiscard]] Plane<T> plane(const std::array<T, 3>& n, const T& d) {
  using std::sqrt;
  const T len = detail::length3(n[0], n[1], n[2]);
  const DualPlane<T> pi = dual_plane(std::array<T, 3>{n[0] / len, n[1] / len, n[2] / len}, d / len);
  return project<masks::plane>(undual(pi));
}

/// Unit normal n and distance d of the plane n·x = d (orientation follows the blade's sign).
template <class T>
struct PlaneEquation {
  std::array<T, 3> normal;
  T distance;
};
template <class T>
[[nodiscard]] PlaneEquation<T> plane_equation(const Plane<T>& P) {
  using std::sqrt;
  const DualPlane<T> pi = project<masks::dual_plane>(dual(P));
  const T n0 = pi[0], n1 = pi[1], n2 = pi[2];
  const T len = detail::length3(n0, n1, n2);
  return {{n0 / len, n1 / len, n2 / len}, pi[3] / len};
}

}  // namespace conga
