// Motor exp and log in both charts: values against an independent dual-quaternion implementation
// and Eigen's AngleAxis, inverse properties, every Jacobian against central finite differences at
// random points and at the singular points, continuity across the series thresholds, float and
// ceres::Jet instantiations.
#include "conga/algebra/exp_log.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "common/jacobian_tester.hpp"
#include "conga/algebra.hpp"
#include "conga/algebra/eigen.hpp"

#if __has_include(<ceres/jet.h>)
#include <ceres/jet.h>
#define CONGA_TEST_HAVE_JET 1
#endif

namespace conga {

// Every member of the public wrappers compiles for each scalar type.
template Motor<float> exp(const MotorBivector<float>&, Jacobian<float, 8, 6>*);
template MotorBivector<float> log(const Motor<float>&, Jacobian<float, 6, 8>*);
template Motor<float> exp_decoupled(const MotorBivector<float>&, Jacobian<float, 8, 6>*);
template MotorBivector<float> log_decoupled(const Motor<float>&, Jacobian<float, 6, 8>*);
template Motor<float> motor_power(const Motor<float>&, const float&, Jacobian<float, 8, 8>*);
template Motor<float> motor_power_decoupled(const Motor<float>&,
                                            const float&,
                                            Jacobian<float, 8, 8>*);
#ifdef CONGA_TEST_HAVE_JET
template Motor<ceres::Jet<double, 3>> exp(const MotorBivector<ceres::Jet<double, 3>>&,
                                          Jacobian<ceres::Jet<double, 3>, 8, 6>*);
template MotorBivector<ceres::Jet<double, 3>> log(const Motor<ceres::Jet<double, 3>>&,
                                                  Jacobian<ceres::Jet<double, 3>, 6, 8>*);
template Motor<ceres::Jet<double, 3>> exp_decoupled(const MotorBivector<ceres::Jet<double, 3>>&,
                                                    Jacobian<ceres::Jet<double, 3>, 8, 6>*);
template MotorBivector<ceres::Jet<double, 3>> log_decoupled(const Motor<ceres::Jet<double, 3>>&,
                                                            Jacobian<ceres::Jet<double, 3>, 6, 8>*);
template Motor<ceres::Jet<double, 3>> motor_power(const Motor<ceres::Jet<double, 3>>&,
                                                  const ceres::Jet<double, 3>&,
                                                  Jacobian<ceres::Jet<double, 3>, 8, 8>*);
#endif

namespace {

constexpr double kPi = 3.14159265358979323846;
using Vec = Eigen::VectorXd;
using Mat = Eigen::MatrixXd;

// ---- small helpers -------------------------------------------------------------------------

template <std::size_t N>
Vec to_vec(const std::array<double, N>& a) {
  Vec v(static_cast<Eigen::Index>(N));
  for (std::size_t i = 0; i < N; ++i) v[static_cast<Eigen::Index>(i)] = a[i];
  return v;
}
template <std::size_t N>
std::array<double, N> to_array(const Vec& v) {
  std::array<double, N> a;
  for (std::size_t i = 0; i < N; ++i) a[i] = v[static_cast<Eigen::Index>(i)];
  return a;
}
template <class MV>
Vec to_vec(const MV& x) {
  return to_vec(x.c);
}
template <int R, int C>
Mat to_mat(const Jacobian<double, R, C>& J) {
  return Mat(to_eigen(J));
}
std::string scientific(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", x);
  return buffer;
}
/// Largest |a_i − b_i| / (1 + |b_i|).
double mixed_error(const Vec& a, const Vec& b) {
  return conga::test::max_mixed_error(Mat(a), Mat(b));
}

/// A bivector for rotation by `angle` about the unit direction of `axis`, with e∞ part t.
MotorBivector<double> bivector(const Eigen::Vector3d& axis,
                               double angle,
                               const Eigen::Vector3d& t) {
  const Eigen::Vector3d beta = -0.5 * angle * axis.normalized();
  return MotorBivector<double>({beta[0], beta[1], beta[2], t[0], t[1], t[2]});
}

// ---- an independent dual-quaternion implementation (Hamilton quaternions from Eigen) ---------
// Motor <-> dual quaternion x = r + ε_dq d: motor = [r.w, −r.x, −r.y, −r.z, −d.x, −d.y, −d.z,
// −d.w].

struct DualQuaternion {
  Eigen::Quaterniond r{1, 0, 0, 0};
  Eigen::Quaterniond d{0, 0, 0, 0};
};
Eigen::Quaterniond add(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return Eigen::Quaterniond(a.coeffs() + b.coeffs());
}
Eigen::Quaterniond scale(const Eigen::Quaterniond& a, double s) {
  return Eigen::Quaterniond(a.coeffs() * s);
}
DualQuaternion operator*(const DualQuaternion& a, const DualQuaternion& b) {
  return {a.r * b.r, add(a.r * b.d, a.d * b.r)};
}
DualQuaternion dq_add(const DualQuaternion& a, const DualQuaternion& b) {
  return {add(a.r, b.r), add(a.d, b.d)};
}
DualQuaternion dq_scale(const DualQuaternion& a, double s) {
  return {scale(a.r, s), scale(a.d, s)};
}

Motor<double> to_motor(const DualQuaternion& x) {
  return Motor<double>(
      {x.r.w(), -x.r.x(), -x.r.y(), -x.r.z(), -x.d.x(), -x.d.y(), -x.d.z(), -x.d.w()});
}
DualQuaternion to_dual_quaternion(const Motor<double>& m) {
  DualQuaternion x;
  x.r = Eigen::Quaterniond(m[0], -m[1], -m[2], -m[3]);
  x.d = Eigen::Quaterniond(-m[7], -m[4], -m[5], -m[6]);
  return x;
}
/// The generator β·(e23, e31, e12) + t·(e1∞, e2∞, e3∞) under the same isomorphism.
DualQuaternion generator(const MotorBivector<double>& B) {
  DualQuaternion x;
  x.r = Eigen::Quaterniond(0, -B[0], -B[1], -B[2]);
  x.d = Eigen::Quaterniond(0, -B[3], -B[4], -B[5]);
  return x;
}
/// exp by its power series after scaling by 2^-8, then 8 squarings.
DualQuaternion dq_exp(const DualQuaternion& xi) {
  const DualQuaternion small = dq_scale(xi, 1.0 / 256.0);
  DualQuaternion sum;  // 1
  DualQuaternion term;
  for (int k = 1; k <= 20; ++k) {
    term = dq_scale(term * small, 1.0 / k);
    sum = dq_add(sum, term);
  }
  for (int i = 0; i < 8; ++i) sum = sum * sum;
  return sum;
}
/// x = r + ε ½ t r: rotate by q, then translate by t.
DualQuaternion dq_from_rotation_translation(const Eigen::Quaterniond& q, const Eigen::Vector3d& t) {
  DualQuaternion x;
  x.r = q;
  x.d = scale(Eigen::Quaterniond(0, t[0], t[1], t[2]) * q, 0.5);
  return x;
}

// ---- random and singular inputs ----------------------------------------------------------------

Eigen::Vector3d random_vector(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return {u(rng), u(rng), u(rng)};
}
Eigen::Vector3d random_axis(std::mt19937& rng) {
  std::normal_distribution<double> g;
  Eigen::Vector3d n(g(rng), g(rng), g(rng));
  return n.normalized();
}
/// A unit motor built without conga's exp: random rotation (angle in (0, max_angle)) and
/// translation, via the dual-quaternion isomorphism.
Motor<double> random_unit_motor(std::mt19937& rng, double max_angle = 2 * kPi) {
  std::uniform_real_distribution<double> angle(0.0, max_angle);
  const Eigen::Quaterniond q(Eigen::AngleAxisd(angle(rng), random_axis(rng)));
  return to_motor(dq_from_rotation_translation(q, random_vector(rng, 2.0)));
}
MotorBivector<double> random_bivector(std::mt19937& rng, double max_angle) {
  std::uniform_real_distribution<double> angle(0.0, max_angle);
  return bivector(random_axis(rng), angle(rng), random_vector(rng, 2.0));
}

struct NamedBivector {
  std::string name;
  MotorBivector<double> B;
};
struct NamedMotor {
  std::string name;
  Motor<double> M;
  double fd_step;  ///< central-difference step that stays in the motor's hemisphere
};

/// Rotation angles of the singular list (rotation angle = 2 |β|).
const std::vector<std::pair<std::string, double>>& singular_angles() {
  static const std::vector<std::pair<std::string, double>> angles = {
      {"angle 0", 0.0},     {"angle 1e-12", 1e-12},        {"angle 1e-8", 1e-8},
      {"angle 1e-5", 1e-5}, {"angle pi-1e-3", kPi - 1e-3}, {"angle pi-1e-6", kPi - 1e-6}};
  return angles;
}

std::vector<NamedBivector> singular_bivectors() {
  const Eigen::Vector3d axis = Eigen::Vector3d(1, -2, 0.5).normalized();
  const Eigen::Vector3d perpendicular = axis.unitOrthogonal();
  std::vector<NamedBivector> out;
  for (const auto& [name, angle] : singular_angles()) {
    out.push_back({name + ", generic t", bivector(axis, angle, {0.3, -0.7, 1.1})});
    out.push_back({name + ", t along axis", bivector(axis, angle, 0.8 * axis)});
    out.push_back({name + ", t across axis", bivector(axis, angle, -1.3 * perpendicular)});
  }
  out.push_back({"zero", bivector(axis, 0.0, {0, 0, 0})});
  out.push_back({"angle pi", bivector(axis, kPi, {0.3, -0.7, 1.1})});
  out.push_back({"angle 2 (series threshold)", bivector(axis, 2.0, {0.3, -0.7, 1.1})});
  out.push_back({"angle 2pi-1e-6", bivector(axis, 2 * kPi - 1e-6, {0.3, -0.7, 1.1})});
  out.push_back({"angle 7", bivector(axis, 7.0, {0.3, -0.7, 1.1})});
  return out;
}

std::vector<NamedMotor> singular_motors() {
  const Eigen::Vector3d axis = Eigen::Vector3d(1, -2, 0.5).normalized();
  const Eigen::Vector3d t(0.3, -0.7, 1.1);
  std::vector<NamedMotor> out;
  for (const auto& [name, angle] : singular_angles()) {
    const Eigen::Quaterniond q(Eigen::AngleAxisd(angle, axis));
    const Motor<double> M = to_motor(dq_from_rotation_translation(q, t));
    const double step = std::min(1e-6, 0.2 * std::abs(M[0]));
    out.push_back({name, M, step});
    out.push_back(
        {name + ", pure rotation", to_motor(dq_from_rotation_translation(q, {0, 0, 0})), step});
  }
  out.push_back({"identity", identity_motor<double>(), 1e-6});
  // Round-off on the scalar part: |a| slightly above or below 1, angle 0 or 2e-8.
  const double up = 1.0 + 2.0 * std::numeric_limits<double>::epsilon();
  const double down = 1.0 - std::numeric_limits<double>::epsilon();
  out.push_back(
      {"scalar 1+4e-16, no rotation", Motor<double>({up, 0, 0, 0, 0.2, -0.1, 0.4, 0}), 1e-6});
  out.push_back(
      {"scalar 1-2e-16, no rotation", Motor<double>({down, 0, 0, 0, 0.2, -0.1, 0.4, 0}), 1e-6});
  for (double s : {up, down}) {
    const Eigen::Quaterniond q(Eigen::AngleAxisd(2e-8, axis));
    Motor<double> M = to_motor(dq_from_rotation_translation(q, t));
    M[0] = s;  // cos(1e-8) rounds to 1; push it across
    out.push_back({std::string("angle 2e-8, scalar ") + (s > 1 ? "1+4e-16" : "1-2e-16"), M, 1e-6});
  }
  // The other hemisphere: the same motions with the sign flipped.
  const std::size_t n = out.size();
  for (std::size_t i = 0; i < n; ++i) {
    Motor<double> minus = out[i].M;
    for (auto& c : minus.c) c = -c;
    out.push_back({out[i].name + ", negated", minus, out[i].fd_step});
  }
  return out;
}

// ---- series and thresholds -------------------------------------------------------------------

TEST(ExpLogSeries, CoefficientsMatchTheirFormulas) {
  auto factorial = [](int n) {
    long double f = 1;
    for (int i = 2; i <= n; ++i) f *= i;
    return f;
  };
  auto check = [](const auto& series, auto formula, const char* name) {
    for (std::size_t k = 0; k < series.size(); ++k) {
      const long double expected = formula(static_cast<int>(k));
      EXPECT_NEAR(static_cast<long double>(series[k]) / expected, 1.0L, 2e-16L)
          << name << " term " << k;
    }
  };
  auto sign = [](int k) { return k % 2 ? -1.0L : 1.0L; };
  check(
      detail::kCosSeries, [&](int k) { return sign(k) / factorial(2 * k); }, "cos");
  check(
      detail::kSincSeries, [&](int k) { return sign(k) / factorial(2 * k + 1); }, "sinc");
  check(
      detail::kC2Series, [&](int j) { return -sign(j) * (2 * j + 2) / factorial(2 * j + 3); },
      "c2");
  check(
      detail::kC3Series,
      [&](int j) { return sign(j) * (2 * j + 4) * (2 * j + 2) / factorial(2 * j + 5); }, "c3");
  check(
      detail::kAtanSeries, [&](int k) { return sign(k) / (2 * k + 1); }, "atan");
  check(
      detail::kLogGSeries,
      [&](int j) { return sign(j) * std::pow(4.0L, j + 1) / factorial(2 * j + 3); }, "log g");
  check(
      detail::kLogHSeries,
      [&](int j) {
        return sign(j) * (std::pow(16.0L, j + 2) - std::pow(4.0L, j + 3)) / factorial(2 * j + 5);
      },
      "log h");
}

/// The two neighbouring parameter values p, nextafter(p) around `p0` at which `branch` changes.
std::pair<double, double> straddle(double p0, const std::function<bool(double)>& branch) {
  double lo = p0 * (1 - 1e-9), hi = p0 * (1 + 1e-9);
  EXPECT_NE(branch(lo), branch(hi)) << "no branch change near " << p0;
  while (std::nextafter(lo, hi) < hi) {
    const double mid = lo + 0.5 * (hi - lo);
    if (mid <= lo || mid >= hi) break;
    (branch(mid) == branch(lo) ? lo : hi) = mid;
  }
  return {lo, hi};
}

/// Values and Jacobians on both sides of each series threshold, one ulp of the input apart,
/// agree to round-off. The branch conditions are recomputed here exactly as the code does.
TEST(ExpLogSeries, ContinuousAcrossThresholds) {
  std::mt19937 rng(11);
  double worst_value = 0, worst_jacobian = 0;
  // Rotor exp: θ² = |β|² = 1.
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector3d n = random_axis(rng), t = random_vector(rng, 2.0);
    auto make = [&](double length) {
      const Eigen::Vector3d beta = length * n;
      return MotorBivector<double>({beta[0], beta[1], beta[2], t[0], t[1], t[2]});
    };
    const auto [below, above] = straddle(1.0, [&](double length) {
      const MotorBivector<double> B = make(length);
      return B[0] * B[0] + B[1] * B[1] + B[2] * B[2] < detail::kRotorExpSeriesLimit;
    });
    for (int chart = 0; chart < 2; ++chart) {
      Jacobian<double, 8, 6> Jb, Ja;
      const Motor<double> Mb = chart ? exp_decoupled(make(below), &Jb) : exp(make(below), &Jb);
      const Motor<double> Ma = chart ? exp_decoupled(make(above), &Ja) : exp(make(above), &Ja);
      worst_value = std::max(worst_value, mixed_error(to_vec(Mb), to_vec(Ma)));
      worst_jacobian =
          std::max(worst_jacobian, conga::test::max_mixed_error(to_mat(Jb), to_mat(Ja)));
    }
  }
  // Quaternion log: u = n²/s² = 1e-4 (atan series) and θ² = ½ (series of g and h), on and off
  // the unit manifold.
  for (int threshold = 0; threshold < 2; ++threshold) {
    for (int trial = 0; trial < 50; ++trial) {
      const Eigen::Vector3d n = random_axis(rng);
      std::uniform_real_distribution<double> u(-1, 1);
      const double lambda = trial % 2 ? 1.0 : 0.5 + std::abs(u(rng));
      const std::array<double, 4> dual = {u(rng), u(rng), u(rng), u(rng)};
      auto make = [&](double theta) {
        const Eigen::Vector3d v = std::sin(theta) * n;
        return Motor<double>({lambda * std::cos(theta), lambda * v[0], lambda * v[1], lambda * v[2],
                              dual[0], dual[1], dual[2], dual[3]});
      };
      auto branch = [&](double theta) {
        const Motor<double> M = make(theta);
        const double s = M[0], n2 = M[1] * M[1] + M[2] * M[2] + M[3] * M[3];
        if (threshold == 0) return n2 < detail::kAtanSeriesLimit * s * s;
        const double norm = std::sqrt(n2), f = std::atan2(norm, s) / norm;
        return f * f * n2 < detail::kLogDerivativeSeriesLimit;
      };
      const double theta0 = threshold == 0 ? std::atan(std::sqrt(detail::kAtanSeriesLimit))
                                           : std::sqrt(detail::kLogDerivativeSeriesLimit);
      const auto [below, above] = straddle(theta0, branch);
      const Motor<double> Mb = make(below), Ma = make(above);
      for (int chart = 0; chart < 2; ++chart) {
        Jacobian<double, 6, 8> Jb, Ja;
        const MotorBivector<double> Bb = chart ? log_decoupled(Mb, &Jb) : log(Mb, &Jb);
        const MotorBivector<double> Ba = chart ? log_decoupled(Ma, &Ja) : log(Ma, &Ja);
        worst_value = std::max(worst_value, mixed_error(to_vec(Bb), to_vec(Ba)));
        worst_jacobian =
            std::max(worst_jacobian, conga::test::max_mixed_error(to_mat(Jb), to_mat(Ja)));
      }
    }
  }
  RecordProperty("worst_value_jump", scientific(worst_value));
  RecordProperty("worst_jacobian_jump", scientific(worst_jacobian));
  std::printf("worst jump across a series threshold: value %.3g, Jacobian %.3g\n", worst_value,
              worst_jacobian);
  EXPECT_LT(worst_value, 1e-15);
  EXPECT_LT(worst_jacobian, 2e-15);
}

// ---- values against independent implementations ---------------------------------------------

TEST(ExpLog, ScrewExpMatchesDualQuaternionPowerSeries) {
  std::mt19937 rng(1);
  std::vector<NamedBivector> cases = singular_bivectors();
  for (int i = 0; i < 300; ++i)
    cases.push_back({"random " + std::to_string(i), random_bivector(rng, 8.0)});
  double worst = 0;
  for (const auto& [name, B] : cases) {
    const Vec ours = to_vec(exp(B));
    const Vec reference = to_vec(to_motor(dq_exp(generator(B))));
    worst = std::max(worst, mixed_error(ours, reference));
    EXPECT_LT(mixed_error(ours, reference), 1e-13) << name;
  }
  RecordProperty("worst_error", scientific(worst));
}

TEST(ExpLog, RotorPartMatchesEigenAngleAxis) {
  std::mt19937 rng(2);
  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector3d axis = random_axis(rng);
    const double angle = i < 6 ? singular_angles()[static_cast<std::size_t>(i)].second
                               : std::uniform_real_distribution<double>(0, 7)(rng);
    const MotorBivector<double> B = bivector(axis, angle, random_vector(rng, 2.0));
    const Eigen::Quaterniond q(Eigen::AngleAxisd(angle, axis));
    const Vec expected = (Vec(4) << q.w(), -q.x(), -q.y(), -q.z()).finished();
    EXPECT_LT((to_vec(exp(B)).head(4) - expected).cwiseAbs().maxCoeff(), 1e-15) << angle;
    EXPECT_LT((to_vec(exp_decoupled(B)).head(4) - expected).cwiseAbs().maxCoeff(), 1e-15) << angle;
  }
}

