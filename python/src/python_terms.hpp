#pragma once
/// Python callables as terms of a C++ problem (optim::Problem, optim::OcpModel): the owner keeps
/// the callables (so that the garbage collector sees them through its tp_traverse slot) and the
/// first exception one raised. After an error every Python term refuses to evaluate, so the C++
/// solver stops quickly without ever seeing a C++ exception; the binding re-raises it afterwards.
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "common.hpp"
#include "conga/optim/problem.hpp"

namespace conga::python {

struct PythonTerms {
  std::vector<nb::object> callables;
  std::optional<nb::python_error> error;

  /// Re-raises (and forgets) the recorded exception, if any.
  void rethrow() {
    if (error.has_value()) {
      nb::python_error e = std::move(*error);
      error.reset();
      throw e;
    }
  }

  /// Runs a solve: without the GIL when every term is C++ (no callable needs it), else with it,
  /// re-raising afterwards what a callable raised.
  template <class F>
  void solve(F&& run) {
    if (callables.empty()) {
      nb::gil_scoped_release release;
      run();
    } else {
      run();
      rethrow();
    }
  }
};

/// The Python class `Problem`: the C++ problem and its Python terms. A problem of 7 or 14
/// variables (one Panda, the dual-Panda rig) is conga's fixed-size Problem<7> / Problem<14>, as
/// in the C++ experiments, so that it is solved by the same code with the same bits (both sizes
/// are compiled in conga::precompiled); other sizes are Problem<Eigen::Dynamic>.
using AnyProblem =
    std::variant<optim::Problem<Eigen::Dynamic>, optim::Problem<7>, optim::Problem<14>>;

struct PyProblem {
  explicit PyProblem(int n) : problem(make(n)) {}
  AnyProblem problem;
  std::shared_ptr<PythonTerms> python = std::make_shared<PythonTerms>();

  void rethrow() { python->rethrow(); }
  [[nodiscard]] int num_variables() const {
    return std::visit([](const auto& p) { return p.num_variables(); }, problem);
  }
  template <class F>
  decltype(auto) visit(F&& f) {
    return std::visit(std::forward<F>(f), problem);
  }
  template <class F>
  decltype(auto) visit(F&& f) const {
    return std::visit(std::forward<F>(f), problem);
  }

 private:
  static AnyProblem make(int n) {
    if (n == 7) return AnyProblem(std::in_place_index<1>, 7);
    if (n == 14) return AnyProblem(std::in_place_index<2>, 14);
    return AnyProblem(std::in_place_index<0>, n);
  }
};

/// tp_traverse / tp_clear for a bound class T whose member `python` is a
/// std::shared_ptr<PythonTerms>.
template <class T>
int traverse_python_terms(PyObject* self, visitproc visit, void* arg) {
  Py_VISIT(Py_TYPE(self));
  if (!nb::inst_ready(self)) return 0;
  for (const nb::object& f : nb::inst_ptr<T>(self)->python->callables) Py_VISIT(f.ptr());
  return 0;
}
template <class T>
int clear_python_terms(PyObject* self) {
  // Afterwards the Python terms refuse to evaluate (their callables are gone).
  nb::inst_ptr<T>(self)->python->callables.clear();
  return 0;
}

/// Calls a Python term and checks what it returned: r (rows values), or (r, J) with J rows × n
/// when J is wanted, or None ("cannot evaluate here"). `call(f, want_jacobian)` makes the Python
/// call. Returns false when the term refuses or fails; a failure is recorded in `terms`.
template <class Call>
bool evaluate_python_term(PythonTerms& terms,
                          std::size_t index,
                          const std::string& name,
                          int rows,
                          int n,
                          Call&& call,
                          Eigen::Ref<Eigen::VectorXd> value,
                          Eigen::Ref<Eigen::MatrixXd>* J) {
  if (terms.error.has_value() || index >= terms.callables.size()) return false;
  nb::gil_scoped_acquire gil;
  const auto fail = [&](PyObject* type, const std::string& message) {
    PyErr_SetString(type, ("term '" + name + "': " + message).c_str());
    terms.error.emplace();
    return false;
  };
  try {
    nb::object result = call(terms.callables[index], J != nullptr);
    if (result.is_none()) return false;
    nb::handle r = result;
    nb::handle jac_object;
    if (J != nullptr) {
      if (!nb::isinstance<nb::tuple>(result) || nb::len(result) != 2)
        return fail(PyExc_TypeError, "with want_jacobian=True the callable must return (r, J)");
      r = result[0];
      jac_object = result[1];
    }
    Eigen::VectorXd v;
    if (!nb::try_cast<Eigen::VectorXd>(r, v))
      return fail(PyExc_TypeError, "r must be a 1-D array of floats");
    if (v.size() != rows)
      return fail(PyExc_ValueError, "r has " + std::to_string(v.size()) + " entries, expected " +
                                        std::to_string(rows));
    value = v;
    if (J == nullptr) return v.allFinite();
    Eigen::MatrixXd jac;
    if (!nb::try_cast<Eigen::MatrixXd>(jac_object, jac))
      return fail(PyExc_TypeError, "J must be a 2-D array of floats");
    if (jac.rows() != rows || jac.cols() != n)
      return fail(PyExc_ValueError, "J has shape (" + std::to_string(jac.rows()) + ", " +
                                        std::to_string(jac.cols()) + "), expected (" +
                                        std::to_string(rows) + ", " + std::to_string(n) + ")");
    *J = jac;
    return v.allFinite() && jac.allFinite();
  } catch (nb::python_error& e) {
    terms.error.emplace(std::move(e));
  }
  return false;
}

}  // namespace conga::python
