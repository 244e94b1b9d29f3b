// The batch loops of batch_kernels.hpp, each compiled twice in this one translation unit: once
// with the build's flags (`portable`) and once for AVX2 + FMA (`avx2_fma`, x86-64 with g++ or
// clang), the second picked at run time when the CPU has both. A wheel built for plain x86-64
// thus still runs the wide code on the machines that have it, and stays correct on those that
// do not.
//
// How the wide copy is made, and why it is safe: each kernel is a function with
// `target("avx2,fma")` and `flatten`. `flatten` inlines the whole per-configuration computation
// (Chain::end_effector, the algebra's products, Eigen's small products, the sin/cos kernel) into
// it, so all of that is compiled for the wider instruction set inside this one function. Nothing
// else is: the out-of-line copies of those inline functions that any translation unit (this one
// included) emits keep the build's flags, so the linker cannot hand an AVX2 body of a shared
// inline function to a caller on a CPU without AVX2, which compiling a whole translation unit
// with -mavx2 would risk. The only calls left in a kernel are to libm (std::sin/std::cos for the
// rare angles outside the sin/cos kernel's range) and to memory allocation for run-time sized
// chains.
//
// For blocks of at least `packed_rows` rows of a 7- or 6-joint chain the AVX2 kernel evaluates
// four configurations at a time (conga::ChainBatch, kinematics/batch.hpp), which fills the four
// lanes of each AVX2 instruction; the portable kernel keeps the row loop, whose rows are the
// single call's bits and which SSE2's two lanes barely speed up.
//
// Both copies are also flattened and compiled at -O3 (python/CMakeLists.txt), which the portable
// copy gains from as well (measured in docs/python.md); neither flag changes a result: g++ and
// clang only reorder floating-point arithmetic under -ffast-math, which conga never uses, so the
// portable kernel's rows are the single call's bits. The avx2_fma kernel differs from them only
// by FMA contraction (a·b + c rounded once).
//
// `flatten` can inline only what this unit instantiates: with CONGA_PRECOMPILED the chain's
// evaluations are declared `extern template` (kinematics/chain.hpp), so the kernels would call
// conga::precompiled's portable copies instead. This unit therefore instantiates them itself.
#undef CONGA_PRECOMPILED
#include "batch_kernels.hpp"

#include <algorithm>
#include <atomic>
#include <stdexcept>
#include <string>

#include "conga/kinematics/batch.hpp"

#if (defined(__x86_64__) || defined(_M_X64)) && (defined(__GNUC__) || defined(__clang__))
#define CONGA_PYTHON_HAVE_AVX2_FMA 1
#define CONGA_PYTHON_PORTABLE_KERNEL __attribute__((flatten))
#define CONGA_PYTHON_AVX2_FMA_KERNEL __attribute__((flatten, target("avx2,fma")))
#elif defined(__GNUC__) || defined(__clang__)
#define CONGA_PYTHON_HAVE_AVX2_FMA 0
#define CONGA_PYTHON_PORTABLE_KERNEL __attribute__((flatten))
#else
#define CONGA_PYTHON_HAVE_AVX2_FMA 0
#define CONGA_PYTHON_PORTABLE_KERNEL
#endif

