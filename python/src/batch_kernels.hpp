#pragma once
/// The loops of the batch calls over configurations, compiled for more than one instruction set
/// and chosen at run time (batch_kernels.cpp says how and why).
///
/// - `portable`: the build's own flags (x86-64 for a wheel, no FMA). Every row has the same bits
///   as the single call on that row.
/// - `avx2_fma` (x86-64 only, on a CPU with AVX2 and FMA): the same code compiled for AVX2 and
///   FMA, four configurations at a time for long blocks of 7- and 6-joint chains. A fused
///   multiply-add rounds once where the single call rounds twice, so rows differ from the single
///   call in the last bits (tests/python/test_batch_kernels.py bounds by how much).
///
/// The batch calls use the fastest kernel this CPU runs unless `set_batch_kernel` chose one.
#include <cstddef>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "conga/kinematics/chain.hpp"
#include "conga/kinematics/jacobian_frame.hpp"

namespace conga::python {

enum class BatchKernel { portable, avx2_fma };

/// The kernel's name as Python sees it ("portable", "avx2_fma").
[[nodiscard]] const char* name_of(BatchKernel kernel) noexcept;
/// The kernels this build has and this CPU can run, slowest first (portable always).
[[nodiscard]] std::vector<BatchKernel> available_batch_kernels();
/// The kernel the batch calls use now.
[[nodiscard]] BatchKernel batch_kernel() noexcept;
/// Chooses the kernel by name, or "auto" for the fastest available. std::invalid_argument for
/// an unknown name or a kernel this CPU cannot run.
void set_batch_kernel(std::string_view name);

/// Rows [begin, end) of a batch: q is (n, dof) in C order, motors (n, 8), jacobians
/// (n, rows, dof) in C order (unused by fk_rows).
struct BatchBlock {
  const double* q = nullptr;
  double* motors = nullptr;
  double* jacobians = nullptr;
  std::size_t begin = 0, end = 0;
};

/// End-effector motors of the block's rows.
template <class C>
void fk_rows(BatchKernel kernel, const C& chain, const BatchBlock& block);
/// Motors and analytic Jacobians dM/dq (8 × dof per row).
template <class C>
void fk_jacobian_rows(BatchKernel kernel, const C& chain, const BatchBlock& block);
/// Motors and geometric Jacobians (6 × dof per row, rows [linear; angular]) in `frame`.
template <class C>
void fk_geometric_rows(BatchKernel kernel,
                       const C& chain,
                       const BatchBlock& block,
                       JacobianFrame frame);

// Compiled in batch_kernels.cpp for the chains of common.hpp's AnyChain.
using FixedChain7 = Chain<double, 7>;
using FixedChain6 = Chain<double, 6>;
using DynamicChain = Chain<double, Eigen::Dynamic>;
#define CONGA_PYTHON_BATCH_KERNELS(C)                                                 \
  extern template void fk_rows<C>(BatchKernel, const C&, const BatchBlock&);          \
  extern template void fk_jacobian_rows<C>(BatchKernel, const C&, const BatchBlock&); \
  extern template void fk_geometric_rows<C>(BatchKernel, const C&, const BatchBlock&, \
                                            JacobianFrame);
CONGA_PYTHON_BATCH_KERNELS(FixedChain7)
CONGA_PYTHON_BATCH_KERNELS(FixedChain6)
CONGA_PYTHON_BATCH_KERNELS(DynamicChain)
#undef CONGA_PYTHON_BATCH_KERNELS

}  // namespace conga::python
