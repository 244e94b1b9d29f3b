#pragma once
/// The largest magnitude of a few coefficients, and a Euclidean norm taken after dividing by it
/// (as std::hypot does), so that squaring neither overflows at 1e160 nor underflows at 1e-200.
/// Generic in the scalar (double, float, ceres::Jet: abs, sqrt and comparisons by ADL).
#include <cmath>
#include <cstddef>

namespace conga::detail {

/// max |v[i]| over the first n entries (NaN entries are skipped by the comparison).
template <class T>
[[nodiscard]] inline T max_abs(const T* v, std::size_t n) {
  using std::abs;
  T largest = abs(v[0]);
  for (std::size_t i = 1; i < n; ++i)
    if (abs(v[i]) > largest) largest = abs(v[i]);
  return largest;
}

/// ‖v‖₂ of the first n entries, scaled by their largest magnitude before squaring; 0 for a zero
/// vector. Non-finite entries give a non-finite result.
template <class T>
[[nodiscard]] inline T scaled_norm(const T* v, std::size_t n) {
  using std::sqrt;
  const T scale = max_abs(v, n);
  if (!(scale > T(0))) return scale;  // 0, or NaN
  T sum = T(0);
  for (std::size_t i = 0; i < n; ++i) {
    const T x = v[i] / scale;
    sum += x * x;
  }
  return scale * sqrt(sum);
}

}  // namespace conga::detail
