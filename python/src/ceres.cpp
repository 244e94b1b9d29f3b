// The Ceres back-end of conga::optim in Python (built when conga has the conga::ceres component):
// the same Problem as conga.Solver, solved by Ceres' Levenberg-Marquardt with conga's analytic
// Jacobians (include/conga/optim/ceres.hpp).
#include <string>

#include <nanobind/stl/pair.h>
#include <nanobind/stl/string.h>

#include "common.hpp"
#include "conga/optim/ceres.hpp"
#include "python_terms.hpp"

namespace conga::python {

namespace {

/// The Python CeresSolver: conga's Options, the back-end's own options, Ceres' last report.
struct PyCeresSolver {
  optim::Options options;
  optim::CeresOptions ceres_options;
  std::string last_report;
};

}  // namespace

void bind_ceres(nb::module_& m) {
  nb::enum_<ceres::LinearSolverType>(m, "CeresLinearSolver",
                                     "Ceres' linear solver of the Levenberg-Marquardt steps.")
      .value("dense_qr", ceres::DENSE_QR)
      .value("dense_normal_cholesky", ceres::DENSE_NORMAL_CHOLESKY)
      .value("dense_schur", ceres::DENSE_SCHUR)
      .value("sparse_normal_cholesky", ceres::SPARSE_NORMAL_CHOLESKY)
      .value("iterative_schur", ceres::ITERATIVE_SCHUR)
      .value("cgnr", ceres::CGNR);

  using CO = optim::CeresOptions;
  nb::class_<CO>(m, "CeresOptions", "What the Ceres back-end takes besides Options.")
      .def(nb::init<>())
      .def_rw("linear_solver_type", &CO::linear_solver_type)
      .def_rw("max_outer_iterations", &CO::max_outer_iterations);

  nb::class_<PyCeresSolver>(m, "CeresSolver",
                            "conga's Problem solved by Ceres (box limits as parameter bounds, "
                            "equality constraints by an augmented-Lagrangian loop around "
                            "ceres::Solve). The same Options as conga.Solver.")
      .def(
          "__init__",
          [](PyCeresSolver* s, const optim::Options& o, const CO& c) {
            new (s) PyCeresSolver{o, c, {}};
          },
          nb::arg("options") = optim::Options{}, nb::arg("ceres_options") = CO{})
      .def_rw("options", &PyCeresSolver::options)
      .def_rw("ceres_options", &PyCeresSolver::ceres_options)
      .def_ro("last_ceres_report", &PyCeresSolver::last_report,
              "Ceres' BriefReport of the last ceres::Solve call.")
      .def(
          "solve",
          [](PyCeresSolver& s, PyProblem& p, const VectorArg& q0) {
            check_size(q0, p.num_variables(), "CeresSolver.solve: q0");
            if (!q0.allFinite()) throw std::invalid_argument("CeresSolver.solve: q0 is not finite");
            if (s.ceres_options.max_outer_iterations < 1)
              throw std::invalid_argument("CeresSolver.solve: max_outer_iterations must be >= 1");
            ceres::Solver::Summary ceres_summary;
            optim::CeresOptions c = s.ceres_options;
            c.last_ceres_summary = &ceres_summary;
            optim::Summary summary;
            Eigen::VectorXd result;
            const auto run = [&](const auto& problem) {
              optim::Vector<std::decay_t<decltype(problem)>::compile_time_variables> q = q0;
              summary = optim::solve_with_ceres(problem, q, s.options, c);
              result = q;
            };
            p.python->solve([&] { p.visit(run); });
            s.last_report = ceres_summary.BriefReport();
            return std::make_pair(result, summary);
          },
          nb::arg("problem"), nb::arg("q0"), "(q, Summary), as conga.Solver.solve.");
  m.attr("has_ceres") = true;
}

}  // namespace conga::python
