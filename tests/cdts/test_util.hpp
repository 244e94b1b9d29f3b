#pragma once
// Test helpers of the CDTS tests: random motors, small random serial chains with their own
// (deliberately naive, O(N²)) analytic Jacobian, configurations with a chosen relative rotation,
// and finite-difference wrappers. Nothing here uses the CDTS headers.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <vector>

#include "common/jacobian_tester.hpp"
#include "conga/algebra.hpp"
#include "conga/algebra/eigen.hpp"
#include "conga/cdts/types.hpp"

namespace conga::test {

inline constexpr double pi = 3.14159265358979323846;

inline Motor<double> random_unit_motor(std::mt19937& rng, double max_translation = 1.0) {
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> u(-max_translation, max_translation);
  std::uniform_real_distribution<double> a(-pi, pi);
  const Rotor<double> R = rotor(n(rng), n(rng), n(rng), a(rng));
  return motor(R, u(rng), u(rng), u(rng));
}

/// A serial chain M(q) = base · Π_i origin_i exp(q_i B_i) · tool, revolute or prismatic joints,
/// with a product-rule Jacobian (independent of conga's kinematics module).
struct RandomChain {
  Motor<double> base = identity_motor<double>();
  Motor<double> tool = identity_motor<double>();
  std::vector<Motor<double>> origins;
  std::vector<MotorBivector<double>> generators;

  static RandomChain make(std::mt19937& rng,
                          int joints,
                          bool with_prismatic = true,
                          double link_length = 0.3) {
    RandomChain c;
    c.base = random_unit_motor(rng, 0.5);
    c.tool = random_unit_motor(rng, 0.1);
    std::normal_distribution<double> n(0.0, 1.0);
    std::uniform_int_distribution<int> kind(0, 4);
    for (int i = 0; i < joints; ++i) {
      c.origins.push_back(random_unit_motor(rng, link_length));
      Eigen::Vector3d axis(n(rng), n(rng), n(rng));
      axis.normalize();
      MotorBivector<double> B;
      for (auto& b : B.c) b = 0.0;
      const bool prismatic = with_prismatic && kind(rng) == 0;
      for (int k = 0; k < 3; ++k) B[(prismatic ? 3 : 0) + k] = -0.5 * axis[k];
      c.generators.push_back(B);
    }
    return c;
  }

  [[nodiscard]] int joints() const { return static_cast<int>(origins.size()); }

  [[nodiscard]] Motor<double> joint_motion(int i, double q) const {
    MotorBivector<double> B = generators[static_cast<std::size_t>(i)];
    for (auto& b : B.c) b *= q;
    const bool prismatic = B[0] == 0.0 && B[1] == 0.0 && B[2] == 0.0;
    if (prismatic)
      return Motor<double>(Translator<double>{{1.0, B[3], B[4], B[5]}} * identity_motor<double>());
    const double angle = std::sqrt(B[0] * B[0] + B[1] * B[1] + B[2] * B[2]);
    const double s = angle > 0 ? std::sin(angle) / angle : 1.0;
    return Motor<double>{{std::cos(angle), s * B[0], s * B[1], s * B[2], 0, 0, 0, 0}};
  }

  template <int N>
  [[nodiscard]] cdts::ArmKinematics<double, N> evaluate(
      const Eigen::Matrix<double, N, 1>& q) const {
    cdts::ArmKinematics<double, N> out;
    const int n = joints();
    out.jacobian.resize(8, n);
    std::vector<Motor<double>> factors;
    for (int i = 0; i < n; ++i)
      factors.push_back(
          Motor<double>(origins[static_cast<std::size_t>(i)] * joint_motion(i, q[i])));
    Motor<double> M = base;
    for (int i = 0; i < n; ++i) M = Motor<double>(M * factors[static_cast<std::size_t>(i)]);
    out.motor = Motor<double>(M * tool);
    for (int j = 0; j < n; ++j) {
      Motor<double> D = base;
      for (int i = 0; i < n; ++i) {
        D = Motor<double>(D * factors[static_cast<std::size_t>(i)]);
        if (i == j)
          D = Motor<double>(
              D * generators[static_cast<std::size_t>(i)]);  // d/dq (O e^{qB}) = O e^{qB} B
      }
      D = Motor<double>(D * tool);
      for (int k = 0; k < 8; ++k) out.jacobian(k, j) = D[k];
    }
    return out;
  }
};

template <int N>
inline Eigen::Matrix<double, N, 1> random_configuration(std::mt19937& rng,
                                                        int n,
                                                        double range = pi) {
  std::uniform_real_distribution<double> u(-range, range);
  Eigen::Matrix<double, N, 1> q(n);
  for (int i = 0; i < n; ++i) q[i] = u(rng);
  return q;
}

template <class MV>
inline Eigen::VectorXd coefficients(const MV& x) {
  Eigen::VectorXd v(MV::size);
  for (int i = 0; i < MV::size; ++i) v[i] = x.c[static_cast<std::size_t>(i)];
  return v;
}

inline bool all_finite(const Eigen::MatrixXd& m) {
  return m.allFinite();
}

}  // namespace conga::test

