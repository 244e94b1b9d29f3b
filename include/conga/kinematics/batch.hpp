#pragma once
/// Forward kinematics and Jacobians of many configurations of one chain, W configurations at a
/// time (structure of arrays).
///
/// `ChainBatch<N, W>` holds the chain twice: as given, and as `Chain<Lanes<W>, N>`, the same
/// chain with every scalar a pack of W lanes (conga/common/lanes.hpp). Groups of W rows of the
/// input are transposed into packs, evaluated by Chain's own forward kinematics and Jacobians
/// (one code path: lane k does exactly the operations of the single call on row k), and the
/// results transposed back into rows (W × W blocks by shuffles, conga/common/detail/
/// lanes_transpose.hpp); the last n mod W rows take the single call. The gain is
/// instruction-level parallelism: a single configuration is one long chain of dependent motor
/// products, W of them side by side fill the SIMD units (AVX2: W = 4 doubles per instruction).
///
/// Width: a batch, unlike the single call, is limited by arithmetic throughput — the single
/// call's sin/cos kernel and Jacobian run in the idle slots of its dependent product chain,
/// while W lanes of packs keep the vector units busy with every operation of every row. So the
/// time per pack hardly depends on W and the time per configuration falls as 1/W up to the
/// register width, and rises steeply beyond it. The default W is `native_lanes`
/// (conga/common/lanes.hpp: 8 with AVX-512, 4 with AVX2, 2 otherwise); name W where translation
/// units built for different instruction sets must agree on the type.
///
/// Results: lane k does the operations of the single call on row k, so without FMA contraction
/// the motors and geometric Jacobians have the single call's bits, and ∂M/∂q may differ in its
/// last bit (Eigen sums the 6-term products of its columns in another order for a scalar type
/// it does not vectorise itself). Where the compiler contracts a·b + c into FMAs (-march with
/// FMA: g++'s default -ffp-contract=fast), the packed code and the single call contract
/// different places and rows agree to a few ulps (tests/kinematics/batch_test.cpp).
///
/// Layouts: Q is n rows of N joint values (C order), motors n × 8 (coefficient order of
/// conventions §1), Jacobians n × rows × N with each row's matrix in row-major order, as NumPy's
/// (n, rows, N) C-contiguous arrays.
#include <cstddef>

#include <Eigen/Core>

#include "conga/common/detail/lanes_transpose.hpp"
#include "conga/common/lanes.hpp"
#include "conga/kinematics/chain.hpp"
#include "conga/kinematics/jacobian_frame.hpp"

namespace conga {

template <int N, int W = native_lanes>
class ChainBatch {
  static_assert(N != Eigen::Dynamic && N > 0,
                "ChainBatch needs a joint count fixed at compile time");

 public:
  static constexpr int lanes = W;
  using Pack = Lanes<W>;

  explicit ChainBatch(const Chain<double, N>& chain)
      : chain_(chain), packed_(chain.template cast<Pack, N>()) {}

  [[nodiscard]] const Chain<double, N>& chain() const noexcept { return chain_; }

  /// End-effector motors of rows [begin, end) of Q.
  void end_effector(const double* Q, std::size_t begin, std::size_t end, double* motors) const {
    run<0>(Q, begin, end, motors, nullptr, JacobianFrame::world_aligned);
  }
  /// Motors and ∂M/∂q (8 × N per row).
  void end_effector(
      const double* Q, std::size_t begin, std::size_t end, double* motors, double* J_m_q) const {
    run<8>(Q, begin, end, motors, J_m_q, JacobianFrame::world_aligned);
  }
  /// Motors and geometric Jacobians (6 × N per row, rows [linear; angular]) in `frame`.
  void end_effector(const double* Q,
                    std::size_t begin,
                    std::size_t end,
                    double* motors,
                    double* J_twist_q,
                    JacobianFrame frame) const {
    run<6>(Q, begin, end, motors, J_twist_q, frame);
  }

 private:
  /// Rows = 0: motors only; 8: ∂M/∂q; 6: geometric Jacobian. Flattened: the inliner's size
  /// estimates count every pack operation as W scalar ones and would leave the motor products
  /// out of line, where each pack travels through memory.
  template <int Rows>
  CONGA_KINEMATICS_FLATTEN void run(const double* Q,
                                    std::size_t begin,
                                    std::size_t end,
                                    double* motors,
                                    double* J,
                                    JacobianFrame frame) const {
    const std::size_t packed_end = begin + (end - begin) / W * W;
    for (std::size_t i = begin; i < packed_end; i += W) {
      Eigen::Matrix<Pack, N, 1> q;
      for (int j = 0; j < N; ++j)
        for (int k = 0; k < W; ++k) q[j][k] = Q[(i + k) * N + j];
      Motor<Pack> M;
      if constexpr (Rows == 0) {
        M = packed_.end_effector(q);
      } else {
        Eigen::Matrix<Pack, Rows, N> packed_J;
        if constexpr (Rows == 8) {
          M = packed_.end_effector(q, &packed_J);
        } else {
          M = packed_.end_effector(q, &packed_J, frame);
        }
        // Row-major per row: quantity m is entry (m / N, m % N).
        detail::store_rows<W, Rows * N>(
            [&](int m) -> const Pack& { return packed_J(m / N, m % N); }, J + i * Rows * N);
      }
      detail::store_rows<W, 8>([&](int c) -> const Pack& { return M[c]; }, motors + i * 8);
    }
    for (std::size_t i = packed_end; i < end; ++i) single<Rows>(Q, i, motors, J, frame);
  }

  /// Row i by the single call.
  template <int Rows>
  void single(
      const double* Q, std::size_t i, double* motors, double* J, JacobianFrame frame) const {
    const Eigen::Map<const Eigen::Matrix<double, N, 1>> q(Q + i * N);
    Motor<double> M;
    if constexpr (Rows == 0) {
      M = chain_.end_effector(q);
    } else {
      Eigen::Matrix<double, Rows, N> row_J;
      if constexpr (Rows == 8) {
        M = chain_.end_effector(q, &row_J);
      } else {
        M = chain_.end_effector(q, &row_J, frame);
      }
      using RowMajor = Eigen::Matrix<double, Rows, N, (N == 1 ? Eigen::ColMajor : Eigen::RowMajor)>;
      Eigen::Map<RowMajor> out(J + i * Rows * N);
      out = row_J;
    }
    for (int c = 0; c < 8; ++c) motors[i * 8 + c] = M[c];
  }

  Chain<double, N> chain_;
  Chain<Pack, N> packed_;
};

}  // namespace conga
