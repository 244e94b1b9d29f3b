#pragma once
#include <random>

#include "conga/algebra.hpp"
#include "reference_algebra.hpp"

namespace conga::test {

/// A multivector's coefficients embedded in the 32 blades.
template <class MV>
Dense32 to_dense(const MV& x) {
  Dense32 d = Dense32::Zero();
  for (int i = 0; i < 32; ++i) d[i] = x.coefficient(i);
  return d;
}

template <class MV>
MV random_multivector(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  MV x;
  for (auto& c : x.c) c = u(rng);
  return x;
}

inline std::array<double, 3> random_vector3(std::mt19937& rng, double scale = 1.0) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return {u(rng), u(rng), u(rng)};
}

inline Motor<double> random_motor(std::mt19937& rng) {
  std::uniform_real_distribution<double> angle(-3.1, 3.1);
  return motor(random_vector3(rng), angle(rng), random_vector3(rng, 2.0));
}

inline double max_abs_diff(const Dense32& a, const Dense32& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

}  // namespace conga::test
