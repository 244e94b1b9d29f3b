#pragma once
// Shared checks for the CDTS residual types: value + Jacobian through the solver-facing call,
// against central differences of the value, with fixed-size and dynamic output matrices.
#include <gtest/gtest.h>

#include "conga/cdts/residual.hpp"
#include "panda_rig.hpp"

namespace conga::test {

/// Evaluates `residual` at q through its call operator (r, J as the solver passes them: Eigen::Ref
/// to a dynamic-row block) and checks J against central differences. Returns the value.
template <class Residual, class Q>
Eigen::VectorXd expect_residual_jacobian(const Residual& residual,
                                         const Q& q,
                                         const std::string& what,
                                         double tol = 1e-7) {
  constexpr int N = Residual::joints_at_compile_time;
  const int rows = residual.rows();
  Eigen::VectorXd r(rows), r_value_only(rows);
  Eigen::Matrix<double, Eigen::Dynamic, N> J(rows, q.size());
  Eigen::Ref<Eigen::VectorXd> r_ref(r);
  Eigen::Ref<Eigen::Matrix<double, Eigen::Dynamic, N>> J_ref(J);
  EXPECT_TRUE(residual(q, r_ref, &J_ref)) << what << ": non-finite value or Jacobian";
  Eigen::Ref<Eigen::VectorXd> r2(r_value_only);
  EXPECT_TRUE(residual(q, r2, static_cast<decltype(J_ref)*>(nullptr)));
  EXPECT_EQ((r - r_value_only).cwiseAbs().maxCoeff(), 0.0) << what << ": value-only call differs";
  const auto f = [&](const Eigen::VectorXd& x) {
    Eigen::VectorXd value(rows);
    Eigen::Ref<Eigen::VectorXd> ref(value);
    (void)residual(x, ref, static_cast<decltype(J_ref)*>(nullptr));
    return value;
  };
  EXPECT_TRUE(jacobian_near(J, central_difference(f, Eigen::VectorXd(q)), tol, what));
  return r;
}

/// The same check at `count` random configurations of `system` (within joint limits).
template <class MakeResidual, class System>
void expect_residual_jacobians(std::mt19937& rng,
                               const System& system,
                               MakeResidual make,
                               int count,
                               const std::string& what) {
  auto ws = cdts::make_workspace(system);
  const auto residual = make(ws);
  for (int trial = 0; trial < count; ++trial)
    expect_residual_jacobian(residual, random_configuration(rng, system),
                             what + " #" + std::to_string(trial));
}

}  // namespace conga::test
