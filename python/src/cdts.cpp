// The cooperative dual-task space: the DualArmWorkspace of two chains (7 + 7, 6 + 6 or 7 + 6
// joints, the sizes conga::precompiled compiles) with every quantity and Jacobian, and batches.
#include <nanobind/stl/pair.h>
#include <nanobind/stl/shared_ptr.h>

#include "common.hpp"
#include "multivector.hpp"

namespace conga::python {

namespace {

template <int N1, int N2>
AnyWorkspace make_workspace(const Chain<double, N1>& a, const Chain<double, N2>& b) {
  return std::make_shared<cdts::DualArmWorkspace<double, N1, N2>>(
      cdts::DualArm<double, N1, N2>(a, b));
}

AnyWorkspace workspace_of(const PyChain& arm1, const PyChain& arm2) {
  return std::visit(
      [](const auto& a, const auto& b) -> AnyWorkspace {
        constexpr int N1 = std::decay_t<decltype(a)>::joints_at_compile_time;
        constexpr int N2 = std::decay_t<decltype(b)>::joints_at_compile_time;
        if constexpr ((N1 == 7 && N2 == 7) || (N1 == 6 && N2 == 6) || (N1 == 7 && N2 == 6)) {
          return make_workspace<N1, N2>(a, b);
        } else {
          throw std::invalid_argument(
              "DualArmWorkspace: arms of " + std::to_string(a.dof()) + " + " +
              std::to_string(b.dof()) +
              " joints; the Python bindings provide 7 + 7, 6 + 6 and 7 + 6 (the sizes "
              "conga::precompiled compiles)");
        }
      },
      arm1.chain, arm2.chain);
}

template <class F>
decltype(auto) visit(const PyWorkspace& w, F&& f) {
  return std::visit([&](const auto& ptr) -> decltype(auto) { return f(*ptr); }, w.workspace);
}

template <class W>
void set_q(W& ws, const VectorArg& q, const char* what) {
  if (q.size() != ws.dof())
    throw std::invalid_argument(std::string(what) + ": expected " + std::to_string(ws.dof()) +
                                " joint values [q1; q2], got " + std::to_string(q.size()));
  if (!q.allFinite()) throw std::invalid_argument(std::string(what) + ": q has a non-finite entry");
  ws.set_configuration(q);
}

/// The workspace itself: every accessor throws (RuntimeError) before a configuration is set.
template <class W>
W& configured(W& ws) {
  return ws;
}

/// Registers a method taking no argument beyond the workspace.
#define CONGA_WS_GETTER(name, expr, doc) \
  def(                                   \
      name,                              \
      [](const PyWorkspace& w) {         \
        return visit(w, [&](auto& ws_) { \
          auto& ws = configured(ws_);    \
          return expr;                   \
        });                              \
      },                                 \
      doc)
#define CONGA_WS_CHART(name, expr, doc)             \
  def(                                              \
      name,                                         \
      [](const PyWorkspace& w, cdts::Chart chart) { \
        return visit(w, [&](auto& ws_) {            \
          auto& ws = configured(ws_);               \
          return expr;                              \
        });                                         \
      },                                            \
      nb::arg("chart") = cdts::Chart::decoupled, doc)

/// Per-row CDTS quantities of (n, dof) configurations, each thread in its own workspace.
std::pair<OutArray, OutArray> motor_batch(const PyWorkspace& w,
                                          const BatchArray& Q,
                                          cdts::Motion motion,
                                          cdts::Chart chart,
                                          int threads) {
  return visit(w, [&](auto& ws) {
    using W = std::decay_t<decltype(ws)>;
    const Eigen::Index dof = ws.dof();
    const double* q = checked_batch(Q, dof, "DualArmWorkspace.motor_batch: Q");
    const std::size_t n = Q.shape(0), ud = static_cast<std::size_t>(dof);
    OutBuffer motors = new_array({n, 8});
    OutBuffer jacobians = new_array({n, 8, ud});
    parallel_for(n, threads, [&](std::size_t begin, std::size_t end) {
      W local(ws.system());
      for (std::size_t i = begin; i < end; ++i) {
        local.set_configuration(Eigen::Map<const Eigen::VectorXd>(q + i * ud, dof));
        const auto& J = local.motor_jacobian(motion, chart);
        const Motor<double>& M = local.motor(motion, chart);
        std::copy(M.c.begin(), M.c.end(), motors.data + 8 * i);
        RowMajorMap(jacobians.data + 8 * ud * i, 8, dof) = J;
      }
    });
    return std::make_pair(motors.array, jacobians.array);
  });
}

}  // namespace

void bind_cdts(nb::module_& m) {
  nb::enum_<cdts::Chart>(m, "Chart", "Chart of the absolute motor's half motion.")
      .value("decoupled", cdts::Chart::decoupled,
             "exp(B_t) exp(B_r): the absolute position is the midpoint of the end effectors.")
      .value("screw", cdts::Chart::screw, "The screw logarithm (constant-twist half motion).");
  nb::enum_<cdts::Motion>(m, "Motion")
      .value("arm1", cdts::Motion::arm1, "M1, arm 1's end effector in the world")
      .value("arm2", cdts::Motion::arm2, "M2")
      .value("relative", cdts::Motion::relative, "M_r = M2~ M1, frame 1 in frame 2")
      .value("absolute", cdts::Motion::absolute, "M_a = M2 M_{r/2}, in the world");

  nb::class_<PyWorkspace>(m, "DualArmWorkspace", nb::is_weak_referenceable(),
                          "Every CDTS quantity of two arms at one configuration q = [q1; q2], "
                          "computed on demand and cached until q changes. Holds its own copy of "
                          "both chains.")
      .def(
          "__init__",
          [](PyWorkspace* self, const PyChain& arm1, const PyChain& arm2) {
            new (self) PyWorkspace{workspace_of(arm1, arm2)};
          },
          nb::arg("arm1"), nb::arg("arm2"), "From two chains with their base motors set.")
      .def_prop_ro("dof",
                   [](const PyWorkspace& w) { return visit(w, [](auto& ws) { return ws.dof(); }); })
      .def_prop_ro("dof1",
                   [](const PyWorkspace& w) {
                     return visit(w, [](auto& ws) { return ws.system().dof1(); });
                   })
      .def_prop_ro("dof2",
                   [](const PyWorkspace& w) {
                     return visit(w, [](auto& ws) { return ws.system().dof2(); });
                   })
      .def(
          "set_configuration",
          [](const PyWorkspace& w, const VectorArg& q) {
            visit(w, [&](auto& ws) { set_q(ws, q, "DualArmWorkspace.set_configuration"); });
          },
          nb::arg("q"), "Sets q = [q1; q2] (nothing is computed yet).")
      .def("configuration",
           [](const PyWorkspace& w) {
             return visit(w, [](auto& ws) { return Eigen::VectorXd(ws.configuration()); });
           })
      .def("lower_limits",
           [](const PyWorkspace& w) {
             return visit(w, [](auto& ws) { return Eigen::VectorXd(ws.system().lower_limits()); });
           })
      .def("upper_limits",
           [](const PyWorkspace& w) {
             return visit(w, [](auto& ws) { return Eigen::VectorXd(ws.system().upper_limits()); });
           })
      .CONGA_WS_GETTER("motor1", Motor<double>(ws.motor1()), "M1 (world frame).")
      .CONGA_WS_GETTER("motor2", Motor<double>(ws.motor2()), "M2 (world frame).")
      .CONGA_WS_GETTER("relative_motor", Motor<double>(ws.relative_motor()), "M_r = M2~ M1.")
      .CONGA_WS_GETTER("relative_motor_jacobian", numpy_of(ws.relative_motor_jacobian()),
                       "dM_r/dq, 8 x dof.")
      .CONGA_WS_CHART("absolute_motor", Motor<double>(ws.absolute_motor(chart)), "M_a.")
      .CONGA_WS_CHART("absolute_motor_jacobian", numpy_of(ws.absolute_motor_jacobian(chart)),
                      "dM_a/dq, 8 x dof.")
      .CONGA_WS_CHART("absolute_translator",
                      Eigen::Vector4d(Eigen::Map<const Eigen::Vector4d>(
                          ws.absolute_translator(chart).c.data())),
                      "T_a coefficients {1, e1inf, e2inf, e3inf}.")
      .CONGA_WS_CHART("absolute_translator_jacobian",
                      numpy_of(ws.absolute_translator_jacobian(chart)), "dT_a/dq, 4 x dof.")
      .CONGA_WS_GETTER("point1", to_dense(ws.point1()), "X1 = M1 e0 M1~.")
      .CONGA_WS_GETTER("point2", to_dense(ws.point2()), "X2.")
      .CONGA_WS_GETTER("point1_jacobian", numpy_of(ws.point1_jacobian()), "dX1/dq1, 5 x dof1.")
      .CONGA_WS_GETTER("point2_jacobian", numpy_of(ws.point2_jacobian()), "dX2/dq2, 5 x dof2.")
      .CONGA_WS_GETTER("cooperative_pointpair", to_dense(ws.cooperative_pointpair()),
                       "P = X1 ^ X2.")
      .CONGA_WS_GETTER("cooperative_pointpair_jacobian",
                       numpy_of(ws.cooperative_pointpair_jacobian()), "dP/dq, 10 x dof.")
      .def(
          "motor",
          [](const PyWorkspace& w, cdts::Motion motion, cdts::Chart chart) {
            return visit(
                w, [&](auto& ws) { return Motor<double>(configured(ws).motor(motion, chart)); });
          },
          nb::arg("motion"), nb::arg("chart") = cdts::Chart::decoupled)
      .def(
          "motor_jacobian",
          [](const PyWorkspace& w, cdts::Motion motion, cdts::Chart chart) {
            return visit(w, [&](auto& ws) {
              return numpy_of(configured(ws).motor_jacobian(motion, chart));
            });
          },
          nb::arg("motion"), nb::arg("chart") = cdts::Chart::decoupled,
          "Jacobian of M1, M2, M_r or M_a with respect to all of q, 8 x dof.")
      .def(
          "relative_twist_jacobian",
          [](const PyWorkspace& w, JacobianFrame frame) {
            return visit(w, [&](auto& ws) {
              return numpy_of(configured(ws).relative_twist_jacobian(frame));
            });
          },
          nb::arg("frame") = JacobianFrame::world_aligned)
      .def(
          "absolute_twist_jacobian",
          [](const PyWorkspace& w, cdts::Chart chart, JacobianFrame frame) {
            return visit(w, [&](auto& ws) {
              return numpy_of(configured(ws).absolute_twist_jacobian(chart, frame));
            });
          },
          nb::arg("chart") = cdts::Chart::decoupled,
          nb::arg("frame") = JacobianFrame::world_aligned)
      .def("motor_batch", &motor_batch, nb::arg("Q"), nb::arg("motion"),
           nb::arg("chart") = cdts::Chart::decoupled, nb::arg("threads") = 1,
           "Motor (n, 8) and Jacobian (n, 8, dof) of M1, M2, M_r or M_a for every row of Q "
           "(n, dof), without the GIL; each thread evaluates in its own workspace.");
}

}  // namespace conga::python
