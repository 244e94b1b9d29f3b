#pragma once
/// Exact motor exponential and logarithm on raw coefficient arrays, with analytic Jacobians.
///
/// This is the implementation behind `conga/algebra/exp_log.hpp`; it works on plain arrays so that
/// it depends on nothing but `jacobian.hpp`. The derivation of every formula below, the series and
/// their thresholds are in `docs/math/exp_log.md` (the paper's eq. 3, and J_exp and J_log of its
/// eq. 10).
///
/// Layouts (fixed by the project's conventions):
/// - motor     m: {1, e23, e31, e12, e1∞, e2∞, e3∞, e123∞}   (std::array<T, 8>)
/// - bivector  b: {e23, e31, e12, e1∞, e2∞, e3∞}             (std::array<T, 6>)
/// - Jacobians: `Jacobian<T, 8, 6>` = ∂m/∂b and `Jacobian<T, 6, 8>` = ∂b/∂m, rows and columns in
///   the orders above.
///
/// Scalar T: double, float or an automatic-differentiation type such as ceres::Jet. Only
/// sqrt, sin, cos and atan2 are called, found by argument-dependent lookup, and only on arguments
/// away from their singular points (never sqrt(0)), so Jet derivatives are exact everywhere,
/// including at the identity.
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>

#include "conga/algebra/detail/scaled_norm.hpp"
#include "conga/algebra/jacobian.hpp"

