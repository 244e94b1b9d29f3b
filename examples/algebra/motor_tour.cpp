// A tour of the algebra: points, a motor, primitives moved by it, and the two logarithms.
// Run it to see what conformal geometric algebra does with rigid motions.
#include <cmath>
#include <conga/algebra.hpp>
#include <cstdio>

using namespace conga;

// Round-off such as -1e-17 would print as "-0.000"; show it as 0.
static double tidy(double x) {
  return std::abs(x) < 5e-7 ? 0.0 : x;
}

static void show(const char* what, const std::array<double, 3>& p) {
  std::printf("  %-34s (%7.3f, %7.3f, %7.3f)\n", what, tidy(p[0]), tidy(p[1]), tidy(p[2]));
}

int main() {
  std::printf("conga: conformal geometric algebra for robotics\n\n");

  const auto a = point(1.0, 0.0, 0.0), b = point(0.0, 2.0, 0.0);
  std::printf("Points are null vectors and their inner product is a distance:\n");
  std::printf("  a.a = %.3f, a.b = %.3f = -|a-b|^2/2\n\n", scalar_product(a, a),
              scalar_product(a, b));

  const double quarter_turn = 1.5707963267948966;
  const Motor<double> M = motor(rotor(0.0, 0.0, 1.0, quarter_turn), 0.5, 0.0, 1.0);
  std::printf("A motor M: a quarter turn about z, then a shift by (0.5, 0, 1).\n");
  std::printf("  its 8 coefficients {1, e23, e31, e12, e1inf, e2inf, e3inf, e123inf}:\n  ");
  for (double c : M.c) std::printf("% .4f ", tidy(c));
  std::printf("\n\nM moves every primitive by the same sandwich M X ~M, and keeps its type:\n");
  show("point a ->", position(apply(M, a)));
  const Line<double> L = apply(M, line(a, b));
  show("line through a and b, direction ->", direction(L));
  const Circle<double> C =
      apply(M, circle(std::array{0.0, 0.0, 0.0}, std::array{1.0, 0.0, 0.0}, 0.5));
  show("circle (r 0.5, normal x), centre ->", circle_center(C));
  show("                           normal ->", circle_normal(C));
  const auto s = sphere_parameters(apply(M, sphere(std::array{0.0, 0.0, 0.0}, 2.0)));
  show("sphere of radius 2, centre ->", s.center);

  std::printf("\nTwo logarithms of M:\n");
  const MotorBivector<double> screw = log(M), chart = log_decoupled(M);
  std::printf("  screw     log M = ");
  for (double c : screw.c) std::printf("% .4f ", tidy(c));
  std::printf("\n  decoupled log M = ");
  for (double c : chart.c) std::printf("% .4f ", tidy(c));
  const Motor<double> half = exp(MotorBivector<double>(0.5 * screw));
  const Motor<double> twice = half * half;
  std::printf("\n  exp(log(M)/2)^2 equals M: %s\n",
              std::abs(twice[4] - M[4]) + std::abs(twice[7] - M[7]) < 1e-12 ? "yes" : "no");
  show("half the screw moves a to", position(apply(half, a)));
  show("half the decoupled chart moves a to",
       position(apply(exp_decoupled(MotorBivector<double>(0.5 * chart)), a)));
  return 0;
}
