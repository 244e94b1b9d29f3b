// conga::optim's iLQR for MPC (paper eq. 26) in Python: IlqrOptions, IlqrSummary, the optimal
// control problem OcpModel and IlqrSolver, for the dual-arm configuration of the paper (n_q = 14,
// state [q; q̇] of 28, control q̈ of 14: the instantiation conga::sim's plate controller uses).
// Terms are conga's residuals (evaluated in C++) or Python callables f(node, q, want_jacobian).
#include <optional>
#include <string>
#include <vector>

#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include "common.hpp"
#include "conga/optim/ilqr.hpp"
#include "python_terms.hpp"

namespace conga::python {

namespace {

constexpr int kNq = 14, kNx = 28, kNu = 14;
using Model = optim::OcpModel<kNq, kNx, kNu>;
using Solver = optim::IlqrSolver<kNq, kNx, kNu>;
using State = Model::State;
using Control = Model::Control;
using Configuration = Model::Configuration;

/// The Python OcpModel: the C++ model and the Python callables among its terms.
struct PyOcp {
  PyOcp(int horizon, double dt, optim::Discretization d)
      : model(horizon, optim::DoubleIntegrator{dt, d}) {}
  Model model;
  std::shared_ptr<PythonTerms> python = std::make_shared<PythonTerms>();
};

PyType_Slot ocp_slots[] = {{Py_tp_traverse, reinterpret_cast<void*>(traverse_python_terms<PyOcp>)},
                           {Py_tp_clear, reinterpret_cast<void*>(clear_python_terms<PyOcp>)},
                           {0, nullptr}};

/// A conga residual (type-erased over a 14-joint workspace) as a configuration term. The copy of
/// q into a dynamic vector reuses its storage, so evaluating allocates nothing after the first
/// call.
struct ResidualTerm {
  std::function<bool(const Eigen::VectorXd&, Eigen::Ref<Eigen::VectorXd>, PyResidual::Ref*)> fn;
  mutable Eigen::VectorXd q_dynamic;

  bool operator()(const Configuration& q, optim::ValueRef value, optim::JacobianRef<kNq>* J) const {
    q_dynamic = q;
    if (J == nullptr) return fn(q_dynamic, value, nullptr);
    PyResidual::Ref ref(*J);
    return fn(q_dynamic, value, &ref);
  }
};

/// A Python callable f(node, q, want_jacobian) -> r | (r, J) | None as a configuration term.
struct OcpPythonTerm {
  std::shared_ptr<PythonTerms> terms;
  std::size_t index;
  int rows;
  std::string name;