TEST(ExpLog, DecoupledExpIsTranslationAfterRotation) {
  std::mt19937 rng(3);
  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector3d axis = random_axis(rng);
    const double angle = std::uniform_real_distribution<double>(0, 7)(rng);
    const Eigen::Vector3d tau = random_vector(rng, 1.0);
    const MotorBivector<double> B = bivector(axis, angle, tau);
    const Eigen::Quaterniond q(Eigen::AngleAxisd(angle, axis));
    const Vec expected = to_vec(to_motor(dq_from_rotation_translation(q, -2.0 * tau)));
    EXPECT_LT(mixed_error(to_vec(exp_decoupled(B)), expected), 1e-15);
    // and with the core's motor constructor and translation reader
    const Motor<double> M = exp_decoupled(B);
    const auto t = translation(M);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(t[static_cast<std::size_t>(k)], -2 * tau[k], 1e-14);
  }
}

TEST(ExpLog, BothChartsAgreeWithoutRotation) {
  const MotorBivector<double> B({0, 0, 0, 0.4, -1.2, 2.5});
  const Motor<double> a = exp(B), b = exp_decoupled(B);
  const Translator<double> T = translator(-0.8, 2.4, -5.0);  // t = −2 × e∞ part
  for (int i = 0; i < 8; ++i) EXPECT_EQ(a[i], b[i]);
  EXPECT_EQ(a[0], 1.0);
  for (int i = 1; i < 4; ++i) EXPECT_EQ(a[3 + i], T[i]);
  EXPECT_EQ(log(a)[3], 0.4);
  EXPECT_EQ(log_decoupled(a)[5], 2.5);
}

