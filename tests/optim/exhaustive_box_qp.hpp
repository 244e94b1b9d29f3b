#pragma once
// An exhaustive reference for box-constrained QPs in the optim tests (BoxQp, iLQR with control
// limits): independent of the solvers under test — no Newton steps, no line search.
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <vector>

namespace conga::test {

/// The minimiser of ½xᵀHx + gᵀx on the box by trying every split of the entries into
/// free / at lower / at upper and keeping the one that satisfies the KKT conditions (H SPD, so it
/// is unique). Independent of BoxQp: no Newton steps, no line search.
inline Eigen::VectorXd exhaustive_box_qp(const Eigen::MatrixXd& H,
                                         const Eigen::VectorXd& g,
                                         const Eigen::VectorXd& lo,
                                         const Eigen::VectorXd& hi) {
  const int n = static_cast<int>(g.size());
  int total = 1;
  for (int i = 0; i < n; ++i) total *= 3;
  for (int code = 0; code < total; ++code) {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
    std::vector<int> state(n), free;
    int c = code;
    for (int i = 0; i < n; ++i) {
      state[i] = c % 3;
      c /= 3;
      if (state[i] == 1) x[i] = lo[i];
      if (state[i] == 2) x[i] = hi[i];
      if (state[i] == 0) free.push_back(i);
      if (state[i] != 0 && !std::isfinite(x[i])) goto next;
    }
    {
      const int m = static_cast<int>(free.size());
      if (m > 0) {
        Eigen::MatrixXd Hff(m, m);
        Eigen::VectorXd rhs(m);
        for (int a = 0; a < m; ++a) {
          rhs[a] = -g[free[a]];
          for (int i = 0; i < n; ++i)
            if (state[i] != 0) rhs[a] -= H(free[a], i) * x[i];
          for (int b = 0; b < m; ++b) Hff(a, b) = H(free[a], free[b]);
        }
        const Eigen::VectorXd xf = Hff.llt().solve(rhs);
        for (int a = 0; a < m; ++a) x[free[a]] = xf[a];
      }
      const Eigen::VectorXd grad = H * x + g;
      bool ok = true;
      for (int i = 0; i < n && ok; ++i) {
        if (state[i] == 0) ok = x[i] >= lo[i] - 1e-12 && x[i] <= hi[i] + 1e-12;
        if (state[i] == 1) ok = grad[i] >= -1e-12;
        if (state[i] == 2) ok = grad[i] <= 1e-12;
      }
      if (ok) return x;
    }
  next:;
  }
  return Eigen::VectorXd::Constant(n, std::numeric_limits<double>::quiet_NaN());
}

}  // namespace conga::test