  bool operator()(int node,
                  const Configuration& q,
                  optim::ValueRef value,
                  optim::JacobianRef<kNq>* J) const {
    const auto call = [&](const nb::object& f, bool want_jacobian) {
      return f(node, Eigen::VectorXd(q), want_jacobian);
    };
    if (J == nullptr)
      return evaluate_python_term(*terms, index, name, rows, kNq, call, value, nullptr);
    PyResidual::Ref ref(*J);
    return evaluate_python_term(*terms, index, name, rows, kNq, call, value, &ref);
  }
};

ResidualTerm residual_term(const PyResidual& r, const char* where) {
  if (r.dof != kNq)
    throw std::invalid_argument(std::string(where) + ": the residual is over " +
                                std::to_string(r.dof) + " joints, the model has " +
                                std::to_string(kNq));
  return ResidualTerm{r.evaluate, Eigen::VectorXd(kNq)};
}

template <int N>
Eigen::Matrix<double, N, 1> fixed(const VectorArg& v, const char* what, bool finite = true) {
  check_size(v, N, what);
  if (finite && !v.allFinite())
    throw std::invalid_argument(std::string(what) + ": the values must be finite");
  return v;
}

template <int N>
void check_limits(const Eigen::Matrix<double, N, 1>& lower,
                  const Eigen::Matrix<double, N, 1>& upper,
                  const char* where) {
  if (lower.hasNaN() || upper.hasNaN() || (lower.array() > upper.array()).any())
    throw std::invalid_argument(std::string(where) +
                                ": limits contain NaN or a lower limit exceeds its upper");
}

/// A vector of fixed-size vectors as an (n, N) array.
template <class V>
OutArray rows_of(const std::vector<V>& v, int cols) {
  OutBuffer out = new_array({v.size(), static_cast<std::size_t>(cols)});
  for (std::size_t k = 0; k < v.size(); ++k)
    Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, 1>>(out.data + k * cols, cols) = v[k];
  return out.array;
}

std::vector<Control> controls_from(const PyOcp& p, const Eigen::MatrixXd& U, const char* where) {
  if (U.rows() != p.model.horizon() || U.cols() != kNu)
    throw std::invalid_argument(std::string(where) + ": expected shape (" +
                                std::to_string(p.model.horizon()) + ", " + std::to_string(kNu) +
                                "), got (" + std::to_string(U.rows()) + ", " +
                                std::to_string(U.cols()) + ")");
  if (!U.allFinite()) throw std::invalid_argument(std::string(where) + ": controls are not finite");
  std::vector<Control> out(static_cast<std::size_t>(U.rows()));
  for (Eigen::Index k = 0; k < U.rows(); ++k)
    out[static_cast<std::size_t>(k)] = U.row(k).transpose();
  return out;
}

}  // namespace

void bind_ilqr(nb::module_& m) {
  nb::enum_<optim::IlqrStatus>(m, "IlqrStatus", "Why the iLQR solver stopped.")
      .value("converged", optim::IlqrStatus::converged)
      .value("max_iterations", optim::IlqrStatus::max_iterations)
      .value("stalled", optim::IlqrStatus::stalled)
      .value("infeasible", optim::IlqrStatus::infeasible)
      .value("bad_input", optim::IlqrStatus::bad_input)
      .value("numerical_failure", optim::IlqrStatus::numerical_failure);
  nb::enum_<optim::Discretization>(m, "Discretization",
                                   "How the double integrator q'' = u is discretised.")
      .value("exact", optim::Discretization::exact)
      .value("semi_implicit_euler", optim::Discretization::semi_implicit_euler);

  using O = optim::IlqrOptions;
  nb::class_<O>(m, "IlqrOptions", "Settings of the iLQR solver (docs/math/ilqr.md).")
      .def(nb::init<>())
      .def_rw("max_iterations", &O::max_iterations)
      .def_rw("gradient_tolerance", &O::gradient_tolerance)
      .def_rw("rounding_tolerance", &O::rounding_tolerance)
      .def_rw("initial_regularization", &O::initial_regularization)
      .def_rw("min_regularization", &O::min_regularization)
      .def_rw("max_regularization", &O::max_regularization)
      .def_rw("regularization_factor", &O::regularization_factor)
      .def_rw("min_decrease_ratio", &O::min_decrease_ratio)
      .def_rw("min_step", &O::min_step)
      .def_rw("box_qp_max_iterations", &O::box_qp_max_iterations)
      .def_rw("box_qp_tolerance", &O::box_qp_tolerance)
      .def_rw("initial_penalty", &O::initial_penalty)
      .def_rw("penalty_increase_factor", &O::penalty_increase_factor)
      .def_rw("max_penalty", &O::max_penalty)
      .def_rw("constraint_tolerance", &O::constraint_tolerance)
      .def_rw("inner_gradient_tolerance", &O::inner_gradient_tolerance)
      .def_rw("inner_max_iterations", &O::inner_max_iterations)
      .def("is_valid", &O::is_valid);

  using S = optim::IlqrSummary;
  nb::class_<S>(m, "IlqrSummary", "What an iLQR solve did.")
      .def_ro("status", &S::status)
      .def_prop_ro("message", [](const S& s) { return std::string(s.message); })
      .def_ro("iterations", &S::iterations)
      .def_ro("accepted_steps", &S::accepted_steps)
      .def_ro("outer_iterations", &S::outer_iterations)
      .def_ro("backward_failures", &S::backward_failures)
      .def_ro("initial_cost", &S::initial_cost)
      .def_ro("final_cost", &S::final_cost)
      .def_ro("gradient_norm", &S::gradient_norm)
      .def_ro("constraint_violation", &S::constraint_violation)
      .def_ro("expected_decrease", &S::expected_decrease)
      .def_ro("last_step", &S::last_step)
      .def_ro("regularization", &S::regularization)
      .def_ro("penalty", &S::penalty)
      .def_ro("active_control_limits", &S::active_control_limits)
      .def_ro("cost_history", &S::cost_history)
      .def("success", &S::success)
      .def("brief_report", &S::brief_report)
      .def("__repr__", [](const S& s) { return "conga.IlqrSummary(" + s.brief_report() + ")"; });

  nb::class_<PyOcp>(
      m, "OcpModel",
      "The optimal control problem of eq. 26 for the dual-arm rig: state x = [q; qd] (28), "
      "control u = qdd (14), double-integrator dynamics, N running nodes and a terminal node. "
      "Costs 1/2 sum_k w_k |r(q_k)|^2 of conga residuals (evaluated in C++) or Python callables, "
      "a diagonal state regularisation, 1/2 u'Ru; control and state limits; equality "
      "constraints.",
      nb::type_slots(ocp_slots), nb::is_weak_referenceable())
      .def(nb::init<int, double, optim::Discretization>(), nb::arg("horizon"), nb::arg("dt"),
           nb::arg("discretization") = optim::Discretization::exact,
           "ValueError for dt <= 0 or not finite, or a negative horizon.")
      .def_prop_ro("horizon", [](const PyOcp& p) { return p.model.horizon(); })
      .def_prop_ro("dt", [](const PyOcp& p) { return p.model.double_integrator().dt; })
      .def_prop_ro("configuration_size",
                   [](const PyOcp& p) { return p.model.configuration_size(); })
      .def_prop_ro("state_size", [](const PyOcp& p) { return p.model.state_size(); })
      .def_prop_ro("control_size", [](const PyOcp& p) { return p.model.control_size(); })
      .def_prop_ro("num_configuration_terms",
                   [](const PyOcp& p) { return p.model.configuration_terms().size(); })
      .def_prop_ro("num_constraint_terms",
                   [](const PyOcp& p) { return p.model.constraint_terms().size(); })
      .def_prop_ro("has_python_terms", [](const PyOcp& p) { return !p.python->callables.empty(); })
      .def(
          "add_residual",
          [](PyOcp& p, const PyResidual& r, double running, double terminal,
             const std::string& name) {
            return p.model.add_configuration_residual(
                r.rows, residual_term(r, "OcpModel.add_residual"),
                optim::NodeWeights{running, terminal}, name.empty() ? r.kind : name);
          },
          nb::arg("residual"), nb::arg("running") = 1.0, nb::arg("terminal") = 1.0,
          nb::arg("name") = "",
          "Adds 1/2 w |r(q)|^2 of a conga residual over the 14 joints (weight `running` on nodes "
          "0..N-1, `terminal` on node N). Returns the term's index.")
      .def(
          "add_python_residual",
          [](PyOcp& p, int rows, nb::callable f, double running, double terminal,
             const std::string& name) {
            const int index = p.model.add_configuration_residual(
                rows, OcpPythonTerm{p.python, p.python->callables.size(), rows, name},
                optim::NodeWeights{running, terminal}, name);
            p.python->callables.push_back(nb::borrow(f));
            return index;
          },
          nb::arg("rows"), nb::arg("f"), nb::arg("running") = 1.0, nb::arg("terminal") = 1.0,
          nb::arg("name") = "python",
          "Adds f(node, q, want_jacobian) -> r, or (r, J) with J (rows, 14) when want_jacobian, "
          "or None (cannot evaluate here). An exception in f ends the solve and is re-raised.")
      .def(
          "add_constraint",
          [](PyOcp& p, const PyResidual& r, bool running, bool terminal, const std::string& name) {
            return p.model.add_configuration_constraint(
                r.rows, residual_term(r, "OcpModel.add_constraint"), running, terminal,
                name.empty() ? r.kind : name);
          },
          nb::arg("residual"), nb::arg("running") = true, nb::arg("terminal") = true,
          nb::arg("name") = "",
          "Equality constraint c(q) = 0 on nodes 1..N-1 (running) and N (terminal), by an "
          "augmented Lagrangian.")
      .def(
          "add_python_constraint",
          [](PyOcp& p, int rows, nb::callable f, bool running, bool terminal,
             const std::string& name) {
            const int index = p.model.add_configuration_constraint(
                rows, OcpPythonTerm{p.python, p.python->callables.size(), rows, name}, running,
                terminal, name);
            p.python->callables.push_back(nb::borrow(f));
            return index;
          },
          nb::arg("rows"), nb::arg("f"), nb::arg("running") = true, nb::arg("terminal") = true,
          nb::arg("name") = "python")
      .def(
          "set_configuration_weight",
          [](PyOcp& p, int term, int node, double weight) {
            p.model.set_configuration_weight(term, node, weight);
          },
          nb::arg("term"), nb::arg("node"), nb::arg("weight"),
          "Weight of configuration term `term` at node 0..N (IndexError out of range).")
      .def(
          "set_state_regularization",
          [](PyOcp& p, const VectorArg& reference, const VectorArg& weights, double running,
             double terminal) {
            p.model.set_state_regularization(
                fixed<kNx>(reference, "OcpModel.set_state_regularization: reference"),
                fixed<kNx>(weights, "OcpModel.set_state_regularization: weights"),
                optim::NodeWeights{running, terminal});
          },
          nb::arg("reference"), nb::arg("weights"), nb::arg("running") = 1.0,
          nb::arg("terminal") = 1.0,
          "1/2 s_k sum_m d_m (x_m - xhat_m)^2 with d = weights (28, >= 0), s_k = running or "
          "terminal.")
      .def(
          "set_control_weight",
          [](PyOcp& p, double w) {
            if (!(w >= 0.0) || !std::isfinite(w))
              throw std::invalid_argument(
                  "OcpModel.set_control_weight: the weight must be non-negative and finite");
            p.model.set_control_weight(w);
          },
          nb::arg("weight"), "R = weight * I in 1/2 u'Ru.")
      .def(
          "set_control_weight",
          [](PyOcp& p, const VectorArg& w) {
            const Control R = fixed<kNu>(w, "OcpModel.set_control_weight: weight");
            if ((R.array() < 0.0).any())
              throw std::invalid_argument("OcpModel.set_control_weight: negative weight");
            p.model.set_control_weight(R);
          },
          nb::arg("weight"), "R = diag(weight) (14 entries).")
      .def(
          "set_control_limits",
          [](PyOcp& p, const VectorArg& lower, const VectorArg& upper) {
            const Control lo = fixed<kNu>(lower, "OcpModel.set_control_limits: lower", false);
            const Control hi = fixed<kNu>(upper, "OcpModel.set_control_limits: upper", false);
            check_limits(lo, hi, "OcpModel.set_control_limits");
            p.model.set_control_limits(lo, hi);
          },
          nb::arg("lower"), nb::arg("upper"), "Box limits on u (+-inf for none).")
      .def(
          "set_state_limits",
          [](PyOcp& p, const VectorArg& lower, const VectorArg& upper) {
            const State lo = fixed<kNx>(lower, "OcpModel.set_state_limits: lower", false);
            const State hi = fixed<kNx>(upper, "OcpModel.set_state_limits: upper", false);
            check_limits(lo, hi, "OcpModel.set_state_limits");
            p.model.set_state_limits(lo, hi);
          },
          nb::arg("lower"), nb::arg("upper"), "Limits on x at nodes 1..N (+-inf for none).")
      .def(
          "step",
          [](const PyOcp& p, const VectorArg& x, const VectorArg& u) {
            State next;
            p.model.step(fixed<kNx>(x, "OcpModel.step: x", false),
                         fixed<kNu>(u, "OcpModel.step: u", false), next, nullptr, nullptr);
            return next;
          },
          nb::arg("x"), nb::arg("u"), "x' = f(x, u), the discretised double integrator.")
      .def(
          "check",
          [](const PyOcp& p, const VectorArg& x0) {
            check_size(x0, kNx, "OcpModel.check: x0");
            return std::string(p.model.check(State(x0)));
          },
          nb::arg("x0"), "'' when a solve can start from x0, else what is wrong.");

  nb::class_<Solver>(m, "IlqrSolver",
                     "Iterative LQR with control limits (box QP), state limits and equality "
                     "constraints (augmented Lagrangian), for MPC: shift() then solve() each "
                     "tick. Not thread-safe.")
      .def(nb::init<const O&>(), nb::arg("options") = O{})
      .def_prop_rw("options", &Solver::options, &Solver::set_options)
      .def(
          "solve",
          [](Solver& s, PyOcp& p, const VectorArg& x0, std::optional<Eigen::MatrixXd> controls) {
            const State x = fixed<kNx>(x0, "IlqrSolver.solve: x0");
            S summary;
            std::vector<Control> warm;
            if (controls.has_value())
              warm = controls_from(p, *controls, "IlqrSolver.solve: controls");
            const auto run = [&] {
              if (controls.has_value())
                s.solve(p.model, x, warm, summary);
              else
                s.solve(p.model, x, summary);
            };
            p.python->solve(run);
            return summary;
          },
          nb::arg("model"), nb::arg("x0"), nb::arg("controls") = nb::none(),
          "Minimises the model from x0 (28), starting from the solver's current controls or "
          "from `controls` (N, 14). Returns an IlqrSummary; without Python terms the solve runs "
          "without the GIL.")
      .def("shift", &Solver::shift,
           "MPC warm start: drop node 0 of the last solution, repeat the last control.")
      .def(
          "set_controls",
          [](Solver& s, const PyOcp& p, const Eigen::MatrixXd& U) {
            if (!s.set_controls(p.model, controls_from(p, U, "IlqrSolver.set_controls")))
              throw std::invalid_argument("IlqrSolver.set_controls: controls do not fit the model");
          },
          nb::arg("model"), nb::arg("controls"), "The controls (N, 14) the next solve starts from.")
      .def(
          "compute_gains",
          [](Solver& s, const PyOcp& p, const VectorArg& x0) {
            const State x = fixed<kNx>(x0, "IlqrSolver.compute_gains: x0");
            const bool ok = s.compute_gains(p.model, x);
            p.python->rethrow();
            return ok;
          },
          nb::arg("model"), nb::arg("x0"),
          "Rolls out the current controls from x0, linearises and runs one backward pass.")
      .def_prop_ro(
          "states", [](const Solver& s) { return rows_of(s.states(), kNx); },
          "x_0..x_N of the last solve, (N + 1, 28).")
      .def_prop_ro(
          "controls", [](const Solver& s) { return rows_of(s.controls(), kNu); },
          "u_0..u_{N-1}, (N, 14).")
      .def_prop_ro(
          "feedforward", [](const Solver& s) { return rows_of(s.feedforward(), kNu); },
          "k_0..k_{N-1} of the last backward pass, (N, 14).")
      .def_prop_ro(
          "cost_gradient", [](const Solver& s) { return rows_of(s.cost_gradient(), kNu); },
          "dJ/du_k at the last linearisation, (N, 14).")
      .def_prop_ro(
          "gains",
          [](const Solver& s) {
            const auto& K = s.gains();
            OutBuffer out =
                new_array({K.size(), static_cast<std::size_t>(kNu), static_cast<std::size_t>(kNx)});
            for (std::size_t k = 0; k < K.size(); ++k)
              Eigen::Map<Eigen::Matrix<double, kNu, kNx, Eigen::RowMajor>>(out.data +
                                                                           k * kNu * kNx) = K[k];
            return out.array;
          },
          "K_k of u = u_k + K_k (x - x_k), (N, 14, 28).")
      .def(
          "control_law",
          [](const Solver& s, const PyOcp& p, int k, const VectorArg& x) {
            Control u;
            s.control_law(p.model, k, fixed<kNx>(x, "IlqrSolver.control_law: x"), u);
            return u;
          },
          nb::arg("model"), nb::arg("node"), nb::arg("x"),
          "u_k + K_k (x - x_k), clamped to the control limits (IndexError for a bad node).")
      .def(
          "equality_multipliers",
          [](const Solver& s, int k) { return Eigen::VectorXd(s.equality_multipliers(k)); },
          nb::arg("node"));
}

}  // namespace conga::python