// ---- inverse properties --------------------------------------------------------------------

TEST(ExpLog, ExpOfLogIsTheMotorUpToSign) {
  std::mt19937 rng(4);
  std::vector<NamedMotor> cases = singular_motors();
  for (int i = 0; i < 300; ++i)
    cases.push_back({"random " + std::to_string(i), random_unit_motor(rng), 0});
  // Unit: m0 m7 = m1 m4 + m2 m5 + m3 m6, so with m0 = 0 the e∞ part is orthogonal to v.
  const Motor<double> rotation_by_pi({0.0, 0.6, 0.0, 0.8, 0.8, 0.5, -0.6, 0.3});
  cases.push_back({"angle pi exactly (scalar part 0)", rotation_by_pi, 0});
  double worst = 0;
  for (const auto& c : cases) {
    // Unit motors only: the round-off cases are within 4e-16 of the manifold.
    const double sign = c.M[0] < 0 ? -1.0 : 1.0;
    const Vec expected = sign * to_vec(c.M);
    const double screw = mixed_error(to_vec(exp(log(c.M))), expected);
    const double decoupled = mixed_error(to_vec(exp_decoupled(log_decoupled(c.M))), expected);
    worst = std::max({worst, screw, decoupled});
    EXPECT_LT(screw, 2e-15) << c.name;
    EXPECT_LT(decoupled, 2e-15) << c.name;
  }
  RecordProperty("worst_error", scientific(worst));
}

