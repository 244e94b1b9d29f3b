// Placeholder until <conga/algebra.hpp> lands: checks only that the installed headers and
// Eigen are reachable through conga::conga.
#include <Eigen/Core>
#include <cstdio>

int main() {
  const Eigen::Vector3d v(1.0, 2.0, 3.0);
  std::printf("conga install test: |v|^2 = %g\n", v.squaredNorm());
  return v.squaredNorm() == 14.0 ? 0 : 1;
}
