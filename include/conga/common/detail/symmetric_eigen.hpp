#pragma once
/// The eigenvalues and eigenvectors of a small symmetric matrix by cyclic Jacobi rotations: what
/// the solver's negative-curvature probe needs of its n × n Hessian (n = 14), once per solve.
/// Eigen's SelfAdjointEigenSolver gives the same to rounding, but `<Eigen/Eigenvalues>` and its
/// instantiation cost a dual-arm program about 5 s of g++ (docs/benchmarks.md, compile time);
/// this is some forty lines that compile in a fraction of that. Jacobi's method is also accurate
/// to high relative precision in the small eigenvalues, and it is deterministic: the same matrix
/// gives the same bits.
///
/// Each rotation in the (p, q) plane zeroes A(p, q) with the smaller of the two angles that do
/// (|θ| ≤ π/4), which makes the sweeps converge quadratically; the sweeps end when the
/// off-diagonal part is below rounding relative to the diagonal.
#include <Eigen/Core>
#include <cmath>

namespace conga::detail {

/// A ← Vᵀ A V diagonal (off-diagonal entries below rounding of the diagonal's norm), V orthogonal
/// (its columns the eigenvectors), for a symmetric A (both triangles must hold its values). Returns
/// false if the sweeps did not converge (not for finite input in practice) or A is not finite.
/// Eigenvalues are A's diagonal, unsorted.
template <class Matrix>
bool symmetric_eigen_in_place(Matrix& A, Matrix& V, int max_sweeps = 64) {
  using std::abs;
  using std::sqrt;
  const Eigen::Index n = A.rows();
  V.setIdentity(n, n);
  if (!A.allFinite()) return false;
  // The convergence test squares entries relative to the largest one (which a rotation keeps
  // within a factor √n), so that it neither underflows at 1e-200 nor overflows at 1e200.
  const double scale = A.cwiseAbs().maxCoeff();
  if (scale == 0.0) return true;
  const double inverse_scale = 1.0 / scale;
  for (int sweep = 0; sweep < max_sweeps; ++sweep) {
    double off = 0.0, diagonal = 0.0;
    for (Eigen::Index q = 0; q < n; ++q) {
      const double d = A(q, q) * inverse_scale;
      diagonal += d * d;
      for (Eigen::Index p = 0; p < q; ++p) {
        const double o = A(p, q) * inverse_scale;
        off += o * o;
      }
    }
    if (!(off > 1e-32 * diagonal)) return true;
    for (Eigen::Index q = 1; q < n; ++q) {
      for (Eigen::Index p = 0; p < q; ++p) {
        const double apq = A(p, q);
        if (apq == 0.0) continue;
        // t = tan of the rotation angle, the smaller root of t² + 2θt − 1 = 0.
        const double theta = (A(q, q) - A(p, p)) / (2.0 * apq);
        const double t = (theta >= 0.0 ? 1.0 : -1.0) / (abs(theta) + sqrt(theta * theta + 1.0));
        const double c = 1.0 / sqrt(t * t + 1.0), s = t * c;
        for (Eigen::Index k = 0; k < n; ++k) {  // A ← A G (columns p, q)
          const double akp = A(k, p), akq = A(k, q);
          A(k, p) = c * akp - s * akq;
          A(k, q) = s * akp + c * akq;
        }
        for (Eigen::Index k = 0; k < n; ++k) {  // A ← Gᵀ A (rows p, q)
          const double apk = A(p, k), aqk = A(q, k);
          A(p, k) = c * apk - s * aqk;
          A(q, k) = s * apk + c * aqk;
        }
        A(p, q) = A(q, p) = 0.0;                // zero by construction; drop the rounding
        for (Eigen::Index k = 0; k < n; ++k) {  // V ← V G
          const double vkp = V(k, p), vkq = V(k, q);
          V(k, p) = c * vkp - s * vkq;
          V(k, q) = s * vkp + c * vkq;
        }
      }
    }
  }
  return false;
}

}  // namespace conga::detail