namespace conga::detail {

// ---- Taylor series (coefficients are the exactly rounded doubles of the stated formulas) --------

// clang-format off
/// cos θ = Σ_k (−1)^k z^k / (2k)!, z = θ².
inline constexpr std::array<double, 11> kCosSeries{
    1.0, -0.5, 0.041666666666666664, -0.001388888888888889, 2.48015873015873e-05,
    -2.755731922398589e-07, 2.08767569878681e-09, -1.1470745597729725e-11, 4.779477332387385e-14,
    -1.5619206968586225e-16, 4.110317623312165e-19};
/// sinc θ = sin θ / θ = Σ_k (−1)^k z^k / (2k+1)!.
inline constexpr std::array<double, 10> kSincSeries{
    1.0, -0.16666666666666666, 0.008333333333333333, -0.0001984126984126984,
    2.7557319223985893e-06, -2.505210838544172e-08, 1.6059043836821613e-10,
    -7.647163731819816e-13, 2.8114572543455206e-15, -8.22063524662433e-18};
/// c2(θ) = sinc′(θ)/θ = (θ cos θ − sin θ)/θ³ = Σ_j (−1)^(j+1) (2j+2) z^j / (2j+3)!.
inline constexpr std::array<double, 10> kC2Series{
    -0.3333333333333333, 0.03333333333333333, -0.0011904761904761906, 2.2045855379188714e-05,
    -2.505210838544172e-07, 1.9270852604185937e-09, -1.0706029224547743e-11,
    4.498331606952833e-14, -1.4797143443923793e-16, 3.9145882126782523e-19};
/// c3(θ) = c2′(θ)/θ = (3 sin θ − 3θ cos θ − θ² sin θ)/θ⁵ = Σ_j (−1)^j (2j+4)(2j+2) z^j / (2j+5)!.
inline constexpr std::array<double, 10> kC3Series{
    0.06666666666666667, -0.004761904761904762, 0.00013227513227513228,
    -2.0041686708353374e-06, 1.9270852604185938e-08, -1.284723506945729e-10,
    6.297664249733966e-13, -2.367542951027807e-15, 7.046258782820854e-18,
    -1.701994875077501e-20};
// clang-format on
/// The rotor-exponential series are used for θ² < 1 (closed forms above: there they lose at most
/// ~2 ulp to cancellation; the series are truncated below 2⁻⁵⁶ of their value).
inline constexpr double kRotorExpSeriesLimit = 1.0;

// clang-format off
/// atan(√u)/√u = Σ_k (−1)^k u^k / (2k+1), u = n²/s² (quaternion log, tiny rotations).
inline constexpr std::array<double, 5> kAtanSeries{1.0, -0.3333333333333333, 0.2,
                                                   -0.14285714285714285, 0.1111111111111111};
// clang-format on
/// Used for u < 1e-4, i.e. when the vector part n is below 1 % of the scalar part s. Above it the
/// closed form atan2(n, s)/n is exact to an ulp; the series only keeps sqrt away from n = 0.
inline constexpr double kAtanSeriesLimit = 1e-4;

// clang-format off
/// P(θ)/θ³ with P(θ) = θ − sin θ cos θ: Σ_j (−1)^j 4^(j+1) z^j / (2j+3)!.
inline constexpr std::array<double, 11> kLogGSeries{
    0.6666666666666666, -0.13333333333333333, 0.012698412698412698, -0.0007054673721340388,
    2.565335898669232e-05, -6.577784355562133e-07, 1.2529113058213587e-08,
    -1.8425166262078804e-10, 2.1549902060910882e-12, -2.0523716248486557e-14,
    1.622428161935696e-16};
/// Q(θ)/θ⁵ with Q(θ) = 3θ − 3 sin θ cos θ − 2 cos θ sin³θ = 3θ − 2 sin 2θ + ¼ sin 4θ:
/// Σ_j (−1)^j (16^(j+2) − 4^(j+3)) z^j / (2j+5)!.
inline constexpr std::array<double, 13> kLogHSeries{
    1.6, -0.7619047619047619, 0.17777777777777778, -0.026166426166426168, 0.002691629358296025,
    -0.00020522687189353857, 1.2074379954865483e-05, -5.649091326247179e-07,
    2.1520594194108043e-08, -6.80495043960689e-10, 1.8146547485043667e-11,
    -4.1359659783247845e-13, 8.149687021117011e-15};
// clang-format on
/// The log's derivative terms g, h use their series for θ² < ½ (closed forms above, where
/// the cancellation in P and Q costs at most a few ulp).
inline constexpr double kLogDerivativeSeriesLimit = 0.5;

/// Horner evaluation of Σ c[k] z^k.
template <class T, std::size_t N>
[[nodiscard]] inline T horner(const std::array<double, N>& c, const T& z) {
  T p(c[N - 1]);
  for (std::size_t k = N - 1; k-- > 0;) p = p * z + T(c[k]);
  return p;
}

// ---- the rotor exponential E(β) = cos θ + sinc θ β and the functions of its derivatives ---------

/// cos θ, sinc θ, c2 = sinc′(θ)/θ and (when asked) c3 = c2′(θ)/θ, as functions of θ² = |β|².
/// All four are even, entire functions of θ, so they are smooth functions of θ² and of β.
template <class T>
struct RotorExpTerms {
  T cos_theta;
  T sinc_theta;
  T c2;
  T c3;
};

template <class T>
[[nodiscard]] inline RotorExpTerms<T> rotor_exp_terms(const T& theta2, bool with_c3) {
  RotorExpTerms<T> r{T(0), T(0), T(0), T(0)};
  if (theta2 < T(kRotorExpSeriesLimit)) {
    r.cos_theta = horner(kCosSeries, theta2);
    r.sinc_theta = horner(kSincSeries, theta2);
    r.c2 = horner(kC2Series, theta2);
    if (with_c3) r.c3 = horner(kC3Series, theta2);
  } else {
    using std::cos;
    using std::sin;
    using std::sqrt;
    const T theta = sqrt(theta2);
    const T sin_theta = sin(theta);
    r.cos_theta = cos(theta);
    r.sinc_theta = sin_theta / theta;
    r.c2 = (r.cos_theta - r.sinc_theta) / theta2;
    if (with_c3) {
      r.c3 = (T(3) * (r.sinc_theta - r.cos_theta) - theta2 * r.sinc_theta) / (theta2 * theta2);
    }
  }
  return r;
}

// ---- the quaternion logarithm L(s, v) = f v, f = atan2(|v|, s)/|v|, and its derivatives ----

/// For a quaternion with scalar part s ≥ 0 (the chosen hemisphere), vector norm² n2 and norm² r2:
/// f = θ/n, g = (∂f/∂n)/n and h = (∂g/∂n)/n, θ = atan2(n, s). (∂f/∂s = −1/r², ∂g/∂s = 2/r⁴ need
/// no function of their own.) `order` 0 computes f only, 1 also g, 2 also h.
template <class T>
struct QuaternionLogTerms {
  T f;
  T g;
  T h;
};

template <class T>
[[nodiscard]] inline QuaternionLogTerms<T> quaternion_log_terms(const T& s,
                                                                const T& n2,
                                                                const T& r2,
                                                                int order) {
  using std::atan2;
  using std::sqrt;
  QuaternionLogTerms<T> q{T(0), T(0), T(0)};
  T n(0);
  T theta(0);
  bool have_angle = false;
  // n² < κ s² is false for s = 0, so the series (which divides by s) only runs for s > 0.
  if (n2 < T(kAtanSeriesLimit) * s * s) {
    q.f = horner(kAtanSeries, n2 / (s * s)) / s;
  } else {
    n = sqrt(n2);  // n > 0 here: r2 > 0 and n2 ≥ κ s²
    theta = atan2(n, s);
    q.f = theta / n;
    have_angle = true;
  }
  if (order < 1) return q;
  const T theta2 = q.f * q.f * n2;
  if (theta2 < T(kLogDerivativeSeriesLimit)) {
    const T f3 = q.f * q.f * q.f;
    q.g = -horner(kLogGSeries, theta2) * f3;
    if (order >= 2) q.h = horner(kLogHSeries, theta2) * f3 * q.f * q.f;
  } else {
    if (!have_angle) {  // only reachable for non-finite input; keeps the branch self-contained
      n = sqrt(n2);
      theta = atan2(n, s);
    }
    const T sin_cos = s * n / r2;  // sin θ cos θ
    const T n3 = n2 * n;
    q.g = (sin_cos - theta) / n3;
    if (order >= 2) {
      q.h = (T(3) * theta - T(3) * sin_cos - T(2) * sin_cos * n2 / r2) / (n3 * n2);
    }
  }
  return q;
}

/// The rotor part of a motor after the hemisphere choice: the logarithm is taken of m if its
/// scalar part is ≥ 0 and of −m otherwise (m and −m are the same rigid motion). At scalar part 0
/// exactly (rotation by π) m itself is used: the choice is arbitrary there but deterministic.
template <class T>
struct HemisphereMotor {
  std::array<T, 8> m;
  bool negated;
};

template <class T>
[[nodiscard]] inline HemisphereMotor<T> choose_hemisphere(const std::array<T, 8>& m) {
  HemisphereMotor<T> h{m, false};
  if (m[0] < T(0)) {
    for (auto& c : h.m) c = -c;
    h.negated = true;
  }
  return h;
}

/// What the logarithms work on: the motor, divided by its rotor part's largest coefficient when
/// the squared norm r2 of that part would lose digits (outside kSquaresLow…kSquaresHigh); both logs
/// are invariant under M → λM, so only their Jacobians change, by 1/scale.
template <class T>
struct LogInput {
  std::array<T, 8> m;
  T r2;
  T scale;
  bool scaled;
};

/// Throws std::domain_error naming `what` when the rotor part is exactly zero (no motor, no
/// logarithm at any scale).
template <class T>
[[nodiscard]] inline LogInput<T> prepare_log_input(const std::array<T, 8>& motor,
                                                   const char* what) {
  const T r2 =
      motor[0] * motor[0] + motor[1] * motor[1] + motor[2] * motor[2] + motor[3] * motor[3];
  if (squares_in_range(r2)) return {motor, r2, T(1), false};
  const T scale = max_abs(motor.data(), 4);
  if (scale == T(0)) {
    throw std::domain_error(std::string(what) +
                            ": the motor's rotor part {1, e23, e31, e12} is zero, so it is not a "
                            "motor and has no logarithm");
  }
  LogInput<T> in{motor, T(0), scale, true};
  for (T& c : in.m) c = c / scale;
  in.r2 = in.m[0] * in.m[0] + in.m[1] * in.m[1] + in.m[2] * in.m[2] + in.m[3] * in.m[3];
  return in;
}

// ---- screw chart -----------------------------------------------------------------------------

/// Above this |β|² (float: 1e30), θ² and the products of c2, c3 with β (c2 ~ 1/θ², p β ~ θ²) would
/// overflow before they cancel (|β| = 1e300 gave a non-finite motor): the exponentials then use the
/// unit axis u = β/θ, with θ taken by detail::scaled_norm.
template <class T>
inline constexpr double kLargeTheta2 = std::is_same_v<T, float> ? 1e30 : 1e200;

/// exp_screw for |β|² > kLargeTheta2 (or NaN): the same formulas with β = θu, c2 θ² = C − S and
/// c3 θ³ = 3(S − C)/θ − sin θ (S = sin θ/θ, C = cos θ), every term of the size of the result.
template <class T>
[[nodiscard]] inline std::array<T, 8> exp_screw_large(const std::array<T, 6>& b,
                                                      Jacobian<T, 8, 6>* J_m_b) {
  using std::cos;
  using std::sin;
  const T theta = scaled_norm(b.data(), 3);
  const T u[3] = {b[0] / theta, b[1] / theta, b[2] / theta};
  const T t[3] = {b[3], b[4], b[5]};
  const T a = u[0] * t[0] + u[1] * t[1] + u[2] * t[2];
  const T sin_theta = sin(theta);
  const T C = cos(theta);
  const T S = sin_theta / theta;
  std::array<T, 8> m;
  m[0] = C;
  for (int i = 0; i < 3; ++i) {
    m[1 + i] = sin_theta * u[i];
    m[4 + i] = S * t[i] + (C - S) * a * u[i];
  }
  m[7] = sin_theta * a;
  if (J_m_b) {
    Jacobian<T, 8, 6>& J = *J_m_b;
    const T c2_theta = (C - S) / theta;                      // c2 θ
    const T c3_theta3 = T(3) * (S - C) / theta - sin_theta;  // c3 θ³
    for (int j = 0; j < 3; ++j) {
      J(0, j) = -sin_theta * u[j];
      J(0, 3 + j) = T(0);
      J(7, j) = (C - S) * a * u[j] + S * t[j];
      J(7, 3 + j) = sin_theta * u[j];
    }
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        const T rotor_ij = (i == j ? S : T(0)) + (C - S) * u[i] * u[j];
        J(1 + i, j) = rotor_ij;
        J(1 + i, 3 + j) = T(0);
        J(4 + i, j) = c2_theta * (u[j] * t[i] + t[j] * u[i] + (i == j ? a : T(0))) +
                      c3_theta3 * a * u[i] * u[j];
        J(4 + i, 3 + j) = rotor_ij;
      }
    }
  }
  return m;
}

