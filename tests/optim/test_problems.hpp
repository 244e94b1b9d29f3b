#pragma once
// Small problems with known solutions for the solver tests, written allocation-free so that the
// allocation test can use them too. Every analytic Jacobian here is checked against central
// differences in solver_test.cpp (TestProblems.JacobiansMatchCentralDifferences).
#include <Eigen/Core>
#include <array>
#include <cmath>

#include <conga/optim/problem.hpp>

namespace conga::optim::test {

/// Planar serial arm of K revolute joints with link lengths `lengths`, base at `base`:
/// end point p(θ) = base + Σᵢ lᵢ (cos φᵢ, sin φᵢ), φᵢ = θ₀ + … + θᵢ, and ∂p/∂θ (2×K).
template <int K>
struct PlanarArm {
  std::array<double, K> lengths{};
  Eigen::Vector2d base = Eigen::Vector2d::Zero();

  template <class Q, class Jac>
  Eigen::Vector2d end_point(const Q& theta, Jac* J) const {
    Eigen::Vector2d p = base;
    std::array<Eigen::Vector2d, K> link;
    double phi = 0.0;
    for (int i = 0; i < K; ++i) {
      phi += theta[i];
      link[static_cast<std::size_t>(i)] =
          lengths[static_cast<std::size_t>(i)] * Eigen::Vector2d(std::cos(phi), std::sin(phi));
      p += link[static_cast<std::size_t>(i)];
    }
    if (J != nullptr) {
      // Column j: every link from j on turns with θⱼ, ∂/∂θⱼ Σ_{i≥j} lᵢ(cos φᵢ, sin φᵢ).
      Eigen::Vector2d tail = Eigen::Vector2d::Zero();
      for (int j = K - 1; j >= 0; --j) {
        tail += link[static_cast<std::size_t>(j)];
        (*J)(0, j) = -tail.y();
        (*J)(1, j) = tail.x();
      }
    }
    return p;
  }
};

/// Residual r = q − q0 (J = I): the "minimal joint change" objective of eq. 23-type problems.
template <int N>
auto displacement_term(const Vector<N>& q0) {
  return [q0](const Vector<N>& q, ValueRef r, JacobianRef<N>* J) {
    r = q - q0;
    if (J != nullptr) J->setIdentity();
  };
}

/// Rosenbrock in least-squares form, r = (10(q₁ − q₀²), 1 − q₀), f = ½‖r‖², minimum 0 at (1, 1).
template <int N>
auto rosenbrock_term(int first = 0) {
  return [first](const Vector<N>& q, ValueRef r, JacobianRef<N>* J) {
    const double x = q[first], y = q[first + 1];
    r[0] = 10.0 * (y - x * x);
    r[1] = 1.0 - x;
    if (J != nullptr) {
      (*J)(0, first) = -20.0 * x;
      (*J)(0, first + 1) = 10.0;
      (*J)(1, first) = -1.0;
    }
  };
}

/// End point of a planar arm whose joints are q[offset … offset+K) minus a target (2 rows).
template <int N, int K>
auto reach_term(const PlanarArm<K>& arm, const Eigen::Vector2d& target, int offset = 0) {
  return [arm, target, offset](const Vector<N>& q, ValueRef r, JacobianRef<N>* J) {
    Eigen::Matrix<double, 2, K> Jp;
    const Eigen::Vector2d p = arm.end_point(
        q.segment(offset, K), J != nullptr ? &Jp : static_cast<decltype(&Jp)>(nullptr));
    r = p - target;
    if (J != nullptr) J->middleCols(offset, K) = Jp;
  };
}

/// The same reaching residual stacked `copies` times with factors 1, 2, 3, … : 2·copies rows of
/// rank 2, the shape of a multivector residual whose rows are not independent.
template <int N, int K>
auto redundant_reach_term(const PlanarArm<K>& arm,
                          const Eigen::Vector2d& target,
                          int copies,
                          int offset = 0) {
  return [arm, target, copies, offset](const Vector<N>& q, ValueRef r, JacobianRef<N>* J) {
    Eigen::Matrix<double, 2, K> Jp;
    const Eigen::Vector2d e =
        arm.end_point(q.segment(offset, K),
                      J != nullptr ? &Jp : static_cast<decltype(&Jp)>(nullptr)) -
        target;
    for (int k = 0; k < copies; ++k) {
      r.template segment<2>(2 * k) = (k + 1.0) * e;
      if (J != nullptr) J->block(2 * k, offset, 2, K) = (k + 1.0) * Jp;
    }
  };
}

}  // namespace conga::optim::test
