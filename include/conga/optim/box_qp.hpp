#pragma once
/// A small box-constrained quadratic programme, solved by projected Newton (Bertsekas 1982):
///
///     minimise ½ δᵀHδ + gᵀδ   subject to   lower ≤ δ ≤ upper,   H symmetric positive definite
///
/// iLQR solves one of these per node in its backward pass (control-limited DDP, Tassa et al.
/// 2014): δ is the feed-forward change of the node's control, and the gains of the feedback law
/// act on the free entries only (a clamped control does not respond to state deviations).
/// Each iteration splits the entries into clamped (at a bound, gradient pointing out of the box)
/// and free ones, takes a Newton step on the free ones and an Armijo search along the projected
/// arc. On the correct active set one Newton step is exact, so the method ends in a few
/// iterations. Fixed or dynamic size; no allocation after `resize`.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace conga::optim {

template <int NU = Eigen::Dynamic>
class BoxQp {
 public:
  using Vector = Eigen::Matrix<double, NU, 1>;
  using Matrix = Eigen::Matrix<double, NU, NU>;

  explicit BoxQp(int size = NU == Eigen::Dynamic ? 0 : NU) { resize(size); }

  /// `gain_columns`: the most columns gains() will be given (n_x for iLQR).
  void resize(int size, int gain_columns = 0) {
    factor_.resize(size, size);
    gain_work_.resize(std::max(gain_columns, 2 * size), size);
    free_.resize(size);
    gradient_.resize(size);
    direction_.resize(size);
    candidate_.resize(size);
    work_.resize(size);
    free_count_ = 0;
  }

  /// Minimises from δ (projected onto the box first) and overwrites δ with the minimiser.
  /// Returns false when H restricted to the free entries is not positive definite (the caller
  /// raises its regularisation). `lower ≤ upper` entrywise is the caller's to ensure.
  bool solve(const Matrix& H,
             const Vector& g,
             const Vector& lower,
             const Vector& upper,
             Vector& delta,
             int max_iterations,
             double tolerance) {
    const Eigen::Index n = g.size();
    for (Eigen::Index i = 0; i < n; ++i) delta[i] = std::clamp(delta[i], lower[i], upper[i]);
    iterations_ = 0;
    for (; iterations_ < max_iterations; ++iterations_) {
      gradient_.noalias() = H * delta;
      gradient_ += g;
      classify(delta, lower, upper);
      if (free_count_ == 0) break;
      double free_gradient = 0.0;
      for (int f = 0; f < free_count_; ++f)
        free_gradient = std::max(free_gradient, std::abs(gradient_[free_[f]]));
      if (free_gradient <= tolerance) break;
      if (!factor_free(H)) return false;
      // Newton direction on the free entries, zero on the clamped ones.
      for (int f = 0; f < free_count_; ++f) work_[f] = -gradient_[free_[f]];
      solve_free(work_);
      direction_.setZero();
      for (int f = 0; f < free_count_; ++f) direction_[free_[f]] = work_[f];
      // Armijo search along the projected arc δ(s) = Π(δ + s·d).
      const double value = objective(H, g, delta);
      double step = 1.0;
      bool moved = false;
      while (step > 1e-12) {
        for (Eigen::Index i = 0; i < n; ++i)
          candidate_[i] = std::clamp(delta[i] + step * direction_[i], lower[i], upper[i]);
        const double trial = objective(H, g, candidate_);
        if (trial <= value + 0.1 * gradient_.dot(candidate_ - delta)) {
          moved = trial < value;
          delta = candidate_;
          break;
        }
        step *= 0.5;
      }
      if (!moved) break;
    }
    // The final split and factor give the gains of the feedback law.
    gradient_.noalias() = H * delta;
    gradient_ += g;
    classify(delta, lower, upper);
    return free_count_ == 0 || factor_free(H);
  }

  /// Unconstrained solve δ = −H⁻¹g (every entry free). Returns false if H is not positive
  /// definite.
  bool solve_unconstrained(const Matrix& H, const Vector& g, Vector& delta) {
    const int n = static_cast<int>(g.size());
    free_count_ = n;
    for (int i = 0; i < n; ++i) free_[i] = i;
    if (!factor_free(H)) return false;
    delta = -g;
    solve_free(delta);
    iterations_ = 1;
    return true;
  }