namespace conga::test {

/// A relative motor with rotation angle `angle` about a random axis and a random translation.
inline Motor<double> relative_motor_with_angle(std::mt19937& rng, double angle) {
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  return motor(rotor(n(rng), n(rng), n(rng), angle), u(rng), u(rng), u(rng));
}

/// Changes c2's tool so that M̃2 M1 = M_r exactly at (q1, q2): M2 = M2_raw tool2, so
/// tool2 = M̃2_raw M1 M̃_r. The same motion with the sign flipped (−M_r) when `flip_sign`.
template <int N1, int N2>
inline void prescribe_relative_motor(const RandomChain& c1,
                                     const Eigen::Matrix<double, N1, 1>& q1,
                                     RandomChain& c2,
                                     const Eigen::Matrix<double, N2, 1>& q2,
                                     const Motor<double>& M_r) {
  c2.tool = identity_motor<double>();
  const Motor<double> M1 = c1.evaluate<N1>(q1).motor;
  const Motor<double> M2_raw = c2.evaluate<N2>(q2).motor;
  c2.tool = normalized(Motor<double>(reverse(M2_raw) * M1 * reverse(M_r)));
}

}  // namespace conga::test

namespace conga::test {

/// True when a and b have the same size and the same bits in every coefficient.
template <class A, class B>
inline bool same_bits(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return false;
  for (Eigen::Index j = 0; j < a.cols(); ++j)
    for (Eigen::Index i = 0; i < a.rows(); ++i)
      if (std::bit_cast<std::uint64_t>(double(a(i, j))) !=
          std::bit_cast<std::uint64_t>(double(b(i, j))))
        return false;
  return true;
}

/// same_bits, except that two NaNs match whatever their sign and payload: which NaN an operation
/// returns depends on which NaN operand the hardware propagates, so two compilations of the same
/// code (inlined here, precompiled in conga::precompiled there) may order the operands
/// differently. A NaN against a number is still a difference.
template <class A, class B>
inline bool same_bits_or_both_nan(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return false;
  for (Eigen::Index j = 0; j < a.cols(); ++j)
    for (Eigen::Index i = 0; i < a.rows(); ++i) {
      const double x = double(a(i, j)), y = double(b(i, j));
      if (std::isnan(x) || std::isnan(y)) {
        if (!(std::isnan(x) && std::isnan(y))) return false;
      } else if (std::bit_cast<std::uint64_t>(x) != std::bit_cast<std::uint64_t>(y)) {
        return false;
      }
    }
  return true;
}

/// Issue 15 (conventions §3): the block form of a Jacobian call, `call(J)` with J any Eigen
/// matrix or block, gives the pointer form's value and Jacobian bit for bit — in a matrix of the
/// exact type, in a fixed-size and in a run-time sized block of a bigger matrix at an unaligned
/// offset (every other coefficient left as it was), and in a dynamic matrix — and refuses a
/// block of the wrong run-time size (one column more, one row fewer) with std::invalid_argument
/// before writing anything.
template <class MV, int Rows, int Cols, class Call>
inline void expect_block_form_matches(const MV& value,
                                      const Eigen::Matrix<double, Rows, Cols>& J,
                                      Call&& call) {
  const auto same_value = [&](const MV& other) {
    for (int k = 0; k < MV::size; ++k)
      if (std::bit_cast<std::uint64_t>(other[k]) != std::bit_cast<std::uint64_t>(value[k]))
        return false;
    return true;
  };
  const Eigen::Index rows = J.rows(), cols = J.cols();
  constexpr double sentinel = -7.25;

  Eigen::Matrix<double, Rows, Cols> exact(rows, cols);
  EXPECT_TRUE(same_value(call(exact)));
  EXPECT_TRUE(same_bits(exact, J));

  Eigen::MatrixXd big = Eigen::MatrixXd::Constant(rows + 3, cols + 5, sentinel);
  EXPECT_TRUE(same_value(call(big.block(1, 2, rows, cols))));
  EXPECT_TRUE(same_bits(big.block(1, 2, rows, cols), J));
  big.block(1, 2, rows, cols).setConstant(sentinel);
  EXPECT_TRUE((big.array() == sentinel).all()) << "written outside the block";

  if constexpr (Cols != Eigen::Dynamic) {
    Eigen::Matrix<double, Rows + 3, Cols + 5> fixed_big;
    fixed_big.setConstant(sentinel);
    EXPECT_TRUE(same_value(call(fixed_big.template block<Rows, Cols>(3, 1))));
    EXPECT_TRUE(same_bits(fixed_big.template block<Rows, Cols>(3, 1), J));
    fixed_big.template block<Rows, Cols>(3, 1).setConstant(sentinel);
    EXPECT_TRUE((fixed_big.array() == sentinel).all()) << "written outside the block";
  }

  Eigen::MatrixXd dynamic(rows, cols);
  EXPECT_TRUE(same_value(call(dynamic)));
  EXPECT_TRUE(same_bits(dynamic, J));

  Eigen::MatrixXd wrong = Eigen::MatrixXd::Constant(rows + 1, cols + 1, sentinel);
  EXPECT_THROW((void)call(wrong.topLeftCorner(rows, cols + 1)), std::invalid_argument);
  EXPECT_THROW((void)call(wrong.topLeftCorner(rows - 1, cols)), std::invalid_argument);
  EXPECT_TRUE((wrong.array() == sentinel).all()) << "written before the size check";
}

}  // namespace conga::test