namespace conga::python {

namespace {

/// Rows = 0: motors only; 8: dM/dq; 6: the geometric Jacobian in `frame`.
template <int Rows, class C>
inline void batch_loop(const C& chain, const BatchBlock& b, JacobianFrame frame) {
  constexpr int N = C::joints_at_compile_time;
  const Eigen::Index dof = chain.dof();
  using Configuration = Eigen::Map<const typename C::Configuration>;
  if constexpr (Rows == 0) {
    (void)frame;
    for (std::size_t i = b.begin; i < b.end; ++i) {
      const Motor<double> M = chain.end_effector(Configuration(b.q + i * dof, dof));
      std::copy(M.c.begin(), M.c.end(), b.motors + 8 * i);
    }
  } else {
    using RowMajor = Eigen::Matrix<double, Rows, N, (N == 1 ? Eigen::ColMajor : Eigen::RowMajor)>;
    Eigen::Matrix<double, Rows, N> J(Rows, dof);
    for (std::size_t i = b.begin; i < b.end; ++i) {
      const Configuration q(b.q + i * dof, dof);
      Motor<double> M;
      if constexpr (Rows == 8) {
        M = chain.end_effector(q, &J);
      } else {
        M = chain.end_effector(q, &J, frame);
      }
      std::copy(M.c.begin(), M.c.end(), b.motors + 8 * i);
      Eigen::Map<RowMajor> out(b.jacobians + Rows * dof * i, Rows, dof);
      out = J;
    }
  }
}

template <int Rows, class C>
CONGA_PYTHON_PORTABLE_KERNEL void portable_kernel(const C& chain,
                                                  const BatchBlock& b,
                                                  JacobianFrame frame) {
  batch_loop<Rows>(chain, b, frame);
}

#if CONGA_PYTHON_HAVE_AVX2_FMA
template <int Rows, class C>
CONGA_PYTHON_AVX2_FMA_KERNEL void avx2_fma_kernel(const C& chain,
                                                  const BatchBlock& b,
                                                  JacobianFrame frame) {
  batch_loop<Rows>(chain, b, frame);
}

/// The same rows four configurations at a time (ChainBatch: structure of arrays, one AVX2
/// instruction per operation on four configurations).
template <int Rows, int N>
CONGA_PYTHON_AVX2_FMA_KERNEL void avx2_fma_packed_kernel(const ChainBatch<N, 4>& batch,
                                                         const BatchBlock& b,
                                                         JacobianFrame frame) {
  if constexpr (Rows == 0) {
    (void)frame;
    batch.end_effector(b.q, b.begin, b.end, b.motors);
  } else if constexpr (Rows == 8) {
    (void)frame;
    batch.end_effector(b.q, b.begin, b.end, b.motors, b.jacobians);
  } else {
    batch.end_effector(b.q, b.begin, b.end, b.motors, b.jacobians, frame);
  }
}

bool cpu_has_avx2_fma() noexcept {
  // libgcc's (and compiler-rt's) CPU model, filled before main; it also checks that the OS
  // saves the AVX registers (XCR0), not only the CPUID bits.
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
}
#endif

/// Rows of a block from which the avx2_fma kernel packs configurations: building the packed
/// chain takes tens of microseconds, packing saves about 0.1-0.2 µs per row.
constexpr std::size_t packed_rows = 1024;

template <int Rows, class C>
void run(BatchKernel kernel, const C& chain, const BatchBlock& b, JacobianFrame frame) {
#if CONGA_PYTHON_HAVE_AVX2_FMA
  if (kernel == BatchKernel::avx2_fma) {
    constexpr int N = C::joints_at_compile_time;
    if constexpr (N != Eigen::Dynamic) {
      if (b.end - b.begin >= packed_rows) {
        // Built here, outside the AVX2 function, so that only the evaluation is compiled wide.
        const ChainBatch<N, 4> batch(chain);
        avx2_fma_packed_kernel<Rows>(batch, b, frame);
        return;
      }
    }
    avx2_fma_kernel<Rows>(chain, b, frame);
    return;
  }
#endif
  (void)kernel;
  portable_kernel<Rows>(chain, b, frame);
}

/// −1: the fastest available kernel; otherwise a BatchKernel that this CPU runs.
std::atomic<int> chosen_kernel{-1};

}  // namespace

const char* name_of(BatchKernel kernel) noexcept {
  return kernel == BatchKernel::avx2_fma ? "avx2_fma" : "portable";
}

std::vector<BatchKernel> available_batch_kernels() {
  std::vector<BatchKernel> out{BatchKernel::portable};
#if CONGA_PYTHON_HAVE_AVX2_FMA
  if (cpu_has_avx2_fma()) out.push_back(BatchKernel::avx2_fma);
#endif
  return out;
}

BatchKernel batch_kernel() noexcept {
  const int chosen = chosen_kernel.load(std::memory_order_relaxed);
  if (chosen >= 0) return static_cast<BatchKernel>(chosen);
#if CONGA_PYTHON_HAVE_AVX2_FMA
  if (cpu_has_avx2_fma()) return BatchKernel::avx2_fma;
#endif
  return BatchKernel::portable;
}

void set_batch_kernel(std::string_view name) {
  if (name == "auto") {
    chosen_kernel.store(-1, std::memory_order_relaxed);
    return;
  }
  for (const BatchKernel kernel : {BatchKernel::portable, BatchKernel::avx2_fma}) {
    if (name != name_of(kernel)) continue;
    const auto available = available_batch_kernels();
    if (std::find(available.begin(), available.end(), kernel) == available.end())
      throw std::invalid_argument("set_batch_kernel: '" + std::string(name) +
                                  "' is not available on this CPU or in this build");
    chosen_kernel.store(static_cast<int>(kernel), std::memory_order_relaxed);
    return;
  }
  throw std::invalid_argument("set_batch_kernel: unknown kernel '" + std::string(name) +
                              "' (expected 'auto', 'portable' or 'avx2_fma')");
}

template <class C>
void fk_rows(BatchKernel kernel, const C& chain, const BatchBlock& block) {
  run<0>(kernel, chain, block, JacobianFrame::world_aligned);
}

template <class C>
void fk_jacobian_rows(BatchKernel kernel, const C& chain, const BatchBlock& block) {
  run<8>(kernel, chain, block, JacobianFrame::world_aligned);
}

template <class C>
void fk_geometric_rows(BatchKernel kernel,
                       const C& chain,
                       const BatchBlock& block,
                       JacobianFrame frame) {
  run<6>(kernel, chain, block, frame);
}

#define CONGA_PYTHON_BATCH_KERNELS(C)                                          \
  template void fk_rows<C>(BatchKernel, const C&, const BatchBlock&);          \
  template void fk_jacobian_rows<C>(BatchKernel, const C&, const BatchBlock&); \
  template void fk_geometric_rows<C>(BatchKernel, const C&, const BatchBlock&, JacobianFrame);
CONGA_PYTHON_BATCH_KERNELS(FixedChain7)
CONGA_PYTHON_BATCH_KERNELS(FixedChain6)
CONGA_PYTHON_BATCH_KERNELS(DynamicChain)
#undef CONGA_PYTHON_BATCH_KERNELS

}  // namespace conga::python