/// Off the manifold, exp(log M) is the closest unit motor: log drops exactly the scale λ and the
/// dual scale μ of M = λ(1 + εμ)N (docs/math/exp_log.md, "exp after log").
TEST(ExpLog, ExpOfLogOffTheManifoldIsTheNormalizedMotor) {
  std::mt19937 rng(18);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 300; ++i) {
    Motor<double> M = random_unit_motor(rng);
    const double lambda = 0.3 + 2 * std::abs(u(rng));
    for (auto& c : M.c) c = lambda * c + 0.2 * u(rng);
    const double sign = M[0] < 0 ? -1.0 : 1.0;
    const Vec expected = sign * to_vec(normalized(M));
    EXPECT_LT(mixed_error(to_vec(exp(log(M))), expected), 2e-15);
    EXPECT_LT(mixed_error(to_vec(exp_decoupled(log_decoupled(M))), expected), 2e-15);
  }
}

TEST(ExpLog, LogOfExpIsTheBivectorInThePrincipalRange) {
  std::mt19937 rng(5);
  std::vector<NamedBivector> cases;
  for (const auto& c : singular_bivectors())
    if (std::hypot(c.B[0], c.B[1], c.B[2]) < kPi / 2) cases.push_back(c);
  for (int i = 0; i < 300; ++i) cases.push_back({"random", random_bivector(rng, kPi - 1e-6)});
  double worst = 0;
  for (const auto& [name, B] : cases) {
    const double screw = mixed_error(to_vec(log(exp(B))), to_vec(B));
    const double decoupled = mixed_error(to_vec(log_decoupled(exp_decoupled(B))), to_vec(B));
    worst = std::max({worst, screw, decoupled});
    EXPECT_LT(screw, 1e-13) << name;
    EXPECT_LT(decoupled, 1e-13) << name;
  }
  RecordProperty("worst_error", scientific(worst));
  // Beyond the principal range the log returns the other hemisphere's generator of the same
  // motion: rotation angle 2π − φ about the opposite axis.
  const Eigen::Vector3d axis(0, 0, 1);
  const MotorBivector<double> B = bivector(axis, 1.5 * kPi, {0, 0, 0});
  const MotorBivector<double> L = log(exp(B));
  EXPECT_NEAR(L[2], 0.25 * kPi, 1e-15);  // β = −(φ'/2) n with φ' = π/2 about −z
}

TEST(ExpLog, MotorAndNegatedMotorHaveTheSameLog) {
  std::mt19937 rng(6);
  for (int i = 0; i < 300; ++i) {
    const Motor<double> M = random_unit_motor(rng);
    Motor<double> minus = M;
    for (auto& c : minus.c) c = -c;
    for (int k = 0; k < 6; ++k) {
      EXPECT_EQ(log(M)[k], log(minus)[k]);
      EXPECT_EQ(log_decoupled(M)[k], log_decoupled(minus)[k]);
    }
  }
}

