// The install test's program: uses only the installed <conga/algebra.hpp>. It composes two
// motors, moves a point with the composition and compares the result with the same motion done
// by hand (rotation matrices and vectors), returning non-zero on any mismatch.
#include <array>
#include <cmath>
#include <conga/algebra.hpp>
#include <cstdio>
#include <numbers>

int main() {
  const double quarter_turn = std::numbers::pi / 2;
  // M1: a quarter turn about z, then a shift by (1, 0, 0).
  // M2: a quarter turn about x, then a shift by (0, 2, 0).
  const conga::Motor<double> M1 = conga::motor<double>({0, 0, 1}, quarter_turn, {1, 0, 0});
  const conga::Motor<double> M2 = conga::motor<double>({1, 0, 0}, quarter_turn, {0, 2, 0});
  const conga::Motor<double> M = M1 * M2;  // M2 acts first

  const conga::Point<double> X = conga::apply(M, conga::point(1.0, 2.0, 3.0));
  const std::array<double, 3> moved = conga::position(X);

  // By hand: (1, 2, 3) -Rx(90°)-> (1, -3, 2) -+(0, 2, 0)-> (1, -1, 2)
  //                    -Rz(90°)-> (1, 1, 2)  -+(1, 0, 0)-> (2, 1, 2).
  const std::array<double, 3> expected = {2.0, 1.0, 2.0};
  double error = 0;
  for (int i = 0; i < 3; ++i) error = std::fmax(error, std::fabs(moved[i] - expected[i]));

  std::printf("conga install test: M1 M2 moves (1, 2, 3) to (%.12f, %.12f, %.12f), error %.3g\n",
              moved[0], moved[1], moved[2], error);
  if (!(error < 1e-12)) {
    std::fprintf(stderr, "conga install test: expected (2, 1, 2)\n");
    return 1;
  }
  return 0;
}
