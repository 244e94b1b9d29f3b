#pragma once
/// The "minimal change" residual of the paper's eq. 23: r(q) = q − q0, ∂r/∂q = I.
///
/// As a residual term (weight w adds w/2 · ‖q − q0‖² to the cost) it keeps the solution close to
/// the start configuration q0 while constraints or other residuals move the task: the pattern
/// min ½‖q − q0‖² s.t. c(q) = 0 of experiments A and C, and a small regulariser beside an
/// unconstrained task residual. It knows its row count, so
///
///   problem.add_residual(optim::JointChangeResidual<14>(q0), 1.0, "joint change");
///
/// With a single constraint whose zero set contains degenerate configurations (e.g. the two
/// hands meeting), the nearest solution may be one of them: check the constraint's own
/// diagnostics (docs/math/solvers.md).
#include <Eigen/Core>
#include <stdexcept>
#include <string>

#include "conga/optim/problem.hpp"

namespace conga::optim {

template <int N = Eigen::Dynamic>
class JointChangeResidual {
 public:
  /// q0: the configuration to stay close to (finite, at least one entry, else
  /// std::invalid_argument).
  template <class Derived>
  explicit JointChangeResidual(const Eigen::MatrixBase<Derived>& q0) {
    if ((N != Eigen::Dynamic && q0.size() != N) || q0.size() == 0 || q0.cols() != 1)
      throw std::invalid_argument(
          "conga::optim::JointChangeResidual: q0 has " + std::to_string(q0.size()) +
          " entries, expected " +
          (N == Eigen::Dynamic ? std::string("at least 1") : std::to_string(N)));
    if (!q0.allFinite())
      throw std::invalid_argument("conga::optim::JointChangeResidual: q0 is not finite");
    q0_ = q0;
  }

  [[nodiscard]] int rows() const noexcept { return static_cast<int>(q0_.size()); }
  [[nodiscard]] const Vector<N>& start() const noexcept { return q0_; }

  /// r = q − q0 and, if requested, J = I (rows() × rows()). Sizes are checked first
  /// (std::invalid_argument: a programming error, docs/conventions.md §4).
  template <class Q, class R, class J>
  bool operator()(const Eigen::MatrixBase<Q>& q, R&& r, J* J_r_q) const {
    if (q.size() != rows() || r.size() != rows() ||
        (J_r_q != nullptr && (J_r_q->rows() != rows() || J_r_q->cols() != rows())))
      throw std::invalid_argument("conga::optim::JointChangeResidual: expected q and r of " +
                                  std::to_string(rows()) + " entries and a square Jacobian");
    r = q - q0_;
    if (J_r_q != nullptr) J_r_q->setIdentity();
    return true;
  }

 private:
  Vector<N> q0_;
};

template <class Derived>
JointChangeResidual(const Eigen::MatrixBase<Derived>&)
    -> JointChangeResidual<Derived::RowsAtCompileTime>;

}  // namespace conga::optim