TEST(ExpLog, LogIsInvariantUnderScaleAndDualScale) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int i = 0; i < 200; ++i) {
    const Motor<double> M = random_unit_motor(rng);
    const double lambda = u(rng) + (u(rng) > 0 ? 3 : -3), mu = u(rng);
    // λ(1 + εμ)M with εM = {0, 0, 0, 0, −m1, −m2, −m3, m0} (ε e23 = −e1∞, ...).
    const Vec eps_M = (Vec(8) << 0, 0, 0, 0, -M[1], -M[2], -M[3], M[0]).finished();
    const Vec scaled = lambda * (to_vec(M) + mu * eps_M);
    const Motor<double> N(to_array<8>(scaled));
    EXPECT_LT(mixed_error(to_vec(log(N)), to_vec(log(M))), 1e-14);
    EXPECT_LT(mixed_error(to_vec(log_decoupled(N)), to_vec(log_decoupled(M))), 1e-14);
    // So the Jacobians annihilate the two directions.
    for (const Mat& J : {to_mat(jacobian_log(M)), to_mat(jacobian_log_decoupled(M))}) {
      EXPECT_LT((J * to_vec(M)).cwiseAbs().maxCoeff(), 1e-14);
      EXPECT_LT((J * eps_M).cwiseAbs().maxCoeff(), 1e-14);
    }
  }
}

// ---- Jacobians against finite differences ------------------------------------------------------

TEST(ExpLogJacobian, ExpMatchesFiniteDifferences) {
  std::mt19937 rng(8);
  std::vector<NamedBivector> cases = singular_bivectors();
  for (int i = 0; i < 250; ++i)
    cases.push_back({"random " + std::to_string(i), random_bivector(rng, 8.0)});
  const auto f_screw = [](const Vec& x) {
    return to_vec(exp(MotorBivector<double>(to_array<6>(x))));
  };
  const auto f_decoupled = [](const Vec& x) {
    return to_vec(exp_decoupled(MotorBivector<double>(to_array<6>(x))));
  };
  double worst = 0;
  for (const auto& [name, B] : cases) {
    Jacobian<double, 8, 6> J;
    (void)exp(B, &J);
    const Mat numeric = conga::test::central_difference(f_screw, to_vec(B));
    worst = std::max(worst, conga::test::max_mixed_error(to_mat(J), numeric));
    EXPECT_TRUE(conga::test::jacobian_near(to_mat(J), numeric, 1e-8, "J_exp " + name));
    EXPECT_TRUE(
        conga::test::jacobian_near(to_mat(jacobian_exp(B)), to_mat(J), 0.0, "jacobian_exp"));
    (void)exp_decoupled(B, &J);
    const Mat numeric_decoupled = conga::test::central_difference(f_decoupled, to_vec(B));
    worst = std::max(worst, conga::test::max_mixed_error(to_mat(J), numeric_decoupled));
    EXPECT_TRUE(
        conga::test::jacobian_near(to_mat(J), numeric_decoupled, 1e-8, "J_exp_decoupled " + name));
    EXPECT_TRUE(conga::test::jacobian_near(to_mat(jacobian_exp_decoupled(B)), to_mat(J), 0.0,
                                           "jacobian_exp_decoupled"));
  }
  RecordProperty("worst_fd_error", scientific(worst));
}

TEST(ExpLogJacobian, LogMatchesFiniteDifferences) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<NamedMotor> cases = singular_motors();
  for (int i = 0; i < 250; ++i) {
    Motor<double> M = random_unit_motor(rng);
    if (i % 2) {  // off the unit manifold: the log is a smooth function of all 8 coefficients
      const double lambda = 0.5 + 1.5 * std::abs(u(rng));
      for (auto& c : M.c) c = lambda * c + 0.1 * u(rng);
    }
    if (std::abs(M[0]) < 1e-3) continue;  // keep the difference stencil in one hemisphere
    cases.push_back({"random " + std::to_string(i), M, std::min(1e-6, 0.2 * std::abs(M[0]))});
  }
  const auto f_screw = [](const Vec& x) { return to_vec(log(Motor<double>(to_array<8>(x)))); };
  const auto f_decoupled = [](const Vec& x) {
    return to_vec(log_decoupled(Motor<double>(to_array<8>(x))));
  };
  double worst = 0;
  for (const auto& c : cases) {
    Jacobian<double, 6, 8> J;
    (void)log(c.M, &J);
    const Mat numeric = conga::test::central_difference(f_screw, to_vec(c.M), c.fd_step);
    worst = std::max(worst, conga::test::max_mixed_error(to_mat(J), numeric));
    EXPECT_TRUE(conga::test::jacobian_near(to_mat(J), numeric, 1e-7, "J_log " + c.name));
    EXPECT_TRUE(
        conga::test::jacobian_near(to_mat(jacobian_log(c.M)), to_mat(J), 0.0, "jacobian_log"));
    (void)log_decoupled(c.M, &J);
    const Mat numeric_decoupled =
        conga::test::central_difference(f_decoupled, to_vec(c.M), c.fd_step);
    worst = std::max(worst, conga::test::max_mixed_error(to_mat(J), numeric_decoupled));
    EXPECT_TRUE(conga::test::jacobian_near(to_mat(J), numeric_decoupled, 1e-7,
                                           "J_log_decoupled " + c.name));
    EXPECT_TRUE(conga::test::jacobian_near(to_mat(jacobian_log_decoupled(c.M)), to_mat(J), 0.0,
                                           "jacobian_log_decoupled"));
  }
  RecordProperty("worst_fd_error", scientific(worst));
}

TEST(ExpLogJacobian, LogJacobianTimesExpJacobianIsIdentity) {
  std::mt19937 rng(10);
  std::vector<NamedMotor> cases = singular_motors();
  for (int i = 0; i < 300; ++i) cases.push_back({"random", random_unit_motor(rng), 0});
  const Mat I = Mat::Identity(6, 6);
  double worst = 0;
  for (const auto& c : cases) {
    for (int chart = 0; chart < 2; ++chart) {
      const MotorBivector<double> B = chart ? log_decoupled(c.M) : log(c.M);
      Jacobian<double, 8, 6> J_m_b;
      const Motor<double> M = chart ? exp_decoupled(B, &J_m_b) : exp(B, &J_m_b);  // = ±c.M
      Jacobian<double, 6, 8> J_b_m;
      (void)(chart ? log_decoupled(M, &J_b_m) : log(M, &J_b_m));
      const double e = (to_mat(J_b_m) * to_mat(J_m_b) - I).cwiseAbs().maxCoeff();
      worst = std::max(worst, e);
      EXPECT_LT(e, 1e-12) << c.name << (chart ? " decoupled" : " screw");
    }
  }
  RecordProperty("worst_identity_error", scientific(worst));
}