/// Screw exponential M = exp(B), B = β + ε β′ (β the e23,e31,e12 part, β′ = −t with t the e∞
/// coefficients, ε = e123∞): M = E(β) + ε DE(β)[β′]. Defined and smooth for every finite B.
template <class T>
[[nodiscard]] inline std::array<T, 8> exp_screw(const std::array<T, 6>& b,
                                                Jacobian<T, 8, 6>* J_m_b = nullptr) {
  const T beta[3] = {b[0], b[1], b[2]};
  const T t[3] = {b[3], b[4], b[5]};
  const T theta2 = beta[0] * beta[0] + beta[1] * beta[1] + beta[2] * beta[2];
  if (!(theta2 <= T(kLargeTheta2<T>))) return exp_screw_large(b, J_m_b);
  const T p = beta[0] * t[0] + beta[1] * t[1] + beta[2] * t[2];  // ⟨β, t⟩ = −⟨β, β′⟩
  const RotorExpTerms<T> k = rotor_exp_terms(theta2, J_m_b != nullptr);

  std::array<T, 8> m;
  m[0] = k.cos_theta;
  for (int i = 0; i < 3; ++i) {
    m[1 + i] = k.sinc_theta * beta[i];
    m[4 + i] = k.sinc_theta * t[i] + k.c2 * p * beta[i];
  }
  m[7] = k.sinc_theta * p;

  if (J_m_b) {
    Jacobian<T, 8, 6>& J = *J_m_b;
    for (int j = 0; j < 3; ++j) {
      J(0, j) = -k.sinc_theta * beta[j];
      J(0, 3 + j) = T(0);
      J(7, j) = k.c2 * p * beta[j] + k.sinc_theta * t[j];
      J(7, 3 + j) = k.sinc_theta * beta[j];
    }
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        const T rotor_ij = (i == j ? k.sinc_theta : T(0)) + k.c2 * beta[i] * beta[j];
        J(1 + i, j) = rotor_ij;
        J(1 + i, 3 + j) = T(0);
        J(4 + i, j) = k.c2 * (beta[j] * t[i] + t[j] * beta[i] + (i == j ? p : T(0))) +
                      k.c3 * p * beta[i] * beta[j];
        J(4 + i, 3 + j) = rotor_ij;
      }
    }
  }
  return m;
}

