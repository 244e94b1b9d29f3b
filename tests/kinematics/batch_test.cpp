// Tests of conga/kinematics/batch.hpp (ChainBatch) and conga/common/lanes.hpp: every row of a
// batch against the single call on that row, at many random configurations, for the Panda and a
// random 6-joint chain with prismatic joints and tilted axes, with 2, 4 and 8 lanes and the
// build's native width; the lanes' sin/cos fallback and the packs-to-rows transpose on their own.
#include "conga/kinematics/batch.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "conga/common/detail/lanes_transpose.hpp"
#include "conga/common/lanes.hpp"
#include "conga/robots/franka_panda.hpp"
#include "test_chains.hpp"

namespace conga {
namespace {

// How far a packed row may be from the single call. Lane k makes the single call's operations
// on row k; rounding differs only where the compiler fuses a·b + c in one of the two and not in
// the other (FMA contraction), and in the summation order of the 6-term products of ∂M/∂q, each
// moving an intermediate by about an ulp. Every entry goes through at most about 64 roundings
// (N joint products of up to 8 terms, the joint screw, the Jacobian product) of quantities of
// size ≤ ~1 (unit motors, reaches of about 1 m): 64 ulps of max(1, |value|).
constexpr double kUlps = 64;

double bound(double reference) {
  return kUlps * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(reference));
}

/// Rows inside the limits, and for revolute joints some far outside them (the sin/cos range
/// reduction) and two beyond the sin/cos kernel's 1e5 cut-off (the library's fallback).
/// Prismatic joints stay inside: metres of 1e5 would make the bound's scale meaningless.
template <int N>
std::vector<double> configurations(const Chain<double, N>& chain, int rows, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<double> Q(static_cast<std::size_t>(rows * N));
  const auto lo = chain.lower_limits(), hi = chain.upper_limits();
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < N; ++j) {
      std::uniform_real_distribution<double> inside(lo[j], hi[j]), outside(-40.0, 40.0),
          huge(1e5, 3e5);
      const bool revolute = chain.joint(j).type == JointType::revolute;
      Q[static_cast<std::size_t>(i * N + j)] = !revolute               ? inside(rng)
                                               : i % 10 == 3           ? outside(rng)
                                               : (i == 7) || (i == 12) ? huge(rng)
                                                                       : inside(rng);
    }
  return Q;
}

/// Runs all three kinds of batch over rows [begin, end) and compares each with the single call.
/// Without FMA (no -mfma, no -march with it) the motors and geometric Jacobians are also bit
/// for bit the single call's.
template <int N, int W>
void expect_rows_match(const Chain<double, N>& chain,
                       const std::vector<double>& Q,
                       int begin,
                       int end) {
  const ChainBatch<N, W> batch(chain);
  const int rows = static_cast<int>(Q.size()) / N;
  std::vector<double> motors(static_cast<std::size_t>(8 * rows), -7.0);
  std::vector<double> J_m(static_cast<std::size_t>(8 * N * rows), -7.0);
  std::vector<double> G(static_cast<std::size_t>(6 * N * rows), -7.0);
  const auto b = static_cast<std::size_t>(begin), e = static_cast<std::size_t>(end);
  for (const JacobianFrame frame : {JacobianFrame::world_aligned, JacobianFrame::body}) {
    std::vector<double> fk_motors(motors.size(), -7.0), geometric_motors(motors.size(), -7.0);
    batch.end_effector(Q.data(), b, e, fk_motors.data());
    batch.end_effector(Q.data(), b, e, motors.data(), J_m.data());
    batch.end_effector(Q.data(), b, e, geometric_motors.data(), G.data(), frame);
    for (int i = 0; i < rows; ++i) {
      const bool inside = i >= begin && i < end;
      const Eigen::Map<const Eigen::Matrix<double, N, 1>> q(&Q[static_cast<std::size_t>(i * N)]);
      Eigen::Matrix<double, 8, N> Jm;
      Eigen::Matrix<double, 6, N> Jg;
      const Motor<double> M = chain.end_effector(q, &Jm);
      const Motor<double> Mg = chain.end_effector(q, &Jg, frame);
      for (int c = 0; c < 8; ++c) {
        const auto at = static_cast<std::size_t>(8 * i + c);
        if (!inside) {  // rows outside [begin, end) are not written
          ASSERT_EQ(motors[at], -7.0);
          ASSERT_EQ(fk_motors[at], -7.0);
          continue;
        }
        ASSERT_NEAR(fk_motors[at], M[c], bound(M[c])) << "row " << i;
        ASSERT_NEAR(motors[at], M[c], bound(M[c])) << "row " << i;
        ASSERT_NEAR(geometric_motors[at], Mg[c], bound(Mg[c])) << "row " << i;
#if !defined(__FMA__)
        ASSERT_EQ(fk_motors[at], M[c]) << "row " << i;
        ASSERT_EQ(geometric_motors[at], Mg[c]) << "row " << i;
#endif
      }
      if (!inside) continue;
      for (int r = 0; r < 8; ++r)
        for (int j = 0; j < N; ++j)
          ASSERT_NEAR(J_m[static_cast<std::size_t>((i * 8 + r) * N + j)], Jm(r, j), bound(Jm(r, j)))
              << "row " << i << " dM/dq(" << r << ", " << j << ")";
      for (int r = 0; r < 6; ++r)
        for (int j = 0; j < N; ++j) {
          const double got = G[static_cast<std::size_t>((i * 6 + r) * N + j)];
          ASSERT_NEAR(got, Jg(r, j), bound(Jg(r, j)))
              << "row " << i << " J_twist(" << r << ", " << j << ")";
#if !defined(__FMA__)
          ASSERT_EQ(got, Jg(r, j)) << "row " << i << " J_twist(" << r << ", " << j << ")";
#endif
        }
    }
  }
}

