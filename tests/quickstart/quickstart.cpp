// The README quickstart, verbatim between the markers; the test checks what it prints about.
// [quickstart]
#include <cmath>
#include <conga/algebra.hpp>
#include <cstdio>

int main() {
  using namespace conga;
  // A motor: rotate 90° about z, then translate by (1, 0, 0.5).
  const Motor<double> M = motor(rotor(0.0, 0.0, 1.0, 1.5707963267948966), 1.0, 0.0, 0.5);

  // Move a point, a line and a circle: each keeps its type.
  const Point<double> X = apply(M, point(1.0, 0.0, 0.0));
  const Line<double> L = apply(M, line(std::array{0.0, 0.0, 0.0}, std::array{1.0, 0.0, 0.0}));
  const Circle<double> C =
      apply(M, circle(std::array{0.0, 0.0, 0.0}, std::array{0.0, 0.0, 1.0}, 0.2));

  // Compose two motors (the right one acts first) and take the logarithm.
  const Motor<double> M2 = M * translator(0.0, 0.0, 1.0);
  const MotorBivector<double> B = log(M2);

  const auto x = position(X);
  const auto d = direction(L);
  const auto c = circle_center(C);
  std::printf("point  -> (%.3f, %.3f, %.3f)\n", x[0], x[1], x[2]);
  std::printf("line direction -> (%.3f, %.3f, %.3f)\n", d[0], d[1], d[2]);
  std::printf("circle centre -> (%.3f, %.3f, %.3f), radius %.3f\n", c[0], c[1], c[2],
              circle_radius(C));
  std::printf("log(M2) = %.4f e23 %+.4f e31 %+.4f e12 %+.4f e1inf %+.4f e2inf %+.4f e3inf\n", B[0],
              B[1], B[2], B[3], B[4], B[5]);
  const Motor<double> back = exp(B);
  std::printf("exp(log(M2)) == M2: %s\n", std::abs(back[7] - M2[7]) < 1e-12 ? "yes" : "no");
}
// [quickstart]