/// Screw logarithm B = log(M): the dual extension of the quaternion log, β = L(a), β′ = DL(a)[b]
/// for M = a + ε b, taken in the hemisphere of choose_hemisphere. It is defined on all 8
/// coefficients (off the unit-motor manifold too) and is invariant under M → λ(1 + εμ)M, so it
/// normalises implicitly and J_b_m annihilates M and εM. The rotation part satisfies |β| ≤ π/2
/// (half the rotation angle); exp(log M) = ±M. Throws std::domain_error for a zero rotor part.
template <class T>
[[nodiscard]] inline std::array<T, 6> log_screw(const std::array<T, 8>& motor,
                                                Jacobian<T, 6, 8>* J_b_m = nullptr) {
  const LogInput<T> in = prepare_log_input(motor, "conga::log");
  const T r2 = in.r2;
  const HemisphereMotor<T> hm = choose_hemisphere(in.m);
  const std::array<T, 8>& m = hm.m;
  const T s = m[0];
  const T v[3] = {m[1], m[2], m[3]};
  const T me[3] = {m[4], m[5], m[6]};  // e∞ coefficients; the dual quaternion's w = −me
  const T m7 = m[7];
  const T n2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
  const QuaternionLogTerms<T> k = quaternion_log_terms(s, n2, r2, J_b_m ? 2 : 1);
  const T q = v[0] * me[0] + v[1] * me[1] + v[2] * me[2];  // ⟨v, me⟩

  std::array<T, 6> b;
  for (int i = 0; i < 3; ++i) {
    b[i] = k.f * v[i];
    b[3 + i] = v[i] * m7 / r2 + k.f * me[i] + k.g * q * v[i];
  }

  if (J_b_m) {
    Jacobian<T, 6, 8>& J = *J_b_m;
    const T inv_r2 = T(1) / r2;
    const T inv_r4 = inv_r2 * inv_r2;
    for (int i = 0; i < 3; ++i) {
      J(i, 0) = -v[i] * inv_r2;
      J(i, 7) = T(0);
      J(3 + i, 0) = T(2) * v[i] * (q - s * m7) * inv_r4 - me[i] * inv_r2;
      J(3 + i, 7) = v[i] * inv_r2;
      for (int j = 0; j < 3; ++j) {
        const T delta = i == j ? T(1) : T(0);
        const T rotor_ij = k.f * delta + k.g * v[i] * v[j];
        J(i, 1 + j) = rotor_ij;
        J(i, 4 + j) = T(0);
        J(3 + i, 1 + j) = m7 * (delta * inv_r2 - T(2) * v[i] * v[j] * inv_r4) +
                          k.g * (me[i] * v[j] + v[i] * me[j] + q * delta) + k.h * q * v[i] * v[j];
        J(3 + i, 4 + j) = rotor_ij;
      }
    }
    if (hm.negated) {
      for (auto& c : J.data) c = -c;  // b(m) = b_chosen(−m)
    }
    if (in.scaled) {
      for (auto& c : J.data) c = c / in.scale;  // b(m) = b(m / scale)
    }
  }
  return b;
}

