// Tests of conga/kinematics/motor_parts.hpp against the algebra's Eigen interop.
#include "conga/kinematics/motor_parts.hpp"

#include <gtest/gtest.h>

#include <random>

#include "conga/algebra/eigen.hpp"
#include "conga/common/detail/scalar.hpp"

namespace conga {
namespace {

TEST(MotorParts, RotationAndTranslationMatchToIsometry) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 100; ++i) {
    const Motor<double> M =
        motor(rotor(u(rng), u(rng), u(rng), 3 * u(rng)), u(rng), u(rng), u(rng));
    const Eigen::Isometry3d X = to_isometry(M);
    EXPECT_LT((conga::detail::rotation_of(M) - X.linear()).norm(), 1e-15);
    EXPECT_LT((conga::detail::translation_of(M) - X.translation()).norm(), 1e-15);
    const Rotor<double> R = rotor_part(M);
    EXPECT_EQ(as_eigen(conga::detail::motor_from(R)).head<4>(), as_eigen(R));
  }
}

TEST(MotorParts, ValueOfArithmetic) {
  EXPECT_EQ(conga::detail::value_of(2.5f), 2.5);
  EXPECT_EQ(conga::detail::value_of(3), 3.0);
}

}  // namespace
}  // namespace conga
