// conga::optim in Python: Problem (conga's residuals at C++ speed, Python callables as terms),
// Options, Summary, Solver; and the Python Residual class with its constructors.
#include <optional>
#include <string>

#include <nanobind/stl/pair.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include "common.hpp"
#include "conga/optim/joint_change_residual.hpp"
#include "conga/optim/problem.hpp"
#include "conga/optim/solver.hpp"
#include "python_terms.hpp"
#include "residuals.hpp"

namespace conga::python {

namespace {

/// The Python Solver: conga's Options and one solver per problem size (the sizes of PyProblem).
struct PySolver {
  explicit PySolver(const optim::Options& o) : options(o) {}
  optim::Options options;
  optim::Solver<Eigen::Dynamic> dynamic;
  optim::Solver<7> seven;
  optim::Solver<14> fourteen;
  Eigen::VectorXd multipliers;

  template <int N>
  optim::Solver<N>& for_size() {
    if constexpr (N == 7)
      return seven;
    else if constexpr (N == 14)
      return fourteen;
    else
      return dynamic;
  }
};

PyType_Slot problem_slots[] = {
    {Py_tp_traverse, reinterpret_cast<void*>(traverse_python_terms<PyProblem>)},
    {Py_tp_clear, reinterpret_cast<void*>(clear_python_terms<PyProblem>)},
    {0, nullptr}};

template <class P>
constexpr int size_of = std::decay_t<P>::compile_time_variables;

/// A Python callable f(q, want_jacobian) -> r | (r, J) | None as a term of a Problem<N>.
template <int N>
struct PythonTerm {
  std::shared_ptr<PythonTerms> terms;
  std::size_t index;  ///< of the callable in terms->callables
  int rows;
  int n;
  std::string name;

  bool operator()(const optim::Vector<N>& q,
                  optim::ValueRef value,
                  optim::JacobianRef<N>* J) const {
    const auto call = [&](const nb::object& f, bool want_jacobian) {
      return f(Eigen::VectorXd(q), want_jacobian);
    };
    if (J == nullptr)
      return evaluate_python_term(*terms, index, name, rows, n, call, value, nullptr);
    PyResidual::Ref ref(*J);
    return evaluate_python_term(*terms, index, name, rows, n, call, value, &ref);
  }
};

void check_residual(const PyProblem& p, const PyResidual& r, const char* where) {
  if (r.dof != p.num_variables())
    throw std::invalid_argument(std::string(where) + ": the residual is over " +
                                std::to_string(r.dof) + " joints, the problem has " +
                                std::to_string(p.num_variables()) + " variables");
}

/// A Python Residual (type-erased over a dynamic q) as a term of a Problem<N> (a copy: the
/// problem keeps its own). For a fixed N, q is copied into storage the term keeps, so evaluating
/// allocates nothing after the first call.
template <int N>
struct ResidualTerm {
  std::function<bool(const Eigen::VectorXd&, Eigen::Ref<Eigen::VectorXd>, PyResidual::Ref*)> fn;
  mutable Eigen::VectorXd q_dynamic;

