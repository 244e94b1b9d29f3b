#pragma once
/// Lines L = X1 ∧ X2 ∧ e∞ (outer-product form). For L = X ∧ d ∧ e∞ with X at p and Euclidean
/// direction d, the e0 i∞ coefficients are d and the e_jk∞ coefficients are the moment p × d.
#include <array>
#include <cmath>

#include "conga/algebra/detail/scaled_norm.hpp"
#include "conga/algebra/point.hpp"
#include "conga/algebra/products.hpp"

namespace conga {

template <class T>
[[nodiscard]] constexpr Line<T> line(const Point<T>& a, const Point<T>& b) {
  return a ^ b ^ infinity<T>();
}
/// The line through p with direction d (d need not be unit; its length is the line's weight).
template <class T>
[[nodiscard]] constexpr Line<T> line(const std::array<T, 3>& p, const std::array<T, 3>& d) {
  return point(p) ^ vector(d[0], d[1], d[2]) ^ infinity<T>();
}

/// Unit direction of a line.
template <class T>
[[nodiscard]] std::array<T, 3> direction(const Line<T>& L) {
  using std::sqrt;
  const T d0 = L.template get<blade::e01inf>(), d1 = L.template get<blade::e02inf>(),
          d2 = L.template get<blade::e03inf>();
  const T n = detail::length3(d0, d1, d2);
  return {d0 / n, d1 / n, d2 / n};
}

/// The point of the line closest to the origin, d × m / |d|² with m = p × d.
template <class T>
[[nodiscard]] constexpr std::array<T, 3> closest_point_to_origin(const Line<T>& L) {
  const T d0 = L.template get<blade::e01inf>(), d1 = L.template get<blade::e02inf>(),
          d2 = L.template get<blade::e03inf>();
  const T m0 = L.template get<blade::e23inf>(), m1 = L.template get<blade::e31inf>(),
          m2 = L.template get<blade::e12inf>();
  const T n2 = d0 * d0 + d1 * d1 + d2 * d2;
  return {(d1 * m2 - d2 * m1) / n2, (d2 * m0 - d0 * m2) / n2, (d0 * m1 - d1 * m0) / n2};
}

}  // namespace conga
