// The translation unit whose compile time scripts/measure_compile_time.sh reports (issue: at most
// 1.5 s with g++ -O2). It does what a typical user file does: includes the algebra umbrella,
// composes two motors and moves a point. Keep it this small; it measures the headers, not this.
#include <array>
#include <conga/algebra.hpp>
#include <cstdio>

int main(int argc, char**) {
  const double angle = 0.1 * argc;  // depends on input, so nothing folds away at compile time
  const conga::Motor<double> M1 = conga::motor<double>({0, 0, 1}, angle, {1, 0, 0});
  const conga::Motor<double> M2 = conga::motor<double>({1, 0, 0}, 2 * angle, {0, 2, 0});
  const conga::Motor<double> M = M1 * M2;
  const conga::Point<double> X = conga::apply(M, conga::point(1.0, 2.0, 3.0));
  const std::array<double, 3> x = conga::position(X);
  std::printf("%g %g %g\n", x[0], x[1], x[2]);
  return 0;
}