TEST(ChainBatch, PandaRowsMatchTheSingleCalls) {
  const Chain<double, 7> panda = robots::franka_panda<double>();
  const std::vector<double> Q = configurations(panda, 2003, 11);
  expect_rows_match<7, 4>(panda, Q, 0, 2003);  // 500 packs and 3 single rows
  expect_rows_match<7, 2>(panda, Q, 0, 2003);
  expect_rows_match<7, 8>(panda, Q, 0, 2003);
}

TEST(ChainBatch, SixJointChainWithPrismaticJointsAndTiltedAxes) {
  const Chain<double, 6> chain(test::random_six_joint_definition(5));
  const std::vector<double> Q = configurations(chain, 1001, 12);
  expect_rows_match<6, 4>(chain, Q, 0, 1001);
  expect_rows_match<6, 2>(chain, Q, 0, 1001);
  expect_rows_match<6, 8>(chain, Q, 0, 1001);  // 125 packs and 1 single row
}

TEST(ChainBatch, DefaultWidthIsTheNativeOne) {
  static_assert(ChainBatch<7>::lanes == native_lanes);
  static_assert(native_lanes == 2 || native_lanes == 4 || native_lanes == 8);
  const Chain<double, 7> panda = robots::franka_panda<double>();
  const std::vector<double> Q = configurations(panda, 203, 14);
  expect_rows_match<7, native_lanes>(panda, Q, 1, 203);
}

TEST(ChainBatch, WritesOnlyTheRowsItIsGiven) {
  const Chain<double, 7> panda = robots::franka_panda<double>();
  const std::vector<double> Q = configurations(panda, 40, 13);
  expect_rows_match<7, 4>(panda, Q, 5, 31);  // unaligned start, 6 packs and 2 single rows
  expect_rows_match<7, 4>(panda, Q, 9, 12);  // fewer rows than lanes: single calls only
  expect_rows_match<7, 4>(panda, Q, 17, 17);
}

TEST(Lanes, SinCosEqualTheScalarKernelInEveryLane) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-60.0, 60.0);
  const double specials[] = {0.0,
                             -0.0,
                             1e5,
                             -1e5,
                             1.5e5,
                             std::numeric_limits<double>::infinity(),
                             std::numeric_limits<double>::quiet_NaN(),
                             std::numeric_limits<double>::denorm_min()};
  for (int round = 0; round < 20000; ++round) {
    Lanes<4> x;
    for (int k = 0; k < 4; ++k) x[k] = round < 2 ? specials[4 * round + k] : u(rng);
    Lanes<4> s, c;
    detail::sincos(x, s, c);
    for (int k = 0; k < 4; ++k) {
      double s1, c1;
      detail::sincos(x[k], s1, c1);
      if (std::isnan(s1)) {
        EXPECT_TRUE(std::isnan(s[k]) && std::isnan(c[k])) << x[k];
        continue;
      }
      ASSERT_EQ(s[k], s1) << x[k];
      ASSERT_EQ(c[k], c1) << x[k];
      ASSERT_EQ(std::signbit(s[k]), std::signbit(s1)) << x[k];
    }
  }
}