  /// Feedback gains K = −H_FF⁻¹ B_F on the free rows and 0 on the clamped rows, for the final
  /// split of the last solve. `B` is NU × m (Q_ux), `K` the same shape.
  template <class B, class K>
  void gains(const Eigen::MatrixBase<B>& b, Eigen::MatrixBase<K>& k) const {
    K& out = k.derived();
    out.setZero();
    const int m = free_count_;
    if (m == 0) return;
    // All of B's columns at once: W = −B_Fᵀ (one column per free row, contiguous), then both
    // triangular solves as column operations on W, which vectorise along B's columns. (Solving
    // one column of B at a time is a chain of dependent scalar operations: latency-bound.)
    if (gain_work_.rows() < b.cols()) gain_work_.resize(b.cols(), free_.size());  // unsized only
    auto W = gain_work_.topLeftCorner(b.cols(), m);
    for (int f = 0; f < m; ++f) W.col(f) = -b.row(free_[f]).transpose();
    for (int i = 0; i < m; ++i) {
      for (int p = 0; p < i; ++p) W.col(i) -= factor_(i, p) * W.col(p);
      W.col(i) *= 1.0 / factor_(i, i);
    }
    for (int i = m - 1; i >= 0; --i) {
      for (int p = i + 1; p < m; ++p) W.col(i) -= factor_(p, i) * W.col(p);
      W.col(i) *= 1.0 / factor_(i, i);
    }
    for (int f = 0; f < m; ++f) out.row(free_[f]) = W.col(f).transpose();
  }

  [[nodiscard]] int free_count() const noexcept { return free_count_; }
  [[nodiscard]] int clamped_count() const noexcept {
    return static_cast<int>(free_.size()) - free_count_;
  }
  [[nodiscard]] int iterations() const noexcept { return iterations_; }

 private:
  /// Free entries: not at a bound, or at one with the gradient pointing into the box.
  void classify(const Vector& delta, const Vector& lower, const Vector& upper) {
    free_count_ = 0;
    for (Eigen::Index i = 0; i < delta.size(); ++i) {
      const bool at_lower = delta[i] <= lower[i] && gradient_[i] > 0.0;
      const bool at_upper = delta[i] >= upper[i] && gradient_[i] < 0.0;
      if (!at_lower && !at_upper) free_[free_count_++] = static_cast<int>(i);
    }
  }

  static double objective(const Matrix& H, const Vector& g, const Vector& x) {
    return 0.5 * x.dot(H * x) + g.dot(x);
  }

  /// Cholesky of H restricted to the free entries, compacted into the top-left of factor_.
  bool factor_free(const Matrix& H) {
    const int m = free_count_;
    for (int j = 0; j < m; ++j)
      for (int i = j; i < m; ++i) factor_(i, j) = H(free_[i], free_[j]);
    for (int j = 0; j < m; ++j) {
      double pivot = factor_(j, j);
      for (int p = 0; p < j; ++p) pivot -= factor_(j, p) * factor_(j, p);
      if (!(pivot > 0.0) || !std::isfinite(pivot)) return false;
      const double l = std::sqrt(pivot);
      factor_(j, j) = l;
      for (int i = j + 1; i < m; ++i) {
        double sum = factor_(i, j);
        for (int p = 0; p < j; ++p) sum -= factor_(i, p) * factor_(j, p);
        factor_(i, j) = sum / l;
      }
    }
    return true;
  }

  /// x ← H_FF⁻¹ x on the first free_count_ entries of x.
  template <class V>
  void solve_free(V& x) const {
    const int m = free_count_;
    for (int i = 0; i < m; ++i) {
      double sum = x[i];
      for (int p = 0; p < i; ++p) sum -= factor_(i, p) * x[p];
      x[i] = sum / factor_(i, i);
    }
    for (int i = m - 1; i >= 0; --i) {
      double sum = x[i];
      for (int p = i + 1; p < m; ++p) sum -= factor_(p, i) * x[p];
      x[i] = sum / factor_(i, i);
    }
  }

  Matrix factor_;
  Eigen::Matrix<int, NU, 1> free_;
  Vector gradient_, direction_, candidate_;
  mutable Vector work_;
  mutable Eigen::Matrix<double, Eigen::Dynamic, NU> gain_work_;  ///< gains(): −B_Fᵀ, then K_Fᵀ
  int free_count_ = 0;
  int iterations_ = 0;
};

}  // namespace conga::optim