// ---- decoupled chart -------------------------------------------------------------------------

/// Decoupled exponential M = exp(B_t) exp(B_r) = (1 + τ·e∞) E(β), b = {β, τ} with τ the e∞
/// coefficients of B_t (translation t = −2τ) and β those of B_r (rotation by 2|β| about −β/|β|).
template <class T>
[[nodiscard]] inline std::array<T, 8> exp_decoupled(const std::array<T, 6>& b,
                                                    Jacobian<T, 8, 6>* J_m_b = nullptr) {
  const T beta[3] = {b[0], b[1], b[2]};
  const T tau[3] = {b[3], b[4], b[5]};
  const T theta2 = beta[0] * beta[0] + beta[1] * beta[1] + beta[2] * beta[2];
  // Above kLargeTheta2 (or NaN) the rotor's terms are formed from the unit axis u = β/θ; in
  // that case c2 β_i β_j is written (C − S) u_i u_j and sinc θ β = sin θ u.
  const bool large = !(theta2 <= T(kLargeTheta2<T>));
  RotorExpTerms<T> k{T(0), T(0), T(0), T(0)};
  T u[3] = {T(0), T(0), T(0)};
  T rho[3];
  if (large) {
    using std::cos;
    using std::sin;
    const T theta = scaled_norm(b.data(), 3);
    for (int i = 0; i < 3; ++i) u[i] = beta[i] / theta;
    const T sin_theta = sin(theta);
    k.cos_theta = cos(theta);
    k.sinc_theta = sin_theta / theta;
    for (int i = 0; i < 3; ++i) rho[i] = sin_theta * u[i];
  } else {
    k = rotor_exp_terms(theta2, false);
    for (int i = 0; i < 3; ++i) rho[i] = k.sinc_theta * beta[i];
  }

  std::array<T, 8> m;
  m[0] = k.cos_theta;
  m[1] = rho[0];
  m[2] = rho[1];
  m[3] = rho[2];
  // e∞ part = cos θ τ + ρ × τ, e123∞ part = ⟨τ, ρ⟩ (the translator times the rotor, expanded).
  m[4] = k.cos_theta * tau[0] + rho[1] * tau[2] - rho[2] * tau[1];
  m[5] = k.cos_theta * tau[1] + rho[2] * tau[0] - rho[0] * tau[2];
  m[6] = k.cos_theta * tau[2] + rho[0] * tau[1] - rho[1] * tau[0];
  m[7] = tau[0] * rho[0] + tau[1] * rho[1] + tau[2] * rho[2];

  if (J_m_b) {
    Jacobian<T, 8, 6>& J = *J_m_b;
    T D[3][3];  // ∂ρ/∂β
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        D[i][j] = (i == j ? k.sinc_theta : T(0)) +
                  (large ? (k.cos_theta - k.sinc_theta) * u[i] * u[j] : k.c2 * beta[i] * beta[j]);
    // [τ]× D: row i of the cross-product matrix of τ times D.
    T tauxD[3][3];
    for (int j = 0; j < 3; ++j) {
      tauxD[0][j] = tau[1] * D[2][j] - tau[2] * D[1][j];
      tauxD[1][j] = tau[2] * D[0][j] - tau[0] * D[2][j];
      tauxD[2][j] = tau[0] * D[1][j] - tau[1] * D[0][j];
    }
    const T rho_cross[3][3] = {
        {T(0), -rho[2], rho[1]}, {rho[2], T(0), -rho[0]}, {-rho[1], rho[0], T(0)}};
    for (int j = 0; j < 3; ++j) {
      J(0, j) = large ? -rho[j] : -k.sinc_theta * beta[j];
      J(0, 3 + j) = T(0);
      J(7, j) = tau[0] * D[0][j] + tau[1] * D[1][j] + tau[2] * D[2][j];
      J(7, 3 + j) = rho[j];
    }
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        J(1 + i, j) = D[i][j];
        J(1 + i, 3 + j) = T(0);
        J(4 + i, j) = (large ? -tau[i] * rho[j] : -k.sinc_theta * tau[i] * beta[j]) - tauxD[i][j];
        J(4 + i, 3 + j) = (i == j ? k.cos_theta : T(0)) + rho_cross[i][j];
      }
    }
  }
  return m;
}

