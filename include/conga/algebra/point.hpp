#pragma once
/// Conformal points and Euclidean vectors.
#include <array>

#include "conga/algebra/types.hpp"

namespace conga {

/// X = x + ½|x|² e∞ + e0.
template <class T>
[[nodiscard]] constexpr Point<T> point(const T& x, const T& y, const T& z) {
  return Point<T>{{x, y, z, T(1), T(0.5) * (x * x + y * y + z * z)}};
}
template <class T>
[[nodiscard]] constexpr Point<T> point(const std::array<T, 3>& p) {
  return point(p[0], p[1], p[2]);
}

/// The Euclidean position of a conformal point of any weight, x / (−X·e∞).
/// A point at infinity (weight 0) gives an infinite result.
template <class T>
[[nodiscard]] constexpr std::array<T, 3> position(const Point<T>& X) {
  const T w = X.template get<blade::e0>();
  return {X.template get<blade::e1>() / w, X.template get<blade::e2>() / w,
          X.template get<blade::e3>() / w};
}

/// Normalises the weight: −X·e∞ = 1.
template <class T>
[[nodiscard]] constexpr Point<T> normalized_point(const Point<T>& X) {
  const T w = X.template get<blade::e0>();
  Point<T> out = X;
  for (auto& x : out.c) x /= w;
  return out;
}

template <class T>
[[nodiscard]] constexpr Vector<T> vector(const T& x, const T& y, const T& z) {
  return Vector<T>{{x, y, z}};
}

}  // namespace conga
