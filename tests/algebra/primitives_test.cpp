// Constructors and readers of the named primitives, and motors acting on each of them compared
// with the same rigid motion applied by an Eigen 4x4 matrix to the defining points.
#include <gtest/gtest.h>

#include "conga/algebra/eigen.hpp"
#include "test_util.hpp"

namespace conga {
namespace {

using Vec3 = Eigen::Vector3d;
Vec3 v3(const std::array<double, 3>& a) {
  return {a[0], a[1], a[2]};
}
std::array<double, 3> arr(const Vec3& v) {
  return {v[0], v[1], v[2]};
}

TEST(Point, NullAndDistance) {
  std::mt19937 rng(1);
  for (int t = 0; t < 100; ++t) {
    const auto a = test::random_vector3(rng, 3.0), b = test::random_vector3(rng, 3.0);
    const auto A = point(a), B = point(b);
    EXPECT_NEAR(scalar_product(A, A), 0.0, 1e-13);
    EXPECT_NEAR(scalar_product(A, B), -0.5 * (v3(a) - v3(b)).squaredNorm(), 1e-12);
    const auto back = position(A);
    for (int i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(back[i], a[i]);
    const Point<double> scaled = 3.0 * A;
    EXPECT_NEAR(position(scaled)[1], a[1], 1e-15);
  }
}

TEST(PointPair, PointsComeBackInOrder) {
  std::mt19937 rng(2);
  for (int t = 0; t < 100; ++t) {
    const auto a = test::random_vector3(rng, 2.0), b = test::random_vector3(rng, 2.0);
    const auto [A, B] = points(point_pair(point(a), point(b)));
    EXPECT_LT((v3(position(A)) - v3(a)).norm(), 1e-10);
    EXPECT_LT((v3(position(B)) - v3(b)).norm(), 1e-10);
  }
}

TEST(Line, DirectionAndSupportPoint) {
  const Line<double> L = line(std::array{1.0, 2.0, 3.0}, std::array{0.0, 0.0, 2.0});
  const auto d = direction(L);
  EXPECT_NEAR(d[2], 1.0, 1e-15);
  const auto p = closest_point_to_origin(L);
  EXPECT_NEAR(p[0], 1.0, 1e-15);
  EXPECT_NEAR(p[1], 2.0, 1e-15);
  EXPECT_NEAR(p[2], 0.0, 1e-15);
  // Through two points: same line up to weight.
  const Line<double> L2 = line(point(1.0, 2.0, -1.0), point(1.0, 2.0, 5.0));
  EXPECT_NEAR(closest_point_to_origin(L2)[1], 2.0, 1e-14);
  // A point on the line satisfies X ∧ L = 0.
  const Sphere<double> zero = point(1.0, 2.0, 7.0) ^ L;
  for (double c : zero.c) EXPECT_NEAR(c, 0.0, 1e-12);
}

TEST(Circle, CenterRadiusNormal) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> r(0.1, 2.0);
  for (int t = 0; t < 100; ++t) {
    const auto c = test::random_vector3(rng, 2.0);
    Vec3 n = v3(test::random_vector3(rng));
    n.normalize();
    const double radius = r(rng);
    const Circle<double> C = circle(c, arr(n), radius);
    EXPECT_LT((v3(circle_center(C)) - v3(c)).norm(), 1e-10);
    EXPECT_NEAR(circle_radius(C), radius, 1e-10);
    EXPECT_LT((v3(circle_normal(C)) - n).norm(), 1e-10);
  }
}

TEST(Plane, NormalAndDistance) {
  const auto eq = plane_equation(plane(std::array{0.0, 3.0, 4.0}, 2.0));
  EXPECT_NEAR(eq.normal[1], 0.6, 1e-15);
  EXPECT_NEAR(eq.normal[2], 0.8, 1e-15);
  EXPECT_NEAR(eq.distance, 0.4, 1e-15);
  // Three points on z = 3.
  const auto eq2 =
      plane_equation(plane(point(0.0, 0.0, 3.0), point(1.0, 0.0, 3.0), point(0.0, 1.0, 3.0)));
  EXPECT_NEAR(std::abs(eq2.normal[2]), 1.0, 1e-15);
  EXPECT_NEAR(eq2.distance * eq2.normal[2], 3.0, 1e-14);
}

TEST(Primitives, DirectionsOfAnyFiniteLengthAreNormalised) {
  // Issue 17 (the class of normalized/rotor): a plane normal, circle normal or line direction of
  // length 1e200 overflowed when squared (1e-200: underflowed to 0).
  for (const double s : {1e-200, 1e200}) {
    const auto eq = plane_equation(plane(std::array{0.0, 3.0 * s, 4.0 * s}, 2.0 * s));
    EXPECT_NEAR(eq.normal[1], 0.6, 1e-15) << s;
    EXPECT_NEAR(eq.normal[2], 0.8, 1e-15) << s;
    EXPECT_NEAR(eq.distance, 0.4, 1e-15) << s;
    const Circle<double> C =
        circle(std::array{0.1, 0.2, 0.3}, std::array{0.0, 3.0 * s, 4.0 * s}, 0.5);
    EXPECT_NEAR(circle_radius(C), 0.5, 1e-12) << s;
    EXPECT_LT((v3(circle_normal(C)) - Vec3(0.0, 0.6, 0.8)).norm(), 1e-12) << s;
  }
  const Line<double> L = line(std::array{0.0, 0.0, 0.0}, std::array{0.0, 3e-160, 4e-160});
  const auto d = direction(L);
  EXPECT_NEAR(d[1], 0.6, 1e-15);
  EXPECT_NEAR(d[2], 0.8, 1e-15);
}

TEST(Sphere, CenterAndRadius) {
  const auto s = sphere_parameters(sphere(std::array{1.0, -2.0, 0.5}, 0.7));
  EXPECT_NEAR(s.center[0], 1.0, 1e-14);
  EXPECT_NEAR(s.center[1], -2.0, 1e-14);
  EXPECT_NEAR(s.radius, 0.7, 1e-14);
  const auto s4 = sphere_parameters(sphere(point(3.0, 2.0, 3.0), point(1.0, 4.0, 3.0),
                                           point(-1.0, 2.0, 3.0), point(1.0, 2.0, 5.0)));
  EXPECT_NEAR(s4.center[1], 2.0, 1e-13);
  EXPECT_NEAR(s4.radius, 2.0, 1e-13);
}

// apply(M, primitive) equals the primitive built from the Eigen-transformed defining points.
class MotorAction : public ::testing::Test {
 protected:
  std::mt19937 rng{4};
  template <class F>
  void for_random_motions(F check) {
    for (int t = 0; t < 100; ++t) {
      const Motor<double> M = test::random_motor(rng);
      const Eigen::Isometry3d H = to_isometry(M);
      std::array<Point<double>, 4> X, Y;
      for (int i = 0; i < 4; ++i) {
        const auto p = test::random_vector3(rng, 2.0);
        X[static_cast<std::size_t>(i)] = point(p);
        Y[static_cast<std::size_t>(i)] = point(Vec3(H * v3(p)));
      }
      check(M, X, Y);
    }
  }
};

template <class A, class B>
void expect_proportional_equal(const A& moved, const B& expected, double tol) {
  // Outer-product primitives built from points are equal, not just proportional, when built from
  // normalised points; compare coefficient by coefficient.
  static_assert(A::mask == B::mask);
  for (int i = 0; i < A::size; ++i)
    EXPECT_NEAR(moved[i], expected[i], tol * (1 + std::abs(expected[i])));
}

TEST_F(MotorAction, Points) {
  for_random_motions([](auto& M, auto& X, auto& Y) {
    const Point<double> moved = apply(M, X[0]);
    expect_proportional_equal(moved, Y[0], 1e-12);
  });
}
TEST_F(MotorAction, PointPairs) {
  for_random_motions([](auto& M, auto& X, auto& Y) {
    const PointPair<double> moved = apply(M, point_pair(X[0], X[1]));
    expect_proportional_equal(moved, point_pair(Y[0], Y[1]), 1e-11);
  });
}
TEST_F(MotorAction, Lines) {
  for_random_motions([](auto& M, auto& X, auto& Y) {
    const Line<double> moved = apply(M, line(X[0], X[1]));  // the result type is a Line
    expect_proportional_equal(moved, line(Y[0], Y[1]), 1e-11);
  });
}
TEST_F(MotorAction, Circles) {
  for_random_motions([](auto& M, auto& X, auto& Y) {
    const Circle<double> moved = apply(M, circle(X[0], X[1], X[2]));
    expect_proportional_equal(moved, circle(Y[0], Y[1], Y[2]), 1e-10);
  });
}
TEST_F(MotorAction, Planes) {
  for_random_motions([](auto& M, auto& X, auto& Y) {
    const Plane<double> moved = apply(M, plane(X[0], X[1], X[2]));
    expect_proportional_equal(moved, plane(Y[0], Y[1], Y[2]), 1e-10);
  });
}
TEST_F(MotorAction, Spheres) {
  for_random_motions([](auto& M, auto& X, auto& Y) {
    const Sphere<double> moved = apply(M, sphere(X[0], X[1], X[2], X[3]));
    expect_proportional_equal(moved, sphere(Y[0], Y[1], Y[2], Y[3]), 1e-9);
  });
}

}  // namespace
}  // namespace conga
