#pragma once
/// The largest magnitude of a few coefficients, and a Euclidean norm taken after dividing by it
/// (as std::hypot does), so that squaring neither overflows at 1e160 nor underflows at 1e-200.
/// Generic in the scalar (double, float, ceres::Jet: abs, sqrt and comparisons by ADL).
#include <cmath>
#include <cstddef>
#include <type_traits>

namespace conga::detail {

/// A sum of squares inside [kSquaresLow<T>, kSquaresHigh<T>] has lost nothing to under- or
/// overflow of its terms that matters (float: ≈ √ of its range's ends; double, Jet: 1e∓150).
/// Inside, the algebra squares directly (results stay bit for bit what they were); outside, it
/// scales first.
template <class T>
inline constexpr double kSquaresLow = std::is_same_v<T, float> ? 1e-18 : 1e-150;
template <class T>
inline constexpr double kSquaresHigh = std::is_same_v<T, float> ? 1e18 : 1e150;

/// True when the sum of squares s can be used as it is (see kSquaresLow).
template <class T>
[[nodiscard]] inline bool squares_in_range(const T& s) {
  return s >= T(kSquaresLow<T>) && s <= T(kSquaresHigh<T>);
}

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

/// |(a, b, c)|: squared directly inside the safe range, else scaled_norm.
template <class T>
[[nodiscard]] inline T length3(const T& a, const T& b, const T& c) {
  using std::sqrt;
  const T s = a * a + b * b + c * c;
  if (squares_in_range(s)) return sqrt(s);
  const T v[3] = {a, b, c};
  return scaled_norm(v, 3);
}

}  // namespace conga::detail