// ---- singular points: finite, exact where exactness is possible -------------------------------

TEST(ExpLog, SingularPointsAreFiniteAndExact) {
  for (const auto& c : singular_motors()) {
    Jacobian<double, 6, 8> J;
    const Vec b = to_vec(log(c.M, &J));
    EXPECT_TRUE(b.allFinite() && to_mat(J).allFinite()) << c.name;
    const Vec d = to_vec(log_decoupled(c.M, &J));
    EXPECT_TRUE(d.allFinite() && to_mat(J).allFinite()) << c.name;
  }
  for (const auto& c : singular_bivectors()) {
    Jacobian<double, 8, 6> J;
    EXPECT_TRUE(to_vec(exp(c.B, &J)).allFinite() && to_mat(J).allFinite()) << c.name;
    EXPECT_TRUE(to_vec(exp_decoupled(c.B, &J)).allFinite() && to_mat(J).allFinite()) << c.name;
  }
  // Identity and pure translators are handled exactly.
  const MotorBivector<double> zero = log(identity_motor<double>());
  for (int i = 0; i < 6; ++i) EXPECT_EQ(zero[i], 0.0);
  const Motor<double> T(translator(0.2, -0.4, 0.6));
  const MotorBivector<double> B = log(T);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(B[i], 0.0);
  EXPECT_EQ(B[3], -0.1);
  EXPECT_EQ(B[4], 0.2);
  EXPECT_EQ(B[5], -0.3);
  // Tiny rotations keep their full relative precision (no 1 − cos cancellation).
  const Eigen::Vector3d axis(0, 1, 0);
  const Motor<double> R = exp(bivector(axis, 2e-12, {0, 0, 0}));
  EXPECT_DOUBLE_EQ(log(R)[1], -1e-12);
}

TEST(ExpLog, HemisphereNearPi) {
  const Eigen::Vector3d axis = Eigen::Vector3d(0.3, 0.4, -1).normalized();
  for (double gap : {1e-3, 1e-6}) {
    // Just below π: scalar part > 0, the log keeps the axis; just above π: scalar part < 0, the
    // log takes −M and reports the complementary angle about the opposite axis.
    for (double side : {-1.0, 1.0}) {
      const double angle = kPi + side * gap;
      const Eigen::Quaterniond q(Eigen::AngleAxisd(angle, axis));
      const Motor<double> M = to_motor(dq_from_rotation_translation(q, {1, 2, 3}));
      const MotorBivector<double> B = log(M);
      const Eigen::Vector3d beta(B[0], B[1], B[2]);
      EXPECT_NEAR(beta.norm(), 0.5 * (kPi - gap), 1e-15);
      EXPECT_NEAR(beta.normalized().dot(axis), side < 0 ? -1.0 : 1.0, 1e-12);
    }
  }
}

// ---- half motors (paper eq. 8) and powers ----------------------------------------------------

TEST(ExpLogPower, HalfScrewMotorSquaredIsTheMotor) {
  std::mt19937 rng(12);
  std::vector<NamedMotor> cases = singular_motors();
  for (int i = 0; i < 300; ++i) cases.push_back({"random", random_unit_motor(rng), 0});
  for (const auto& c : cases) {
    const Motor<double> half = motor_power(c.M, 0.5);
    const Motor<double> square = half * half;
    const double sign = c.M[0] < 0 ? -1.0 : 1.0;
    EXPECT_LT(mixed_error(to_vec(square), sign * to_vec(c.M)), 4e-15) << c.name;
    // The same with the independent dual-quaternion product.
    const DualQuaternion h = to_dual_quaternion(half);
    EXPECT_LT(mixed_error(to_vec(to_motor(h * h)), sign * to_vec(c.M)), 4e-15) << c.name;
  }
}

TEST(ExpLogPower, HalfDecoupledMotorIsTheMidpoint) {
  std::mt19937 rng(13);
  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector3d axis = random_axis(rng), t = random_vector(rng, 2.0);
    const double angle = std::uniform_real_distribution<double>(0, kPi - 1e-6)(rng);
    const Eigen::Quaterniond q(Eigen::AngleAxisd(angle, axis));
    const Motor<double> M = to_motor(dq_from_rotation_translation(q, t));
    const Motor<double> half = motor_power_decoupled(M, 0.5);
    const Eigen::Quaterniond q_half(Eigen::AngleAxisd(0.5 * angle, axis));
    const Vec expected = to_vec(to_motor(dq_from_rotation_translation(q_half, 0.5 * t)));
    EXPECT_LT(mixed_error(to_vec(half), expected), 1e-14);
  }
}

TEST(ExpLogPower, PowerZeroOneAndJacobian) {
  std::mt19937 rng(14);
  for (int i = 0; i < 200; ++i) {
    const Motor<double> M = random_unit_motor(rng, kPi - 1e-2);
    const double alpha = std::uniform_real_distribution<double>(-1.5, 1.5)(rng);
    EXPECT_LT(mixed_error(to_vec(motor_power(M, 1.0)), to_vec(M)), 2e-15);
    EXPECT_LT(mixed_error(to_vec(motor_power_decoupled(M, 1.0)), to_vec(M)), 2e-15);
    EXPECT_EQ(mixed_error(to_vec(motor_power(M, 0.0)), to_vec(identity_motor<double>())), 0.0);
    for (int chart = 0; chart < 2; ++chart) {
      Jacobian<double, 8, 8> J;
      (void)(chart ? motor_power_decoupled(M, alpha, &J) : motor_power(M, alpha, &J));
      const auto f = [&](const Vec& x) {
        const Motor<double> X(to_array<8>(x));
        return to_vec(chart ? motor_power_decoupled(X, alpha) : motor_power(X, alpha));
      };
      EXPECT_TRUE(conga::test::jacobian_near(to_mat(J),
                                             conga::test::central_difference(f, to_vec(M)), 1e-7,
                                             chart ? "decoupled power" : "screw power"));
    }
  }
}