/// Every lane of a pack against the scalar kernel, with one out-of-range value (the library's
/// fallback) at each lane in turn and the others in range: the pack's range test is one vector
/// comparison, so a single lane must still take the fallback and leave its neighbours alone.
template <int W>
void expect_sincos_lanes_with_one_out_of_range() {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-60.0, 60.0);
  const double outside[] = {1.5e5, -2.5e5, std::numeric_limits<double>::infinity(),
                            std::numeric_limits<double>::quiet_NaN()};
  for (int bad = -1; bad < W; ++bad)
    for (const double x_bad : outside) {
      Lanes<W> x;
      for (int k = 0; k < W; ++k) x[k] = k == bad ? x_bad : u(rng);
      Lanes<W> s, c;
      detail::sincos(x, s, c);
      for (int k = 0; k < W; ++k) {
        double s1, c1;
        detail::sincos(x[k], s1, c1);
        if (std::isnan(s1)) {
          EXPECT_TRUE(std::isnan(s[k]) && std::isnan(c[k])) << x[k];
          continue;
        }
        ASSERT_EQ(s[k], s1) << "lane " << k << " of " << W << ", x = " << x[k];
        ASSERT_EQ(c[k], c1) << "lane " << k << " of " << W << ", x = " << x[k];
      }
    }
}

TEST(Lanes, SinCosFallBackLaneByLane) {
  expect_sincos_lanes_with_one_out_of_range<2>();
  expect_sincos_lanes_with_one_out_of_range<4>();
  expect_sincos_lanes_with_one_out_of_range<8>();
}

/// store_rows: out[k · Count + m] = pack m, lane k, for whole blocks and a remainder.
template <int W, int Count>
void expect_store_rows_transposes() {
  std::vector<Lanes<W>> packs(Count);
  for (int m = 0; m < Count; ++m)
    for (int k = 0; k < W; ++k) packs[static_cast<std::size_t>(m)][k] = 1000.0 * k + m;
  std::vector<double> out(static_cast<std::size_t>(W * Count + 1), -7.0);
  detail::store_rows<W, Count>(
      [&](int m) -> const Lanes<W>& { return packs[static_cast<std::size_t>(m)]; }, out.data());
  for (int k = 0; k < W; ++k)
    for (int m = 0; m < Count; ++m)
      ASSERT_EQ(out[static_cast<std::size_t>(k * Count + m)], 1000.0 * k + m)
          << "W " << W << ", Count " << Count << ", row " << k << ", quantity " << m;
  EXPECT_EQ(out.back(), -7.0);  // nothing written past the W rows
}

TEST(Lanes, StoreRowsTransposesBlocksAndRemainders) {
  expect_store_rows_transposes<2, 8>();
  expect_store_rows_transposes<2, 7>();
  expect_store_rows_transposes<4, 8>();
  expect_store_rows_transposes<4, 42>();
  expect_store_rows_transposes<4, 3>();
  expect_store_rows_transposes<8, 8>();
  expect_store_rows_transposes<8, 42>();
  expect_store_rows_transposes<8, 56>();
  expect_store_rows_transposes<8, 5>();
}

TEST(Lanes, ArithmeticIsLaneByLane) {
  Lanes<4> a, b;
  for (int k = 0; k < 4; ++k) {
    a[k] = 1.5 + k;
    b[k] = -0.25 * (k + 1);
  }
  const Lanes<4> sum = a + b, difference = a - b, product = a * b, quotient = a / b, negated = -a,
                 root = sqrt(a), scaled = Lanes<4>(2.0) * a;
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(sum[k], a[k] + b[k]);
    EXPECT_EQ(difference[k], a[k] - b[k]);
    EXPECT_EQ(product[k], a[k] * b[k]);
    EXPECT_EQ(quotient[k], a[k] / b[k]);
    EXPECT_EQ(negated[k], -a[k]);
    EXPECT_EQ(root[k], std::sqrt(a[k]));
    EXPECT_EQ(scaled[k], 2.0 * a[k]);
  }
  EXPECT_TRUE(Lanes<4>(3.0) == Lanes<4>(3.0));
  EXPECT_FALSE(a == Lanes<4>(1.5));  // equal in lane 0 only
  EXPECT_EQ(detail::value_of(a), 1.5);
}

}  // namespace
}  // namespace conga
