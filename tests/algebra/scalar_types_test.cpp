// The algebra with float and with an autodiff scalar (ceres::Jet): it compiles, agrees with
// double, and the Jet derivatives are exact.
#include <ceres/jet.h>
#include <gtest/gtest.h>

#include "test_util.hpp"

namespace conga {
namespace {

// Explicit instantiations: every member of these types must compile for each scalar.
}  // namespace
template class Multivector<float, masks::motor>;
template class Multivector<ceres::Jet<double, 2>, masks::motor>;
template class Multivector<ceres::Jet<double, 2>, masks::circle>;
namespace {

TEST(ScalarTypes, FloatAgreesWithDouble) {
  const Motor<float> Mf = motor(rotor(0.f, 1.f, 1.f, 0.7f), 0.1f, 0.2f, 0.3f);
  const Motor<double> Md = motor(rotor(0.0, 1.0, 1.0, 0.7), 0.1, 0.2, 0.3);
  const auto pf = position(apply(Mf, point(1.f, 2.f, 3.f)));
  const auto pd = position(apply(Md, point(1.0, 2.0, 3.0)));
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(pf[i], pd[i], 1e-5);
}

TEST(ScalarTypes, JetDerivativesOfAMovedPoint) {
  using J = ceres::Jet<double, 2>;
  // d/dθ and d/dtx of R(z, θ) T(tx) applied to (1, 0, 0).
  const J theta(0.4, 0), tx(0.3, 1);
  const Motor<J> M = Motor<J>(rotor(J(0), J(0), J(1), theta)) * translator(tx, J(0), J(0));
  const auto p = position(apply(M, point(J(1), J(0), J(0))));
  // p = Rz(θ)(1 + tx, 0, 0)
  EXPECT_NEAR(p[0].a, std::cos(0.4) * 1.3, 1e-15);
  EXPECT_NEAR(p[0].v[0], -std::sin(0.4) * 1.3, 1e-14);
  EXPECT_NEAR(p[1].v[0], std::cos(0.4) * 1.3, 1e-14);
  EXPECT_NEAR(p[0].v[1], std::cos(0.4), 1e-14);
  EXPECT_NEAR(p[1].v[1], std::sin(0.4), 1e-14);
}

TEST(ScalarTypes, JetThroughCircleReaders) {
  using J = ceres::Jet<double, 1>;
  const J r(0.5, 0);
  const Circle<J> C = circle(std::array{J(1), J(2), J(3)}, std::array{J(0), J(0), J(1)}, r);
  const J radius = circle_radius(C);
  EXPECT_NEAR(radius.a, 0.5, 1e-14);
  EXPECT_NEAR(radius.v[0], 1.0, 1e-12);
}

}  // namespace
}  // namespace conga
