// Rigid-body dynamics of a chain (RNEA, CRBA, ABA, forward dynamics, energies), single calls and
// batches over (n, dof) arrays without the GIL.
#include "conga/dynamics.hpp"
#include "common.hpp"

namespace conga::python {

namespace {

/// A model and its own evaluation scratch (Data); the GIL serialises the single calls, and every
/// batch thread makes a Data of its own.
template <int N>
struct ModelWithData {
  dynamics::Model<double, N> model;
  dynamics::Data<double, N> data;
  explicit ModelWithData(const Chain<double, N>& chain)
      : model(dynamics::model_from_chain(chain)), data(model) {}
  ModelWithData(const ModelWithData& other) : model(other.model), data(model) {}
};

struct PyModel {
  std::variant<ModelWithData<7>, ModelWithData<6>, ModelWithData<Eigen::Dynamic>> m;
};

template <class F>
decltype(auto) visit(PyModel& p, F&& f) {
  return std::visit(std::forward<F>(f), p.m);
}

template <class MD>
void check_q(const MD& md, const VectorArg& v, const char* what) {
  if (v.size() != md.model.dof())
    throw std::invalid_argument(std::string(what) + ": expected " + std::to_string(md.model.dof()) +
                                " values, got " + std::to_string(v.size()));
}

/// One batch of an n-row function of up to three (n, dof) inputs, writing `out_cols` values per
/// row. fn(model, data, q, qd, qdd, out) for each row.
template <class Fn>
OutArray batch(PyModel& p,
               const BatchArray& A,
               const BatchArray* B,
               const BatchArray* C,
               bool square_out,
               int threads,
               const char* what,
               Fn fn) {
  return visit(p, [&](auto& md) {
    using MD = std::decay_t<decltype(md)>;
    const Eigen::Index dof = md.model.dof();
    const std::string name(what);
    const double* a = checked_batch(A, dof, (name + ": q").c_str());
    const Eigen::Index n = static_cast<Eigen::Index>(A.shape(0));
    const double* b = B ? checked_batch(*B, n, dof, (name + ": qd").c_str()) : nullptr;
    const double* c = C ? checked_batch(*C, n, dof, (name + ": third argument").c_str()) : nullptr;
    const std::size_t un = static_cast<std::size_t>(n), ud = static_cast<std::size_t>(dof);
    OutBuffer out = square_out ? new_array({un, ud, ud}) : new_array({un, ud});
    const std::size_t stride = square_out ? ud * ud : ud;
    parallel_for(un, threads, [&](std::size_t begin, std::size_t end) {
      auto data = decltype(md.data)(md.model);
      for (std::size_t i = begin; i < end; ++i) {
        using Map = Eigen::Map<const Eigen::VectorXd>;
        const Map q(a + i * ud, dof);
        const Map qd(b ? b + i * ud : a, dof);
        const Map x(c ? c + i * ud : a, dof);
        fn(md.model, data, q, qd, x, out.data + i * stride);
      }
    });
    (void)sizeof(MD);
    return out.array;
  });
}

}  // namespace

void bind_dynamics(nb::module_& m) {
  nb::class_<PyModel>(m, "DynamicsModel", nb::is_weak_referenceable(),
                      "Rigid-body dynamics of a chain (inertials, base pose and gravity taken "
                      "from it; gravity -9.81 z in the world).")
      .def(
          "__init__",
          [](PyModel* self, const PyChain& c) {
            std::visit(
                [&](const auto& chain) {
                  using C = std::decay_t<decltype(chain)>;
                  new (self) PyModel{ModelWithData<C::joints_at_compile_time>(chain)};
                },
                c.chain);
          },
          nb::arg("chain"))
      .def_prop_ro("dof",
                   [](PyModel& p) { return visit(p, [](auto& md) { return md.model.dof(); }); })
      .def_prop_rw(
          "gravity",
          [](PyModel& p) {
            return visit(p, [](auto& md) { return Eigen::Vector3d(md.model.gravity()); });
          },
          [](PyModel& p, const VectorArg& g) {
            check_size(g, 3, "DynamicsModel.gravity");
            visit(p, [&](auto& md) { md.model.set_gravity(Eigen::Vector3d(g)); });
          },
          "Gravity in the world frame [m/s^2].")
      .def(
          "rnea",
          [](PyModel& p, const VectorArg& q, const VectorArg& qd, const VectorArg& qdd) {
            return visit(p, [&](auto& md) {
              return Eigen::VectorXd(dynamics::rnea(md.model, md.data, q, qd, qdd));
            });
          },
          nb::arg("q"), nb::arg("qd"), nb::arg("qdd"),
          "Inverse dynamics tau = M(q) qdd + C(q, qd) qd + g(q) [N m].")
      .def(
          "gravity_torque",
          [](PyModel& p, const VectorArg& q) {
            return visit(p, [&](auto& md) {
              return Eigen::VectorXd(dynamics::gravity_torque(md.model, md.data, q));
            });
          },
          nb::arg("q"))
      .def(
          "nonlinear_effects",
          [](PyModel& p, const VectorArg& q, const VectorArg& qd) {
            return visit(p, [&](auto& md) {
              return Eigen::VectorXd(dynamics::nonlinear_effects(md.model, md.data, q, qd));
            });
          },
          nb::arg("q"), nb::arg("qd"), "C(q, qd) qd + g(q).")
      .def(
          "mass_matrix",
          [](PyModel& p, const VectorArg& q) {
            return visit(
                p, [&](auto& md) { return numpy_of(dynamics::mass_matrix(md.model, md.data, q)); });
          },
          nb::arg("q"), "M(q) (CRBA), dof x dof.")
      .def(
          "aba",
          [](PyModel& p, const VectorArg& q, const VectorArg& qd, const VectorArg& tau) {
            return visit(p, [&](auto& md) {
              return Eigen::VectorXd(dynamics::aba(md.model, md.data, q, qd, tau));
            });
          },
          nb::arg("q"), nb::arg("qd"), nb::arg("tau"), "qdd by the articulated-body algorithm.")
      .def(
          "forward_dynamics",
          [](PyModel& p, const VectorArg& q, const VectorArg& qd, const VectorArg& tau) {
            return visit(p, [&](auto& md) {
              return Eigen::VectorXd(dynamics::forward_dynamics(md.model, md.data, q, qd, tau));
            });
          },
          nb::arg("q"), nb::arg("qd"), nb::arg("tau"), "qdd = M^-1 (tau - C qd - g) (CRBA).")
      .def(
          "kinetic_energy",
          [](PyModel& p, const VectorArg& q, const VectorArg& qd) {
            return visit(
                p, [&](auto& md) { return dynamics::kinetic_energy(md.model, md.data, q, qd); });
          },
          nb::arg("q"), nb::arg("qd"))
      .def(
          "potential_energy",
          [](PyModel& p, const VectorArg& q) {
            return visit(
                p, [&](auto& md) { return dynamics::potential_energy(md.model, md.data, q); });
          },
          nb::arg("q"))
      .def(
          "rnea_batch",
          [](PyModel& p, const BatchArray& q, const BatchArray& qd, const BatchArray& qdd,
             int threads) {
            return batch(p, q, &qd, &qdd, false, threads, "rnea_batch",
                         [](const auto& model, auto& data, const auto& a, const auto& b,
                            const auto& c, double* out) {
                           const auto& tau = dynamics::rnea(model, data, a, b, c);
                           std::copy(tau.data(), tau.data() + tau.size(), out);
                         });
          },
          nb::arg("q"), nb::arg("qd"), nb::arg("qdd"), nb::arg("threads") = 1,
          "rnea of every row: (n, dof) each, float64 C-contiguous; returns (n, dof).")
      .def(
          "forward_dynamics_batch",
          [](PyModel& p, const BatchArray& q, const BatchArray& qd, const BatchArray& tau,
             int threads) {
            return batch(p, q, &qd, &tau, false, threads, "forward_dynamics_batch",
                         [](const auto& model, auto& data, const auto& a, const auto& b,
                            const auto& c, double* out) {
                           const auto& qdd = dynamics::forward_dynamics(model, data, a, b, c);
                           std::copy(qdd.data(), qdd.data() + qdd.size(), out);
                         });
          },
          nb::arg("q"), nb::arg("qd"), nb::arg("tau"), nb::arg("threads") = 1)
      .def(
          "mass_matrix_batch",
          [](PyModel& p, const BatchArray& q, int threads) {
            return batch(p, q, nullptr, nullptr, true, threads, "mass_matrix_batch",
                         [](const auto& model, auto& data, const auto& a, const auto&, const auto&,
                            double* out) {
                           const auto& M = dynamics::mass_matrix(model, data, a);
                           // Symmetric: column-major storage equals row-major.
                           std::copy(M.data(), M.data() + M.size(), out);
                         });
          },
          nb::arg("q"), nb::arg("threads") = 1, "M(q) of every row: (n, dof, dof).");
}

}  // namespace conga::python
