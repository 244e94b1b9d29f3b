#pragma once
/// What the binding translation units share: the Python-side wrappers of conga's templates
/// (a chain of 7, 6 or any number of joints behind one Python class, the dual-arm workspace of
/// the precompiled sizes), NumPy argument checks with clear messages, and array helpers.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <Eigen/Core>

#include "conga/algebra.hpp"
#include "conga/cdts/dual_arm.hpp"
#include "conga/cdts/residual.hpp"
#include "conga/kinematics/chain.hpp"
#include "numpy_eigen.hpp"

namespace conga::python {

namespace nb = nanobind;

/// A chain with the joint count fixed at compile time where conga has a fast path (the Panda's 7,
/// a 6-joint arm) and run-time sized otherwise.
using AnyChain = std::variant<Chain<double, 7>, Chain<double, 6>, Chain<double, Eigen::Dynamic>>;

/// The Python class `Chain`.
struct PyChain {
  AnyChain chain;
};

/// Builds the best-fitting AnyChain for a run-time sized chain.
PyChain make_py_chain(const Chain<double, Eigen::Dynamic>& chain);

/// The Python class `DualArmRig`: both arms as Python chains (copies; the rig owns them) and the
/// table box.
struct PyRig {
  std::string name;
  PyChain arm1, arm2;
  Eigen::Vector3d table_center, table_size;
};

/// The dual-arm workspaces compiled into conga::precompiled: 7 + 7, 6 + 6 and 7 + 6 joints.
using Workspace77 = cdts::DualArmWorkspace<double, 7, 7>;
using Workspace66 = cdts::DualArmWorkspace<double, 6, 6>;
using Workspace76 = cdts::DualArmWorkspace<double, 7, 6>;
using AnyWorkspace = std::variant<std::shared_ptr<Workspace77>,
                                  std::shared_ptr<Workspace66>,
                                  std::shared_ptr<Workspace76>>;

/// The Python class `DualArmWorkspace` (shared with the residuals built on it).
struct PyWorkspace {
  AnyWorkspace workspace;
};

/// A type-erased residual (CDTS residual or joint-change term) over the whole stacked q, as the
/// Python class `Residual`: `evaluate(q, value, J)` with J possibly null, returns false outside
/// the term's domain.
struct PyResidual {
  using Ref = Eigen::Ref<Eigen::MatrixXd>;
  std::string kind;
  int rows = 0;
  int dof = 0;
  std::function<bool(const Eigen::VectorXd&, Eigen::Ref<Eigen::VectorXd>, Ref*)> evaluate;
};

/// Read-only 1-D float64 vector argument (type caster below): a float64 array with unit stride
/// is read in place; other dtypes, strided arrays, lists and tuples are converted once (by
/// NumPy, in the conversion pass of overload resolution).
struct VectorArg : Eigen::Map<const Eigen::VectorXd> {
  using Base = Eigen::Map<const Eigen::VectorXd>;
  VectorArg() : Base(nullptr, 0) {}
  VectorArg(const double* data, Eigen::Index size, nb::object owner)
      : Base(data, size), keep_alive(std::move(owner)) {}
  VectorArg(const VectorArg& other)
      : Base(other.data(), other.size()), keep_alive(other.keep_alive) {}
  VectorArg& operator=(const VectorArg& other) {
    this->~VectorArg();
    new (this) VectorArg(other);
    return *this;
  }
  nb::object keep_alive;  ///< the array the data belongs to (a converted copy is owned here)
};

/// The caster's work (common.cpp, where NumPy's C API lives): on success *data and *size
/// describe the vector and *owner holds a new reference to the array they belong to.
/// Without `convert` only a 1-D aligned native float64 array with unit stride is accepted.
bool vector_from_python(
    PyObject* src, bool convert, const double** data, Py_ssize_t* size, PyObject** owner) noexcept;

/// Throws std::invalid_argument (Python ValueError) unless v has `size` entries.
void check_size(const VectorArg& v, Eigen::Index size, const char* what);

/// A read-only (rows, cols) float64 C-contiguous array given to a batch call. Anything else
/// (other dtype, other shape, strided) is refused with a TypeError/ValueError naming `what`:
/// batch calls never convert or copy silently.
using BatchArray = nb::ndarray<nb::ro, nb::device::cpu>;
const double* checked_batch(const BatchArray& a, Eigen::Index cols, const char* what);
/// Like checked_batch with rows fixed as well (rows < 0: any).
const double* checked_batch(const BatchArray& a,
                            Eigen::Index rows,
                            Eigen::Index cols,
                            const char* what);

/// A new NumPy float64 array of the given shape (C order), its buffer to be filled by the caller.
using OutArray = NumpyArray;
struct OutBuffer {
  double* data = nullptr;
  OutArray array;
};
OutBuffer new_array(std::initializer_list<std::size_t> shape);
/// A caller's output array for a batch call (`out=`): float64, C-contiguous, aligned, writable,
/// of exactly `shape`, and not overlapping [input, input + input_count). TypeError/ValueError
/// naming `what` otherwise. None gives a new array.
OutBuffer output_array(nb::handle given,
                       std::initializer_list<std::size_t> shape,
                       const double* input,
                       std::size_t input_count,
                       const char* what);

/// Runs body(begin, end) over [0, n) split into `threads` contiguous parts (0: one per core),
/// without the GIL. Exceptions from any part are rethrown after all parts have ended.
void parallel_for(std::size_t n,
                  int threads,
                  const std::function<void(std::size_t, std::size_t)>& body);

/// A motor from 8 coefficients {1, e23, e31, e12, e1∞, e2∞, e3∞, e123∞}.
Motor<double> motor_from(const VectorArg& m, const char* what);

/// Eigen views on raw output memory.
using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using RowMajorMap = Eigen::Map<RowMajorMatrix>;

// ---- per-area registration (one translation unit each) ---------------------------------------
void bind_algebra(nb::module_& m);
void bind_kinematics(nb::module_& m);
void bind_batch(nb::module_& m);
void bind_dynamics(nb::module_& m);
void bind_cdts(nb::module_& m);
void bind_residuals(nb::module_& m);
void bind_optim(nb::module_& m);
void bind_ilqr(nb::module_& m);
void bind_sim(nb::module_& m);
#if defined(CONGA_PYTHON_RENDER)
void bind_render(nb::module_& m);
#endif
#if defined(CONGA_PYTHON_CERES)
void bind_ceres(nb::module_& m);
#endif

}  // namespace conga::python

namespace nanobind::detail {

template <>
struct type_caster<conga::python::VectorArg> {
  NB_TYPE_CASTER(conga::python::VectorArg, const_name("numpy.typing.ArrayLike"))

  bool from_python(handle src, uint8_t flags, cleanup_list*) noexcept {
    const double* data = nullptr;
    Py_ssize_t size = 0;
    PyObject* owner = nullptr;
    if (!conga::python::vector_from_python(src.ptr(), (flags & (uint8_t)cast_flags::convert) != 0,
                                           &data, &size, &owner))
      return false;
    value.~Value();
    new (&value) Value(data, static_cast<Eigen::Index>(size), steal(owner));
    return true;
  }
  static handle from_cpp(const Value&, rv_policy, cleanup_list*) noexcept { return handle(); }
};

}  // namespace nanobind::detail