  bool operator()(const optim::Vector<N>& q,
                  optim::ValueRef value,
                  optim::JacobianRef<N>* J) const {
    const Eigen::VectorXd* qv = nullptr;
    if constexpr (N == Eigen::Dynamic) {
      qv = &q;
    } else {
      q_dynamic = q;
      qv = &q_dynamic;
    }
    if (J == nullptr) return fn(*qv, value, nullptr);
    PyResidual::Ref ref(*J);
    return fn(*qv, value, &ref);
  }
};

template <int N>
ResidualTerm<N> term_of(const PyResidual& r) {
  return ResidualTerm<N>{r.evaluate, Eigen::VectorXd(r.dof)};
}

PyResidual residual_on(const PyWorkspace& w, const ResidualRequest& request) {
  return std::visit(
      [&](const auto& ptr) {
        using W = typename std::decay_t<decltype(ptr)>::element_type;
        if constexpr (std::is_same_v<W, Workspace77>) {
          return make_residual_77(ptr, request);
        } else if constexpr (std::is_same_v<W, Workspace66>) {
          return make_residual_66(ptr, request);
        } else {
          return make_residual_76(ptr, request);
        }
      },
      w.workspace);
}

std::pair<Eigen::VectorXd, Eigen::MatrixXd> evaluate_residual(const PyResidual& r,
                                                              const VectorArg& q) {
  check_size(q, r.dof, "Residual.evaluate: q");
  Eigen::VectorXd value(r.rows);
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(r.rows, r.dof);
  PyResidual::Ref ref(J);
  const Eigen::VectorXd qv = q;
  const bool ok = r.evaluate(qv, value, &ref);
  if (!ok)
    throw std::domain_error("Residual.evaluate: '" + r.kind +
                            "' cannot be evaluated at this q (non-finite, or the end effectors "
                            "closer than its min_separation)");
  return {value, J};
}

}  // namespace

void bind_residuals(nb::module_& m) {
  using K = ResidualRequest::Kind;
  nb::class_<PyResidual>(m, "Residual", nb::is_weak_referenceable(),
                         "A residual term over the stacked q of a workspace (value and Jacobian "
                         "in one call); it shares the workspace's cached kinematics.")
      .def_ro("kind", &PyResidual::kind)
      .def_ro("rows", &PyResidual::rows)
      .def_ro("dof", &PyResidual::dof)
      .def("evaluate", &evaluate_residual, nb::arg("q"),
           "(r, J) at q; ValueError where the residual refuses to evaluate.");

  m.def(
      "cooperative_reaching_residual",
      [](const PyWorkspace& w, const Dense<double>& target, double min_separation) {
        ResidualRequest r{K::cooperative_reaching, target, {}, {}};
        r.value = min_separation;
        return residual_on(w, r);
      },
      nb::arg("workspace"), nb::arg("target"),
      nb::arg("min_separation") = cdts::kDefaultMinSeparation,
      "E = X_target ^ X1 ^ X2 (paper eq. 17-18) for a point target.");
  m.def(
      "containment_residual",
      [](const PyWorkspace& w, const Dense<double>& primitive, double min_separation) {
        ResidualRequest r{K::containment, primitive, {}, {}};
        r.value = min_separation;
        return residual_on(w, r);
      },
      nb::arg("workspace"), nb::arg("primitive"),
      nb::arg("min_separation") = cdts::kDefaultMinSeparation,
      "Both end effectors on a line, circle, plane or sphere (X_d ^ P).");
  m.def(
      "primitive_reaching_residual",
      [](const PyWorkspace& w, cdts::Motion motion, const Dense<double>& target,
         cdts::Chart chart) {
        ResidualRequest r{K::primitive_reaching, target, {}, {}};
        r.motion = motion;
        r.chart = chart;
        return residual_on(w, r);
      },
      nb::arg("workspace"), nb::arg("motion"), nb::arg("target"),
      nb::arg("chart") = cdts::Chart::decoupled,
      "The origin of frame `motion` onto a point, line, circle, plane or sphere.");
  m.def(
      "absolute_line_residual",
      [](const PyWorkspace& w, const Dense<double>& line, cdts::Chart chart) {
        ResidualRequest r{K::absolute_line, line, {}, {}};
        r.chart = chart;
        return residual_on(w, r);
      },
      nb::arg("workspace"), nb::arg("line"), nb::arg("chart") = cdts::Chart::decoupled);
  m.def(
      "line_alignment_residual",
      [](const PyWorkspace& w, const Dense<double>& line1, const Dense<double>& line2) {
        return residual_on(w, ResidualRequest{K::line_alignment, line1, line2, {}});
      },
      nb::arg("workspace"), nb::arg("line1"), nb::arg("line2"),
      "line1 (in end-effector frame 1) aligned with line2 (in frame 2).");
  m.def(
      "motor_target_residual",
      [](const PyWorkspace& w, cdts::Motion motion, const Motor<double>& target,
         cdts::Chart absolute_chart, cdts::Chart log_chart) {
        ResidualRequest r{K::motor_target, {}, {}, target};
        r.motion = motion;
        r.chart = absolute_chart;
        r.log_chart = log_chart;
        return residual_on(w, r);
      },
      nb::arg("workspace"), nb::arg("motion"), nb::arg("target"),
      nb::arg("absolute_chart") = cdts::Chart::decoupled, nb::arg("log_chart") = cdts::Chart::screw,
      "log(target~ M), 6 rows.");
  m.def(
      "distance_residual",
      [](const PyWorkspace& w, double distance) {
        ResidualRequest r{K::distance, {}, {}, {}};
        r.value = distance;
        return residual_on(w, r);
      },
      nb::arg("workspace"), nb::arg("distance"), "|x1 - x2|^2 - d^2 (paper eq. 21).");
  m.def(
      "joint_change_residual",
      [](const VectorArg& q0) {
        PyResidual out;
        optim::JointChangeResidual<Eigen::Dynamic> r{Eigen::VectorXd(q0)};
        out.kind = "joint_change";
        out.rows = r.rows();
        out.dof = r.rows();
        out.evaluate = [r](const Eigen::VectorXd& q, Eigen::Ref<Eigen::VectorXd> v,
                           PyResidual::Ref* J) { return r(q, v, J); };
        return out;
      },
      nb::arg("q0"), "r = q - q0 (the minimal-change term of eq. 23).");
}

void bind_optim(nb::module_& m) {
  nb::enum_<optim::Status>(m, "Status")
      .value("converged", optim::Status::converged)
      .value("max_iterations", optim::Status::max_iterations)
      .value("stalled", optim::Status::stalled)
      .value("infeasible", optim::Status::infeasible)
      .value("bad_input", optim::Status::bad_input)
      .value("numerical_failure", optim::Status::numerical_failure);

  nb::enum_<optim::ConstraintMethod>(m, "ConstraintMethod")
      .value("sqp", optim::ConstraintMethod::sqp)
      .value("augmented_lagrangian", optim::ConstraintMethod::augmented_lagrangian);

  using O = optim::Options;
  nb::class_<O>(m, "Options", "Settings of the Levenberg-Marquardt / augmented-Lagrangian solver.")
      .def(nb::init<>())
      .def_rw("constraint_method", &O::constraint_method)
      .def_rw("max_iterations", &O::max_iterations)
      .def_rw("function_tolerance", &O::function_tolerance)
      .def_rw("gradient_tolerance", &O::gradient_tolerance)
      .def_rw("parameter_tolerance", &O::parameter_tolerance)
      .def_rw("constraint_tolerance", &O::constraint_tolerance)
      .def_rw("initial_damping", &O::initial_damping)
      .def_rw("damping_increase_factor", &O::damping_increase_factor)
      .def_rw("damping_decrease_factor", &O::damping_decrease_factor)
      .def_rw("min_damping", &O::min_damping)
      .def_rw("max_damping", &O::max_damping)
      .def_rw("min_diagonal", &O::min_diagonal)
      .def_rw("max_diagonal", &O::max_diagonal)
      .def_rw("min_relative_diagonal", &O::min_relative_diagonal)
      .def_rw("min_relative_decrease", &O::min_relative_decrease)
      .def_rw("max_invalid_steps", &O::max_invalid_steps)
      .def_rw("initial_penalty", &O::initial_penalty)
      .def_rw("penalty_increase_factor", &O::penalty_increase_factor)
      .def_rw("max_penalty", &O::max_penalty)
      .def_rw("feasibility_decrease", &O::feasibility_decrease)
      .def_rw("infeasibility_tolerance", &O::infeasibility_tolerance)
      .def("is_valid", &O::is_valid);

  using S = optim::Summary;
  nb::class_<S>(m, "Summary", "What a solve did.")
      .def_ro("status", &S::status)
      .def_prop_ro("message", [](const S& s) { return std::string(s.message); })
      .def_ro("iterations", &S::iterations)
      .def_ro("accepted_steps", &S::accepted_steps)
      .def_ro("evaluations", &S::evaluations)
      .def_ro("initial_cost", &S::initial_cost)
      .def_ro("final_cost", &S::final_cost)
      .def_ro("constraint_violation", &S::constraint_violation)
      .def_ro("gradient_norm", &S::gradient_norm)
      .def_ro("penalty", &S::penalty)
      .def_ro("damping", &S::damping)
      .def_ro("active_bounds", &S::active_bounds)
      .def_ro("dominant_term", &S::dominant_term)
      .def_ro("dominant_value", &S::dominant_value)
      .def_ro("cost_history", &S::cost_history)
      .def_ro("constraint_history", &S::constraint_history)
      .def("success", &S::success)
      .def("brief_report", &S::brief_report)
      .def("__repr__", [](const S& s) { return "conga.Summary(" + s.brief_report() + ")"; });

  nb::class_<PyProblem>(m, "Problem",
                        "min 1/2 sum w_i |r_i(q)|^2 s.t. c(q) = 0, lower <= q <= upper.",
                        nb::type_slots(problem_slots), nb::is_weak_referenceable())
      .def(nb::init<int>(), nb::arg("num_variables"))
      .def_prop_ro("num_variables", &PyProblem::num_variables)
      .def_prop_ro("num_residual_rows",
                   [](const PyProblem& p) {
                     return p.visit([](const auto& q) { return q.num_residual_rows(); });
                   })
      .def_prop_ro("num_constraint_rows",
                   [](const PyProblem& p) {
                     return p.visit([](const auto& q) { return q.num_constraint_rows(); });
                   })
      .def(
          "add_residual",
          [](PyProblem& p, const PyResidual& r, double weight, const std::string& name) {
            check_residual(p, r, "Problem.add_residual");
            return p.visit([&](auto& problem) {
              return problem.add_residual(r.rows, term_of<size_of<decltype(problem)>>(r), weight,
                                          name.empty() ? r.kind : name);
            });
          },
          nb::arg("residual"), nb::arg("weight") = 1.0, nb::arg("name") = "",
          "Adds a conga residual (evaluated in C++, no Python in the loop).")
      .def(
          "add_constraint",
          [](PyProblem& p, const PyResidual& r, const std::string& name) {
            check_residual(p, r, "Problem.add_constraint");
            return p.visit([&](auto& problem) {
              return problem.add_constraint(r.rows, term_of<size_of<decltype(problem)>>(r),
                                            name.empty() ? r.kind : name);
            });
          },
          nb::arg("residual"), nb::arg("name") = "")
      .def(
          "add_python_residual",
          [](PyProblem& p, int rows, nb::callable f, double weight, const std::string& name) {
            const int n = p.num_variables();
            const int index = p.visit([&](auto& problem) {
              constexpr int N = size_of<decltype(problem)>;
              return problem.add_residual(
                  rows, PythonTerm<N>{p.python, p.python->callables.size(), rows, n, name}, weight,
                  name);
            });
            p.python->callables.push_back(nb::borrow(f));
            return index;
          },
          nb::arg("rows"), nb::arg("f"), nb::arg("weight") = 1.0, nb::arg("name") = "python",
          "Adds f(q, want_jacobian) -> r, or (r, J) when want_jacobian, or None (cannot "
          "evaluate here). An exception in f ends the solve and is re-raised by solve().")
      .def(
          "add_python_constraint",
          [](PyProblem& p, int rows, nb::callable f, const std::string& name) {
            const int n = p.num_variables();
            const int index = p.visit([&](auto& problem) {
              constexpr int N = size_of<decltype(problem)>;
              return problem.add_constraint(
                  rows, PythonTerm<N>{p.python, p.python->callables.size(), rows, n, name}, name);
            });
            p.python->callables.push_back(nb::borrow(f));
            return index;
          },
          nb::arg("rows"), nb::arg("f"), nb::arg("name") = "python")
      .def(
          "set_bounds",
          [](PyProblem& p, const VectorArg& lower, const VectorArg& upper) {
            check_size(lower, p.num_variables(), "Problem.set_bounds: lower");
            check_size(upper, p.num_variables(), "Problem.set_bounds: upper");
            if (lower.hasNaN() || upper.hasNaN() || (lower.array() > upper.array()).any())
              throw std::invalid_argument(
                  "Problem.set_bounds: bounds contain NaN or a lower bound exceeds its upper");
            p.visit([&](auto& problem) {
              using V = optim::Vector<size_of<decltype(problem)>>;
              problem.set_bounds(V(lower), V(upper));
            });
          },
          nb::arg("lower"), nb::arg("upper"))
      .def(
          "cost",
          [](PyProblem& p, const VectorArg& q) {
            check_size(q, p.num_variables(), "Problem.cost: q");
            const double c = p.visit([&](auto& problem) {
              return problem.cost(optim::Vector<size_of<decltype(problem)>>(q));
            });
            p.rethrow();
            return c;
          },
          nb::arg("q"));

  nb::class_<PySolver>(m, "Solver",
                       "conga's Levenberg-Marquardt solver with box limits and augmented-"
                       "Lagrangian equality constraints.")
      .def(nb::init<const O&>(), nb::arg("options") = O{})
      .def_rw("options", &PySolver::options)
      .def(
          "solve",
          [](PySolver& s, PyProblem& p, const VectorArg& q0) {
            check_size(q0, p.num_variables(), "Solver.solve: q0");
            S summary;
            Eigen::VectorXd result;
            const auto run = [&](auto& problem) {
              constexpr int N = size_of<decltype(problem)>;
              optim::Solver<N>& solver = s.template for_size<N>();
              solver.set_options(s.options);
              optim::Vector<N> q = q0;
              solver.solve(problem, q, summary);
              result = q;
              s.multipliers = solver.multipliers();
            };
            p.python->solve([&] { p.visit(run); });
            return std::make_pair(result, summary);
          },
          nb::arg("problem"), nb::arg("q0"),
          "(q, summary). Without Python terms the solve runs without the GIL.")
      .def_ro("multipliers", &PySolver::multipliers,
              "The equality-constraint multipliers of the last solve.");
}

}  // namespace conga::python
