// Batch forward kinematics over an (n, dof) array: one C++ loop, the GIL released, optionally
// split over several threads. Each row gives the same bits as the single call on that row.
#include <nanobind/stl/pair.h>

#include "common.hpp"

namespace conga::python {

namespace {

template <int R, int N>
using RowMajorBlock =
    Eigen::Map<Eigen::Matrix<double, R, N, (N == 1 ? Eigen::ColMajor : Eigen::RowMajor)>>;

template <class C>
using ConfigMap = Eigen::Map<const typename C::Configuration>;

OutArray fk_batch(const PyChain& c, const BatchArray& Q, int threads) {
  return std::visit(
      [&](const auto& chain) {
        using C = std::decay_t<decltype(chain)>;
        const Eigen::Index dof = chain.dof();
        const double* q = checked_batch(Q, dof, "fk_batch: Q");
        const std::size_t n = Q.shape(0);
        OutBuffer out = new_array({n, 8});
        parallel_for(n, threads, [&](std::size_t begin, std::size_t end) {
          for (std::size_t i = begin; i < end; ++i) {
            const Motor<double> M = chain.end_effector(ConfigMap<C>(q + i * dof, dof));
            std::copy(M.c.begin(), M.c.end(), out.data + 8 * i);
          }
        });
        return out.array;
      },
      c.chain);
}

std::pair<OutArray, OutArray> fk_jacobian_batch(const PyChain& c,
                                                const BatchArray& Q,
                                                int threads) {
  return std::visit(
      [&](const auto& chain) {
        using C = std::decay_t<decltype(chain)>;
        constexpr int N = C::joints_at_compile_time;
        const Eigen::Index dof = chain.dof();
        const double* q = checked_batch(Q, dof, "fk_jacobian_batch: Q");
        const std::size_t n = Q.shape(0);
        OutBuffer motors = new_array({n, 8});
        OutBuffer jacobians = new_array({n, 8, static_cast<std::size_t>(dof)});
        parallel_for(n, threads, [&](std::size_t begin, std::size_t end) {
          typename C::MotorJacobian J(8, dof);
          for (std::size_t i = begin; i < end; ++i) {
            const Motor<double> M = chain.end_effector(ConfigMap<C>(q + i * dof, dof), &J);
            std::copy(M.c.begin(), M.c.end(), motors.data + 8 * i);
            RowMajorBlock<8, N>(jacobians.data + 8 * dof * i, 8, dof) = J;
          }
        });
        return std::make_pair(motors.array, jacobians.array);
      },
      c.chain);
}

std::pair<OutArray, OutArray> fk_geometric_batch(const PyChain& c,
                                                 const BatchArray& Q,
                                                 JacobianFrame frame,
                                                 int threads) {
  return std::visit(
      [&](const auto& chain) {
        using C = std::decay_t<decltype(chain)>;
        constexpr int N = C::joints_at_compile_time;
        const Eigen::Index dof = chain.dof();
        const double* q = checked_batch(Q, dof, "fk_geometric_batch: Q");
        const std::size_t n = Q.shape(0);
        OutBuffer motors = new_array({n, 8});
        OutBuffer jacobians = new_array({n, 6, static_cast<std::size_t>(dof)});
        parallel_for(n, threads, [&](std::size_t begin, std::size_t end) {
          typename C::GeometricJacobian J(6, dof);
          for (std::size_t i = begin; i < end; ++i) {
            const Motor<double> M = chain.end_effector(ConfigMap<C>(q + i * dof, dof), &J, frame);
            std::copy(M.c.begin(), M.c.end(), motors.data + 8 * i);
            RowMajorBlock<6, N>(jacobians.data + 6 * dof * i, 6, dof) = J;
          }
        });
        return std::make_pair(motors.array, jacobians.array);
      },
      c.chain);
}

}  // namespace

void bind_batch(nb::module_& m) {
  m.def("fk_batch", &fk_batch, nb::arg("chain"), nb::arg("Q"), nb::arg("threads") = 1,
        "End-effector motors of every row of Q (n, dof) float64 C-contiguous: (n, 8). Runs "
        "without the GIL; threads = 0 uses one thread per core.");
  m.def("fk_jacobian_batch", &fk_jacobian_batch, nb::arg("chain"), nb::arg("Q"),
        nb::arg("threads") = 1,
        "Motors (n, 8) and analytic Jacobians dM/dq (n, 8, dof) of every row of Q.");
  m.def("fk_geometric_batch", &fk_geometric_batch, nb::arg("chain"), nb::arg("Q"),
        nb::arg("frame") = JacobianFrame::world_aligned, nb::arg("threads") = 1,
        "Motors (n, 8) and geometric Jacobians (n, 6, dof), rows [linear; angular].");
}

}  // namespace conga::python
