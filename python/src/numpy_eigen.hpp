#pragma once
/// Eigen matrices and vectors to and from NumPy, replacing nanobind's own Eigen casters: results
/// are made with NumPy's C API (PyArray_SimpleNew, filled in C order), which costs a fraction
/// of nanobind's DLPack export on every call returning a vector or a Jacobian. Arguments accept
/// any float array of the right shape (any strides; other dtypes and lists are converted).
#include <Python.h>

#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <Eigen/Core>

namespace conga::python {

/// A new C-contiguous float64 NumPy array of `ndim` (1–3) dimensions; *data points at its
/// uninitialised buffer. Throws nb::python_error when NumPy cannot allocate it.
nanobind::object new_numpy(int ndim, const Py_ssize_t* shape, double** data);
/// A writable 1-D float64 NumPy view of `size` values at `data`, keeping `owner` alive.
nanobind::object numpy_view(double* data, Py_ssize_t size, nanobind::handle owner);
/// Loads NumPy's C API (module initialisation).
void init_numpy();

/// A float64 array view for the Eigen caster: 1-D or 2-D, strides in elements. Filled by
/// array_from_python (common.cpp): without `convert` only an aligned native float64 array is
/// taken (any strides); with it, lists, tuples and other dtypes are converted by NumPy. On
/// success *owner holds a new reference to the array the view belongs to.
struct ArrayView {
  const double* data = nullptr;
  int ndim = 0;
  Py_ssize_t shape[2] = {0, 0};
  Py_ssize_t strides[2] = {0, 0};
};
bool array_from_python(PyObject* src, bool convert, ArrayView* view, PyObject** owner) noexcept;

/// A NumPy array made on the C++ side (the stubs call it an NDArray of float64).
struct NumpyArray {
  nanobind::object object;
};

/// A new 2-D float64 NumPy array (C order) holding a copy of m: one allocation, by NumPy.
template <class Derived>
NumpyArray numpy_of(const Eigen::MatrixBase<Derived>& m) {
  const Py_ssize_t shape[2] = {static_cast<Py_ssize_t>(m.rows()),
                               static_cast<Py_ssize_t>(m.cols())};
  double* data = nullptr;
  NumpyArray out{new_numpy(2, shape, &data)};
  Eigen::Map<Eigen::Matrix<double, Derived::RowsAtCompileTime, Derived::ColsAtCompileTime,
                           (Derived::ColsAtCompileTime == 1 ? Eigen::ColMajor : Eigen::RowMajor)>>(
      data, m.rows(), m.cols()) = m;
  return out;
}

}  // namespace conga::python

namespace nanobind::detail {

template <>
struct type_caster<conga::python::NumpyArray> {
  NB_TYPE_CASTER(conga::python::NumpyArray, const_name("numpy.typing.NDArray[numpy.float64]"))
  bool from_python(handle, uint8_t, cleanup_list*) noexcept { return false; }
  static handle from_cpp(const conga::python::NumpyArray& a, rv_policy, cleanup_list*) noexcept {
    return a.object.inc_ref();
  }
};

template <class Scalar, int Rows, int Cols, int Options, int MaxRows, int MaxCols>
struct type_caster<Eigen::Matrix<Scalar, Rows, Cols, Options, MaxRows, MaxCols>> {
  using Matrix = Eigen::Matrix<Scalar, Rows, Cols, Options, MaxRows, MaxCols>;
  static_assert(std::is_same_v<Scalar, double>, "conga's bindings pass float64 matrices only");
  static constexpr bool is_vector = Cols == 1;
  NB_TYPE_CASTER(Matrix, const_name("numpy.typing.NDArray[numpy.float64]"))

  bool from_python(handle src, uint8_t flags, cleanup_list*) noexcept {
    conga::python::ArrayView a;
    PyObject* owner = nullptr;
    if (!conga::python::array_from_python(src.ptr(), (flags & (uint8_t)cast_flags::convert) != 0,
                                          &a, &owner))
      return false;
    const object keep = steal(owner);
    Eigen::Index rows, cols;
    Py_ssize_t stride_r, stride_c;
    if (a.ndim == 1 && is_vector) {
      rows = static_cast<Eigen::Index>(a.shape[0]);
      cols = 1;
      stride_r = a.strides[0];
      stride_c = 0;
    } else if (a.ndim == 2) {
      rows = static_cast<Eigen::Index>(a.shape[0]);
      cols = static_cast<Eigen::Index>(a.shape[1]);
      stride_r = a.strides[0];
      stride_c = a.strides[1];
    } else {
      return false;
    }
    if ((Rows != Eigen::Dynamic && rows != Rows) || (Cols != Eigen::Dynamic && cols != Cols))
      return false;
    value.resize(rows, cols);
    const double* p = a.data;
    for (Eigen::Index i = 0; i < rows; ++i)
      for (Eigen::Index j = 0; j < cols; ++j) value(i, j) = p[i * stride_r + j * stride_c];
    return true;
  }

  static handle from_cpp(const Matrix& m, rv_policy, cleanup_list*) noexcept {
    const Py_ssize_t shape[2] = {static_cast<Py_ssize_t>(m.rows()),
                                 static_cast<Py_ssize_t>(m.cols())};
    double* data = nullptr;
    try {
      object out = conga::python::new_numpy(is_vector ? 1 : 2, shape, &data);
      Eigen::Map<
          Eigen::Matrix<double, Rows, Cols, (Cols == 1 ? Eigen::ColMajor : Eigen::RowMajor)>>(
          data, m.rows(), m.cols()) = m;
      return out.release();
    } catch (python_error& e) {
      e.restore();
      return handle();
    }
  }
};

}  // namespace nanobind::detail