/// Decoupled logarithm: β = L(a) as in the screw chart (same hemisphere), τ = the vector part of
/// b ã/|a|², read as e∞ coefficients: τ = (s m_e + m7 v + m_e × v)/|a|². Invariant under
/// M → λ(1 + εμ)M like the screw log; exp_decoupled(log_decoupled(M)) = ±M.
template <class T>
[[nodiscard]] inline std::array<T, 6> log_decoupled(const std::array<T, 8>& motor,
                                                    Jacobian<T, 6, 8>* J_b_m = nullptr) {
  const LogInput<T> in = prepare_log_input(motor, "conga::log_decoupled");
  const T r2 = in.r2;
  const HemisphereMotor<T> hm = choose_hemisphere(in.m);
  const std::array<T, 8>& m = hm.m;
  const T s = m[0];
  const T v[3] = {m[1], m[2], m[3]};
  const T me[3] = {m[4], m[5], m[6]};
  const T m7 = m[7];
  const T n2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
  const QuaternionLogTerms<T> k = quaternion_log_terms(s, n2, r2, J_b_m ? 1 : 0);
  const T inv_r2 = T(1) / r2;

  std::array<T, 6> b;
  b[0] = k.f * v[0];
  b[1] = k.f * v[1];
  b[2] = k.f * v[2];
  b[3] = (s * me[0] + m7 * v[0] + me[1] * v[2] - me[2] * v[1]) * inv_r2;
  b[4] = (s * me[1] + m7 * v[1] + me[2] * v[0] - me[0] * v[2]) * inv_r2;
  b[5] = (s * me[2] + m7 * v[2] + me[0] * v[1] - me[1] * v[0]) * inv_r2;

  if (J_b_m) {
    Jacobian<T, 6, 8>& J = *J_b_m;
    const T tau[3] = {b[3], b[4], b[5]};
    const T me_cross[3][3] = {{T(0), -me[2], me[1]}, {me[2], T(0), -me[0]}, {-me[1], me[0], T(0)}};
    const T v_cross[3][3] = {{T(0), -v[2], v[1]}, {v[2], T(0), -v[0]}, {-v[1], v[0], T(0)}};
    for (int i = 0; i < 3; ++i) {
      J(i, 0) = -v[i] * inv_r2;
      J(i, 7) = T(0);
      J(3 + i, 0) = (me[i] - T(2) * s * tau[i]) * inv_r2;
      J(3 + i, 7) = v[i] * inv_r2;
      for (int j = 0; j < 3; ++j) {
        const T delta = i == j ? T(1) : T(0);
        J(i, 1 + j) = k.f * delta + k.g * v[i] * v[j];
        J(i, 4 + j) = T(0);
        J(3 + i, 1 + j) = (m7 * delta + me_cross[i][j] - T(2) * tau[i] * v[j]) * inv_r2;
        J(3 + i, 4 + j) = (s * delta - v_cross[i][j]) * inv_r2;
      }
    }
    if (hm.negated) {
      for (auto& c : J.data) c = -c;
    }
    if (in.scaled) {
      for (auto& c : J.data) c = c / in.scale;  // b(m) = b(m / scale)
    }
  }
  return b;
}

