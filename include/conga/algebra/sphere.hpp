#pragma once
/// Spheres S = X1 ∧ X2 ∧ X3 ∧ X4 (outer-product form) and dual spheres σ = c + ½(|c|² − r²)e∞ + e0.
#include <array>
#include <cmath>

#include "conga/algebra/operations.hpp"
#include "conga/algebra/point.hpp"

namespace conga {

template <class T>
[[nodiscard]] constexpr Sphere<T> sphere(const Point<T>& a,
                                         const Point<T>& b,
                                         const Point<T>& c,
                                         const Point<T>& d) {
  return a ^ b ^ c ^ d;
}

template <class T>
[[nodiscard]] constexpr DualSphere<T> dual_sphere(const std::array<T, 3>& center, const T& radius) {
  DualSphere<T> s = point(center);
  s[4] -= T(0.5) * radius * radius;
  return s;
}

/// The sphere of given centre and radius in outer-product form (dual(S) ∝ σ, positive factor).
template <class T>
[[nodiscard]] constexpr Sphere<T> sphere(const std::array<T, 3>& center, const T& radius) {
  return undual(dual_sphere(center, radius));
}

/// Centre and radius of a sphere in outer-product form. An imaginary sphere (r² < 0) gives
/// radius −sqrt(−r²) (negative, so it cannot pass for a real one).
template <class T>
struct SphereParameters {
  std::array<T, 3> center;
  T radius;
};
template <class T>
[[nodiscard]] SphereParameters<T> sphere_parameters(const Sphere<T>& S) {
  using std::sqrt;
  const DualSphere<T> sigma = normalized_point(DualSphere<T>(dual(S)));
  const T r2 = scalar_product(sigma, sigma);
  return {position(sigma), r2 >= T(0) ? sqrt(r2) : -sqrt(-r2)};
}

}  // namespace conga
