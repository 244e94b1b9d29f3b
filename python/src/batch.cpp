// Batch forward kinematics over an (n, dof) array: one C++ loop, the GIL released, optionally
// split over several threads. The loops themselves are in batch_kernels.cpp, compiled for more
// than one instruction set: with the `portable` kernel each row gives the same bits as the single
// call on that row, with `avx2_fma` the same up to FMA rounding (docs/python.md).
#include <string>
#include <vector>

#include <nanobind/stl/pair.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include "batch_kernels.hpp"
#include "common.hpp"

namespace conga::python {

namespace {

OutArray fk_batch(const PyChain& c, const BatchArray& Q, int threads, nb::handle out_motors) {
  return std::visit(
      [&](const auto& chain) {
        const Eigen::Index dof = chain.dof();
        const double* q = checked_batch(Q, dof, "fk_batch: Q");
        const std::size_t n = Q.shape(0);
        OutBuffer out = output_array(out_motors, {n, 8}, q, n * dof, "fk_batch: out");
        // Read once, so that every block of this call runs the same kernel.
        const BatchKernel kernel = batch_kernel();
        parallel_for(n, threads, [&](std::size_t begin, std::size_t end) {
          fk_rows(kernel, chain, BatchBlock{q, out.data, nullptr, begin, end});
        });
        return out.array;
      },
      c.chain);
}

/// The two Jacobian kinds of a batch: dM/dq (8 rows) and the geometric Jacobian (6 rows, in a
/// frame).
struct MotorJacobianKind {
  static constexpr int rows = 8;
  template <class C>
  static void rows_of(BatchKernel kernel, const C& chain, const BatchBlock& block, JacobianFrame) {
    fk_jacobian_rows(kernel, chain, block);
  }
};
struct GeometricJacobianKind {
  static constexpr int rows = 6;
  template <class C>
  static void rows_of(BatchKernel kernel,
                      const C& chain,
                      const BatchBlock& block,
                      JacobianFrame frame) {
    fk_geometric_rows(kernel, chain, block, frame);
  }
};

/// Motors (n, 8) and Jacobians (n, Kind::rows, dof) of every row of Q.
template <class Kind>
std::pair<OutArray, OutArray> jacobian_batch(const PyChain& c,
                                             const BatchArray& Q,
                                             JacobianFrame frame,
                                             int threads,
                                             nb::handle out,
                                             const char* what) {
  return std::visit(
      [&](const auto& chain) {
        constexpr int R = Kind::rows;
        const Eigen::Index dof = chain.dof();
        const std::string q_name = std::string(what) + ": Q",
                          out_name = std::string(what) + ": out";
        const double* q = checked_batch(Q, dof, q_name.c_str());
        const std::size_t n = Q.shape(0);
        nb::handle out_motors = nb::none(), out_jacobians = nb::none();
        if (!out.is_none()) {
          if (!nb::isinstance<nb::tuple>(out) || nb::len(out) != 2)
            throw nb::type_error(
                (std::string(what) + ": out must be None or a tuple (motors, jacobians)").c_str());
          out_motors = out[0];
          out_jacobians = out[1];
        }
        const std::size_t input = n * static_cast<std::size_t>(dof);
        OutBuffer motors = output_array(out_motors, {n, 8}, q, input, out_name.c_str());
        OutBuffer jacobians = output_array(
            out_jacobians, {n, static_cast<std::size_t>(R), static_cast<std::size_t>(dof)}, q,
            input, out_name.c_str());
        if (motors.data < jacobians.data + n * R * dof && jacobians.data < motors.data + n * 8)
          throw std::invalid_argument(std::string(what) + ": the two output arrays overlap");
        const BatchKernel kernel = batch_kernel();
        parallel_for(n, threads, [&](std::size_t begin, std::size_t end) {
          Kind::rows_of(kernel, chain, BatchBlock{q, motors.data, jacobians.data, begin, end},
                        frame);
        });
        return std::make_pair(motors.array, jacobians.array);
      },
      c.chain);
}

std::pair<OutArray, OutArray> fk_jacobian_batch(const PyChain& c,
                                                const BatchArray& Q,
                                                int threads,
                                                nb::handle out) {
  return jacobian_batch<MotorJacobianKind>(c, Q, JacobianFrame::world_aligned, threads, out,
                                           "fk_jacobian_batch");
}

std::pair<OutArray, OutArray> fk_geometric_batch(
    const PyChain& c, const BatchArray& Q, JacobianFrame frame, int threads, nb::handle out) {
  return jacobian_batch<GeometricJacobianKind>(c, Q, frame, threads, out, "fk_geometric_batch");
}

std::vector<std::string> batch_kernel_names() {
  std::vector<std::string> out;
  for (const BatchKernel kernel : available_batch_kernels()) out.emplace_back(name_of(kernel));
  return out;
}

}  // namespace

void bind_batch(nb::module_& m) {
  m.def(
      "batch_kernel", [] { return std::string(name_of(batch_kernel())); },
      "The loop the batch calls (fk_batch, fk_jacobian_batch, fk_geometric_batch) run: "
      "'avx2_fma' (compiled for AVX2 and FMA, chosen when the CPU has both; rows equal the "
      "single calls up to FMA rounding) or 'portable' (rows equal the single calls bit for bit).");
  m.def("batch_kernels", &batch_kernel_names,
        "The batch loops this build has and this CPU runs, slowest first.");
  m.def(
      "set_batch_kernel", [](const std::string& name) { set_batch_kernel(name); }, nb::arg("name"),
      "Chooses the batch loop for this process: 'portable', 'avx2_fma' or 'auto' (the fastest "
      "available, the default). ValueError for an unknown name or one this CPU cannot run.");
  m.def("fk_batch", &fk_batch, nb::arg("chain"), nb::arg("Q"), nb::arg("threads") = 1,
        nb::arg("out").none() = nb::none(),
        "End-effector motors of every row of Q (n, dof) float64 C-contiguous: (n, 8). Runs "
        "without the GIL; threads = 0 uses one thread per core. out: an (n, 8) float64 "
        "C-contiguous array to write into (and return) instead of a new one.");
  m.def("fk_jacobian_batch", &fk_jacobian_batch, nb::arg("chain"), nb::arg("Q"),
        nb::arg("threads") = 1, nb::arg("out").none() = nb::none(),
        "Motors (n, 8) and analytic Jacobians dM/dq (n, 8, dof) of every row of Q. out: a tuple "
        "(motors, jacobians) of arrays of those shapes to reuse (new memory costs page faults).");
  m.def("fk_geometric_batch", &fk_geometric_batch, nb::arg("chain"), nb::arg("Q"),
        nb::arg("frame") = JacobianFrame::world_aligned, nb::arg("threads") = 1,
        nb::arg("out").none() = nb::none(),
        "Motors (n, 8) and geometric Jacobians (n, 6, dof), rows [linear; angular]; out as for "
        "fk_jacobian_batch.");
}

}  // namespace conga::python