// ---- powers: exp(α log M), the CDTS's M_{r/2} = motor_power(M_r, ½) (paper eq. 8, 10) ----------

/// α J_exp J_log (8×8) for the Jacobians of either chart, using their zero blocks: the rotor rows
/// 0–3 of J_exp do not depend on the e∞ columns 3–5, and the rotation rows 0–2 of J_log do not
/// depend on the dual columns 4–7. So the product's block (rows 0–3, columns 4–7) is zero and
/// 192 of the 384 multiply-adds are skipped.
template <class T>
[[nodiscard]] inline Jacobian<T, 8, 8> chain_exp_log_jacobians(const Jacobian<T, 8, 6>& E,
                                                               const Jacobian<T, 6, 8>& L,
                                                               const T& alpha) {
  Jacobian<T, 8, 8> out;  // zero-initialised
  for (int r = 0; r < 8; ++r) {
    const int k_end = r < 4 ? 3 : 6;
    for (int k = 0; k < k_end; ++k) {
      const T a = alpha * E(r, k);
      const int c_end = k < 3 ? 4 : 8;
      for (int c = 0; c < c_end; ++c) out(r, c) += a * L(k, c);
    }
  }
  return out;
}

/// exp_screw(α log_screw(M)) and, if asked, its 8×8 Jacobian α J_exp(α B) J_log(M).
template <class T>
[[nodiscard]] inline std::array<T, 8> power_screw(const std::array<T, 8>& m,
                                                  const T& alpha,
                                                  Jacobian<T, 8, 8>* J_out_m = nullptr) {
  Jacobian<T, 6, 8> J_b_m;
  std::array<T, 6> b = log_screw(m, J_out_m ? &J_b_m : nullptr);
  for (auto& c : b) c = alpha * c;
  if (!J_out_m) return exp_screw(b);
  Jacobian<T, 8, 6> J_out_b;
  const std::array<T, 8> out = exp_screw(b, &J_out_b);
  *J_out_m = chain_exp_log_jacobians(J_out_b, J_b_m, alpha);
  return out;
}

/// exp_decoupled(α log_decoupled(M)): rotation by α times the angle, translation α t.
template <class T>
[[nodiscard]] inline std::array<T, 8> power_decoupled(const std::array<T, 8>& m,
                                                      const T& alpha,
                                                      Jacobian<T, 8, 8>* J_out_m = nullptr) {
  Jacobian<T, 6, 8> J_b_m;
  std::array<T, 6> b = log_decoupled(m, J_out_m ? &J_b_m : nullptr);
  for (auto& c : b) c = alpha * c;
  if (!J_out_m) return exp_decoupled(b);
  Jacobian<T, 8, 6> J_out_b;
  const std::array<T, 8> out = exp_decoupled(b, &J_out_b);
  *J_out_m = chain_exp_log_jacobians(J_out_b, J_b_m, alpha);
  return out;
}

}  // namespace conga::detail
