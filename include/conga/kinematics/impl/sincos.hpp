#pragma once
/// sin and cos of one angle together, for the joint loop of the forward kinematics.
///
/// For double and float this is our own kernel: Cody–Waite reduction by π/2 with a three-part
/// constant (the first two parts have 33 significant bits, so k·part is exact for |k| < 2^20),
/// then the Taylor series of sin to r^15 and cos to r^16 on |r| ≤ π/4, whose truncation errors
/// (≤ 7e-17 and ≤ 3e-18 relative) are below half an ulp. Measured against std::sin/std::cos in
/// tests/kinematics/sincos_test.cpp (≤ 2 ulp). It avoids a library call per joint — glibc's
/// sincos is about half of a 7-joint forward kinematics otherwise.
///
/// |x| > 2^19 and non-finite x go to std::sin/std::cos (so NaN and ±∞ give NaN, as there).
/// Other scalar types (ceres::Jet…) use their own sin and cos, found by argument-dependent lookup.
#include <cmath>
#include <type_traits>

namespace conga::kinematics_detail {

/// The kernel for |x| ≤ 2^19 (callers check `sincos_in_range` first), written without branches
/// so that a loop over several angles vectorises.
inline void sincos_reduced(double x, double& s, double& c) {
  constexpr double two_over_pi = 0.6366197723675814;
  constexpr double pio2_1 = 1.5707963267341256;      // π/2, first 33 bits
  constexpr double pio2_2 = 6.077100506303966e-11;   // next 33 bits
  constexpr double pio2_3 = 2.0222662487959506e-21;  // the rest
  constexpr double round = 6755399441055744.0;       // 1.5·2^52: round to nearest integer
  const double k = (x * two_over_pi + round) - round;
  const double r = ((x - k * pio2_1) - k * pio2_2) - k * pio2_3;
  const double r2 = r * r;
  // Taylor coefficients 1/n! with alternating signs, Horner in r².
  const double sin_r =
      r + r * r2 *
              (-1.0 / 6 +
               r2 * (1.0 / 120 +
                     r2 * (-1.0 / 5040 +
                           r2 * (1.0 / 362880 +
                                 r2 * (-1.0 / 39916800 +
                                       r2 * (1.0 / 6227020800 + r2 * (-1.0 / 1307674368000)))))));
  const double cos_r =
      1.0 +
      r2 * (-0.5 +
            r2 * (1.0 / 24 +
                  r2 * (-1.0 / 720 +
                        r2 * (1.0 / 40320 +
                              r2 * (-1.0 / 3628800 + r2 * (1.0 / 479001600 +
                                                           r2 * (-1.0 / 87178291200 +
                                                                 r2 * (1.0 / 20922789888000))))))));
  // Quadrant j = k mod 4 in {−2, −1, 0, 1, 2} (k − 4·round(k/4)), without an int cast:
  // j = 0: (s, c); ±1: (±c, ∓s); ±2: (−s, −c).
  const double j = k - 4.0 * ((k * 0.25 + round) - round);
  const bool odd = j == 1.0 || j == -1.0;
  const double sign_s = (j == 0.0 || j == 1.0) ? 1.0 : -1.0;
  const double sign_c = (j == 0.0 || j == -1.0) ? 1.0 : -1.0;
  s = sign_s * (odd ? cos_r : sin_r);
  c = sign_c * (odd ? sin_r : cos_r);
}

/// Whether `sincos_reduced` applies (false for |x| > 2^19 and for NaN/±∞).
inline bool sincos_in_range(double x) {
  return std::abs(x) <= 524288.0;
}

/// sin(x) and cos(x).
template <class T>
inline void sincos(const T& x, T& s, T& c) {
  if constexpr (std::is_same_v<T, double> || std::is_same_v<T, float>) {
    const double xd = static_cast<double>(x);
    double sd, cd;
    if (sincos_in_range(xd)) {
      sincos_reduced(xd, sd, cd);
    } else {
      sd = std::sin(xd);
      cd = std::cos(xd);
    }
    s = static_cast<T>(sd);
    c = static_cast<T>(cd);
  } else {
    using std::cos;
    using std::sin;
    s = sin(x);
    c = cos(x);
  }
}

/// s[i], c[i] = sin, cos of (scale · q(i)) for i < n: one pass of the kernel over all angles
/// (vectorisable), then the rare out-of-range angles redone by the library.
template <class T, class Q>
inline void sincos_all(const Q& q, int n, T scale, T* s, T* c) {
  if constexpr (std::is_same_v<T, double>) {
    for (int i = 0; i < n; ++i) sincos_reduced(scale * q(i), s[i], c[i]);
    for (int i = 0; i < n; ++i)
      if (!sincos_in_range(scale * q(i))) {
        s[i] = std::sin(scale * q(i));
        c[i] = std::cos(scale * q(i));
      }
  } else {
    for (int i = 0; i < n; ++i) sincos(T(scale * q(i)), s[i], c[i]);
  }
}

}  // namespace conga::kinematics_detail
