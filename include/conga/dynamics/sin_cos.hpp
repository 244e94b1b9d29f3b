#pragma once
/// sin and cos of a joint angle, together.
///
/// Every dynamics algorithm starts with one sin/cos pair per revolute joint, and with the C
/// library's sincos that is about half of the joint transforms' cost. For double we evaluate both
/// at once: Cody–Waite reduction by π/2 (three-part constant, exact products for |x| < 2²⁰·π/2)
/// with the reduced argument carried as r + r_tail, and Taylor polynomials on |r| ≤ π/4 (degree
/// 17 for sin, 18 for cos: truncation < 1e-19, far below one ulp), combined by quadrant. Accuracy:
/// within 2 ulp of the correctly rounded values (sin_cos_test). Arguments beyond 1e5 rad, and all
/// other scalar types (float, ceres::Jet), use std::sin / std::cos.
#include <cmath>

namespace conga::dynamics::detail {

template <class T>
inline void sin_cos(const T& x, T& s, T& c) {
  using std::cos;
  using std::sin;
  s = sin(x);
  c = cos(x);
}

inline void sin_cos(const double& x, double& s, double& c) {
  if (!(std::abs(x) <= 1e5)) {  // also NaN and ±∞
    s = std::sin(x);
    c = std::cos(x);
    return;
  }
  // π/2 = p1 + p2 + p3, p1 and p2 with 33 significant bits, so k·p1 and k·p2 are exact.
  constexpr double two_over_pi = 0.6366197723675814;
  constexpr double p1 = 1.5707963267341256;
  constexpr double p2 = 6.077100506303966e-11;
  constexpr double p3 = 2.0222662487959506e-21;
  // Round to nearest integer without a library call: adding 1.5·2⁵² forces the rounding.
  constexpr double shifter = 6755399441055744.0;
  const double k = (x * two_over_pi + shifter) - shifter;
  // r = x − k π/2 as r + r_tail: x − k·p1 is exact, the rounding of the next subtraction is
  // recovered exactly (Fast2Sum), and the tiny k·p3 joins the tail.
  const double t = x - k * p1;
  const double kp2 = k * p2;
  const double r = t - kp2;
  const double r_tail = ((t - r) - kp2) - k * p3;
  // sin r = r (1 + z·S(z)), cos r = 1 + z·C(z), z = r², with the Taylor coefficients
  // S = (−1/3!, 1/5!, …, 1/17!) and C = (−1/2!, 1/4!, …, −1/18!), evaluated by Horner's rule.
  constexpr double sin_taylor[8] = {
      -1.0 / 6,        1.0 / 120,        -1.0 / 5040,          1.0 / 362880,
      -1.0 / 39916800, 1.0 / 6227020800, -1.0 / 1307674368000, 1.0 / 355687428096000};
  constexpr double cos_taylor[9] = {-1.0 / 2,
                                    1.0 / 24,
                                    -1.0 / 720,
                                    1.0 / 40320,
                                    -1.0 / 3628800,
                                    1.0 / 479001600,
                                    -1.0 / 87178291200,
                                    1.0 / 20922789888000,
                                    -1.0 / 6402373705728000};
  const double z = r * r;
  double ps = sin_taylor[7];
  for (int i = 6; i >= 0; --i) ps = sin_taylor[i] + z * ps;
  double pc = cos_taylor[8];
  for (int i = 7; i >= 0; --i) pc = cos_taylor[i] + z * pc;
  const double sr = r + r * z * ps;
  const double cr = 1.0 + z * pc;
  // sin(r + δ) ≈ sin r + δ cos r, cos(r + δ) ≈ cos r − δ sin r for |δ| ≲ 1e-16.
  const double sin_r = sr + r_tail * cr;
  const double cos_r = cr - r_tail * sr;
  // Quadrant k mod 4 (k is an exact integer here).
  const long long quadrant = static_cast<long long>(k) & 3;
  switch (quadrant) {
    case 0:
      s = sin_r;
      c = cos_r;
      break;
    case 1:
      s = cos_r;
      c = -sin_r;
      break;
    case 2:
      s = -sin_r;
      c = -cos_r;
      break;
    default:
      s = -cos_r;
      c = sin_r;
      break;
  }
}

}  // namespace conga::dynamics::detail