TEST(ExpLogPower, InterpolationEndpoints) {
  std::mt19937 rng(15);
  for (int i = 0; i < 100; ++i) {
    const Motor<double> A = random_unit_motor(rng), B = random_unit_motor(rng);
    const Motor<double> relative = reverse(A) * B;
    const double sign = relative[0] < 0 ? -1.0 : 1.0;
    EXPECT_LT(mixed_error(to_vec(interpolate(A, B, 0.0)), to_vec(A)), 2e-15);
    EXPECT_LT(mixed_error(to_vec(interpolate(A, B, 1.0)), sign * to_vec(B)), 1e-14);
    EXPECT_LT(mixed_error(to_vec(interpolate_decoupled(A, B, 1.0)), sign * to_vec(B)), 1e-14);
  }
}

// ---- bad input ---------------------------------------------------------------------------------

TEST(ExpLog, ZeroRotorPartThrowsAndNaNPropagates) {
  const Motor<double> not_a_motor({0, 0, 0, 0, 1, 2, 3, 4});
  try {
    (void)log(not_a_motor);
    ADD_FAILURE() << "no exception";
  } catch (const std::domain_error& e) {
    EXPECT_NE(std::string(e.what()).find("rotor part"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)log_decoupled(not_a_motor), std::domain_error);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Motor<double> with_nan({1, nan, 0, 0, 0, 0, 0, 0});
  EXPECT_TRUE(std::isnan(log(with_nan)[0]));
  EXPECT_TRUE(std::isnan(log_decoupled(with_nan)[0]));
  EXPECT_TRUE(std::isnan(exp(MotorBivector<double>({nan, 0, 0, 0, 0, 0}))[0]));
}

// ---- other scalar types ---------------------------------------------------------------------

TEST(ExpLogScalarTypes, FloatAgreesWithDouble) {
  std::mt19937 rng(16);
  for (int i = 0; i < 100; ++i) {
    const MotorBivector<double> B = random_bivector(rng, 3.0);
    MotorBivector<float> Bf;
    for (int k = 0; k < 6; ++k) Bf[k] = static_cast<float>(B[k]);
    Jacobian<float, 8, 6> Jf;
    Jacobian<double, 8, 6> Jd;
    const Motor<float> Mf = exp(Bf, &Jf);
    const Motor<double> Md = exp(B, &Jd);
    for (int k = 0; k < 8; ++k) EXPECT_NEAR(Mf[k], Md[k], 2e-6);
    for (std::size_t k = 0; k < Jd.data.size(); ++k) EXPECT_NEAR(Jf.data[k], Jd.data[k], 1e-5);
    Jacobian<float, 6, 8> Lf;
    Jacobian<double, 6, 8> Ld;
    const MotorBivector<float> bf = log(Mf, &Lf);
    const MotorBivector<double> bd = log(Md, &Ld);
    for (int k = 0; k < 6; ++k) EXPECT_NEAR(bf[k], bd[k], 1e-5);
    for (std::size_t k = 0; k < Ld.data.size(); ++k) EXPECT_NEAR(Lf.data[k], Ld.data[k], 1e-4);
    const MotorBivector<float> cf = log_decoupled(exp_decoupled(Bf));
    const MotorBivector<double> cd = log_decoupled(exp_decoupled(B));
    for (int k = 0; k < 6; ++k) EXPECT_NEAR(cf[k], cd[k], 1e-5);
  }
}

#ifdef CONGA_TEST_HAVE_JET
/// Jet derivatives through the value-only functions equal the analytic Jacobians.
TEST(ExpLogScalarTypes, JetDerivativesEqualAnalyticJacobians) {
  using J6 = ceres::Jet<double, 6>;
  using J8 = ceres::Jet<double, 8>;
  std::mt19937 rng(17);
  double worst = 0;
  std::vector<NamedBivector> bivectors = singular_bivectors();
  for (int i = 0; i < 200; ++i) bivectors.push_back({"random", random_bivector(rng, 8.0)});
  for (const auto& [name, B] : bivectors) {
    MotorBivector<J6> Bj;
    for (int k = 0; k < 6; ++k) Bj[k] = J6(B[k], k);
    for (int chart = 0; chart < 2; ++chart) {
      Jacobian<double, 8, 6> J;
      (void)(chart ? exp_decoupled(B, &J) : exp(B, &J));
      const Motor<J6> M = chart ? exp_decoupled(Bj) : exp(Bj);
      Mat from_jet(8, 6);
      for (int r = 0; r < 8; ++r) from_jet.row(r) = M[r].v.transpose();
      worst = std::max(worst, conga::test::max_mixed_error(from_jet, to_mat(J)));
      EXPECT_TRUE(conga::test::jacobian_near(from_jet, to_mat(J), 1e-12,
                                             (chart ? "Jet exp_decoupled " : "Jet exp ") + name));
    }
  }
  std::vector<NamedMotor> motors = singular_motors();
  for (int i = 0; i < 200; ++i) motors.push_back({"random", random_unit_motor(rng), 0});
  for (const auto& c : motors) {
    Motor<J8> Mj;
    for (int k = 0; k < 8; ++k) Mj[k] = J8(c.M[k], k);
    for (int chart = 0; chart < 2; ++chart) {
      Jacobian<double, 6, 8> J;
      (void)(chart ? log_decoupled(c.M, &J) : log(c.M, &J));
      const MotorBivector<J8> B = chart ? log_decoupled(Mj) : log(Mj);
      Mat from_jet(6, 8);
      for (int r = 0; r < 6; ++r) from_jet.row(r) = B[r].v.transpose();
      worst = std::max(worst, conga::test::max_mixed_error(from_jet, to_mat(J)));
      EXPECT_TRUE(conga::test::jacobian_near(from_jet, to_mat(J), 1e-12,
                                             (chart ? "Jet log_decoupled " : "Jet log ") + c.name));
    }
  }
  RecordProperty("worst_error", scientific(worst));
}
#endif

// ---- extreme scales
// ------------------------------------------------------------------------------

TEST(ExpLog, LogIsScaleInvariantAtExtremeScales) {
  // Regression (issue 17): log(s·M) threw domain_error at s = 1e-20 and was NaN from s = 1e160,
  // although log(λM) = log(M) for every λ ≠ 0.
  std::mt19937 rng(1717);
  for (int t = 0; t < 20; ++t) {
    const Motor<double> M = random_unit_motor(rng, 3.0);
    Jacobian<double, 6, 8> J, J_decoupled;
    const MotorBivector<double> B = log(M, &J);
    const MotorBivector<double> B_decoupled = log_decoupled(M, &J_decoupled);
    for (const double s : {1e-300, 1e-100, 1e-20, -1e-20, 1e160, 1e300}) {
      Motor<double> scaled = M;
      for (auto& c : scaled.c) c *= s;
      Jacobian<double, 6, 8> Js, Js_decoupled;
      const MotorBivector<double> Bs = log(scaled, &Js);
      const MotorBivector<double> Bs_decoupled = log_decoupled(scaled, &Js_decoupled);
      for (int i = 0; i < 6; ++i) {
        EXPECT_NEAR(Bs[i], B[i], 1e-14) << "s = " << s;
        EXPECT_NEAR(Bs_decoupled[i], B_decoupled[i], 1e-14) << "s = " << s;
      }
      // ∂log(sM)/∂(sM) = J(M)/s: compare J(sM)·s with J(M).
      for (std::size_t k = 0; k < J.data.size(); ++k) {
        EXPECT_NEAR(Js.data[k] * s, J.data[k], 1e-12 * (1.0 + std::abs(J.data[k]))) << s;
        EXPECT_NEAR(Js_decoupled.data[k] * s, J_decoupled.data[k],
                    1e-12 * (1.0 + std::abs(J_decoupled.data[k])))
            << s;
      }
    }
  }
}

TEST(ExpLog, ExpOfAHugeBivectorIsAFiniteUnitMotor) {
  // Regression (issue 17): exp of a bivector of norm 1e300 was not finite (θ² overflowed).
  for (const double size : {1e101, 1e150, 1e200, 1e300}) {
    const MotorBivector<double> B({0.48 * size, -0.6 * size, 0.64 * size, 0.3, -0.2, 0.1});
    Jacobian<double, 8, 6> J, J_decoupled;
    const Motor<double> M = exp(B, &J);
    const Motor<double> M_decoupled = exp_decoupled(B, &J_decoupled);
    for (const Motor<double>& X : {M, M_decoupled}) {
      const Motor<double> one = X * ~X;
      EXPECT_NEAR(one[0], 1.0, 1e-14) << size;
      for (int i = 1; i < 8; ++i) EXPECT_NEAR(one[i], 0.0, 1e-14) << size;
    }
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(M_decoupled[i], M[i], 1e-15);  // the same rotor
    for (const double c : J.data) EXPECT_TRUE(std::isfinite(c)) << size;
    for (const double c : J_decoupled.data) EXPECT_TRUE(std::isfinite(c)) << size;
  }
}

TEST(ExpLog, LargeAngleFormulasAgreeWithTheOrdinaryOnes) {
  // The branch taken above |β|² = 1e200 rewrites the same terms with the unit axis; at ordinary
  // angles both must give the same motor and Jacobian.
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> coefficient(-2.0, 2.0);
  for (int t = 0; t < 50; ++t) {
    std::array<double, 6> b;
    for (double& c : b) c = coefficient(rng);
    Jacobian<double, 8, 6> J, J_large;
    const std::array<double, 8> m = detail::exp_screw(b, &J);
    const std::array<double, 8> m_large = detail::exp_screw_large(b, &J_large);
    for (int i = 0; i < 8; ++i)
      EXPECT_NEAR(m_large[static_cast<std::size_t>(i)], m[static_cast<std::size_t>(i)], 1e-14);
    for (std::size_t k = 0; k < J.data.size(); ++k) EXPECT_NEAR(J_large.data[k], J.data[k], 1e-13);
  }
}

// Conventions §3: the Eigen block overloads write the conga::Jacobian's values, bit for bit,
// into a block of a larger matrix, leave the rest alone, and refuse a block of the wrong size.
TEST(ExpLog, JacobiansWrittenIntoEigenBlocksEqualTheCoreJacobians) {
  std::mt19937 rng(77);
  std::normal_distribution<double> g;
  for (int trial = 0; trial < 20; ++trial) {
    const MotorBivector<double> B{{g(rng), g(rng), g(rng), g(rng), g(rng), g(rng)}};
    Jacobian<double, 8, 6> J_exp;
    Jacobian<double, 6, 8> J_log;
    Jacobian<double, 8, 8> J_pow;
    const Motor<double> M = exp(B, &J_exp);
    const MotorBivector<double> L = log(M, &J_log);
    const Motor<double> P = motor_power(M, 0.5, &J_pow);
    Eigen::Matrix<double, 20, 20> big = Eigen::Matrix<double, 20, 20>::Constant(-1.0);
    const Motor<double> M_block = exp(B, big.block<8, 6>(2, 3));
    const MotorBivector<double> L_block = log(M, big.block<6, 8>(12, 1));
    Eigen::MatrixXd dyn = Eigen::MatrixXd::Zero(9, 9);
    const Motor<double> P_block = motor_power(M, 0.5, dyn.bottomRightCorner(8, 8));
    EXPECT_EQ(as_eigen(M_block), as_eigen(M));
    EXPECT_EQ(as_eigen(L_block), as_eigen(L));
    EXPECT_EQ(as_eigen(P_block), as_eigen(P));
    EXPECT_EQ((Eigen::Matrix<double, 8, 6>(big.block<8, 6>(2, 3))), to_eigen(J_exp));
    EXPECT_EQ((Eigen::Matrix<double, 6, 8>(big.block<6, 8>(12, 1))), to_eigen(J_log));
    EXPECT_EQ((Eigen::Matrix<double, 8, 8>(dyn.bottomRightCorner(8, 8))), to_eigen(J_pow));
    EXPECT_EQ(big(0, 0), -1.0);
    EXPECT_EQ(big(10, 3), -1.0);
    Jacobian<double, 8, 6> J_expd;
    Jacobian<double, 6, 8> J_logd;
    const Motor<double> Md = exp_decoupled(B, &J_expd);
    Eigen::Matrix<double, 8, 6> E;
    Eigen::Matrix<double, 6, 8> F;
    EXPECT_EQ(as_eigen(exp_decoupled(B, E)), as_eigen(Md));
    EXPECT_EQ(as_eigen(log_decoupled(Md, F)), as_eigen(log_decoupled(Md, &J_logd)));
    EXPECT_EQ(E, to_eigen(J_expd));
    EXPECT_EQ(F, to_eigen(J_logd));
  }
  const MotorBivector<double> B{{0.1, 0.2, 0.3, 0.4, 0.5, 0.6}};
  Eigen::MatrixXd wrong = Eigen::MatrixXd::Constant(8, 5, 2.0);
  EXPECT_THROW((void)exp(B, wrong), std::invalid_argument);
  EXPECT_TRUE((wrong.array() == 2.0).all());
}

}  // namespace
}  // namespace conga
