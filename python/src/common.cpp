// Shared helpers of the bindings: argument checks, output arrays, the batch thread split.
#include <algorithm>
#include <cmath>
#include <exception>
#include <thread>

#include "common.hpp"

#define NPY_NO_DEPRECATED_API NPY_1_7_API_VERSION
#include <numpy/arrayobject.h>

namespace conga::python {

void check_size(const VectorArg& v, Eigen::Index size, const char* what) {
  if (v.size() != size)
    throw std::invalid_argument(std::string(what) + ": expected " + std::to_string(size) +
                                " values, got " + std::to_string(v.size()));
}

const double* checked_batch(const BatchArray& a,
                            Eigen::Index rows,
                            Eigen::Index cols,
                            const char* what) {
  if (a.dtype() != nb::dtype<double>())
    throw nb::type_error((std::string(what) +
                          ": expected a float64 array (batch calls do not convert; use "
                          "np.asarray(x, dtype=np.float64))")
                             .c_str());
  if (a.ndim() != 2)
    throw std::invalid_argument(std::string(what) + ": expected a 2-D array of shape (n, " +
                                std::to_string(cols) + "), got " + std::to_string(a.ndim()) +
                                " dimensions");
  if (static_cast<Eigen::Index>(a.shape(1)) != cols ||
      (rows >= 0 && static_cast<Eigen::Index>(a.shape(0)) != rows))
    throw std::invalid_argument(std::string(what) + ": expected shape (" +
                                (rows >= 0 ? std::to_string(rows) : "n") + ", " +
                                std::to_string(cols) + "), got (" + std::to_string(a.shape(0)) +
                                ", " + std::to_string(a.shape(1)) + ")");
  const bool contiguous = a.shape(0) <= 1 ? (a.shape(1) <= 1 || a.stride(1) == 1)
                                          : (a.stride(1) == 1 || a.shape(1) <= 1) &&
                                                a.stride(0) == static_cast<int64_t>(a.shape(1));
  if (!contiguous)
    throw std::invalid_argument(std::string(what) +
                                ": expected a C-contiguous array (use np.ascontiguousarray)");
  const double* data = static_cast<const double*>(a.data());
  const std::size_t count = a.shape(0) * a.shape(1);
  for (std::size_t i = 0; i < count; ++i)
    if (!std::isfinite(data[i]))
      throw std::invalid_argument(std::string(what) + ": entry (" + std::to_string(i / a.shape(1)) +
                                  ", " + std::to_string(i % a.shape(1)) + ") is not finite");
  return data;
}

const double* checked_batch(const BatchArray& a, Eigen::Index cols, const char* what) {
  return checked_batch(a, -1, cols, what);
}

OutBuffer new_array(std::initializer_list<std::size_t> shape) {
  Py_ssize_t dims[3];
  int ndim = 0;
  for (std::size_t s : shape) dims[ndim++] = static_cast<Py_ssize_t>(s);
  OutBuffer out;
  out.array.object = new_numpy(ndim, dims, &out.data);
  return out;
}

OutBuffer output_array(nb::handle given,
                       std::initializer_list<std::size_t> shape,
                       const double* input,
                       std::size_t input_count,
                       const char* what) {
  if (given.is_none()) return new_array(shape);
  std::string expected;
  for (std::size_t s : shape) expected += (expected.empty() ? "(" : ", ") + std::to_string(s);
  expected += ")";
  if (!PyArray_Check(given.ptr()))
    throw nb::type_error((std::string(what) + ": expected a NumPy array or None").c_str());
  auto* a = reinterpret_cast<PyArrayObject*>(given.ptr());
  if (PyArray_TYPE(a) != NPY_DOUBLE || !PyArray_ISNOTSWAPPED(a))
    throw nb::type_error((std::string(what) + ": expected a float64 array").c_str());
  bool same_shape = PyArray_NDIM(a) == static_cast<int>(shape.size());
  int i = 0;
  for (std::size_t s : shape)
    same_shape =
        same_shape && i < PyArray_NDIM(a) && PyArray_DIM(a, i++) == static_cast<npy_intp>(s);
  if (!same_shape) throw std::invalid_argument(std::string(what) + ": expected shape " + expected);
  if (!PyArray_IS_C_CONTIGUOUS(a) || !PyArray_ISALIGNED(a) || !PyArray_ISWRITEABLE(a))
    throw std::invalid_argument(std::string(what) +
                                ": expected a writable, aligned C-contiguous array");
  OutBuffer out;
  out.data = static_cast<double*>(PyArray_DATA(a));
  const std::size_t count = static_cast<std::size_t>(PyArray_SIZE(a));
  if (count > 0 && input_count > 0 && out.data < input + input_count && input < out.data + count)
    throw std::invalid_argument(std::string(what) + ": overlaps the input array");
  out.array.object = nb::borrow(given);
  return out;
}

nb::object new_numpy(int ndim, const Py_ssize_t* shape, double** data) {
  npy_intp dims[3];
  for (int i = 0; i < ndim; ++i) dims[i] = static_cast<npy_intp>(shape[i]);
  PyObject* array = PyArray_SimpleNew(ndim, dims, NPY_DOUBLE);
  if (array == nullptr) throw nb::python_error();
  *data = static_cast<double*>(PyArray_DATA(reinterpret_cast<PyArrayObject*>(array)));
  return nb::steal(array);
}

nb::object numpy_view(double* data, Py_ssize_t size, nb::handle owner) {
  npy_intp dims[1] = {static_cast<npy_intp>(size)};
  PyObject* array = PyArray_SimpleNewFromData(1, dims, NPY_DOUBLE, data);
  if (array == nullptr) throw nb::python_error();
  // The array keeps its owner (the Motor or Multivector) alive; SetBaseObject steals a reference.
  if (PyArray_SetBaseObject(reinterpret_cast<PyArrayObject*>(array), owner.inc_ref().ptr()) < 0) {
    Py_DECREF(array);
    throw nb::python_error();
  }
  return nb::steal(array);
}

namespace {

/// A native-byte-order, aligned float64 array (what can be read in place).
bool readable_doubles(PyArrayObject* a) {
  return PyArray_TYPE(a) == NPY_DOUBLE && PyArray_ISALIGNED(a) && PyArray_ISNOTSWAPPED(a);
}

/// NumPy's conversion of anything array-like to an aligned float64 array of 1 to max_ndim
/// dimensions (safe casts only: no complex or string to float). Null, with no Python error
/// set, when it cannot.
PyArrayObject* converted(PyObject* src, int max_ndim, int requirements) {
  if (PyUnicode_Check(src) || PyBytes_Check(src)) return nullptr;
  PyObject* out = PyArray_FromAny(src, PyArray_DescrFromType(NPY_DOUBLE), 1, max_ndim,
                                  requirements | NPY_ARRAY_ALIGNED, nullptr);
  if (out == nullptr) PyErr_Clear();
  return reinterpret_cast<PyArrayObject*>(out);
}

}  // namespace

bool vector_from_python(
    PyObject* src, bool convert, const double** data, Py_ssize_t* size, PyObject** owner) noexcept {
  PyArrayObject* a = nullptr;
  if (PyArray_Check(src)) {
    auto* in = reinterpret_cast<PyArrayObject*>(src);
    if (PyArray_NDIM(in) == 1 && readable_doubles(in) &&
        (PyArray_STRIDE(in, 0) == static_cast<npy_intp>(sizeof(double)) ||
         PyArray_DIM(in, 0) <= 1)) {
      Py_INCREF(src);
      a = in;
    }
  }
  if (a == nullptr) {
    if (!convert) return false;
    a = converted(src, 1, NPY_ARRAY_C_CONTIGUOUS);
    if (a == nullptr) return false;
  }
  *data = static_cast<const double*>(PyArray_DATA(a));
  *size = static_cast<Py_ssize_t>(PyArray_DIM(a, 0));
  *owner = reinterpret_cast<PyObject*>(a);
  return true;
}

bool array_from_python(PyObject* src, bool convert, ArrayView* view, PyObject** owner) noexcept {
  PyArrayObject* a = nullptr;
  if (PyArray_Check(src)) {
    auto* in = reinterpret_cast<PyArrayObject*>(src);
    if ((PyArray_NDIM(in) == 1 || PyArray_NDIM(in) == 2) && readable_doubles(in)) {
      Py_INCREF(src);
      a = in;
    }
  }
  if (a == nullptr) {
    if (!convert) return false;
    a = converted(src, 2, 0);
    if (a == nullptr) return false;
  }
  view->data = static_cast<const double*>(PyArray_DATA(a));
  view->ndim = PyArray_NDIM(a);
  for (int i = 0; i < view->ndim; ++i) {
    view->shape[i] = static_cast<Py_ssize_t>(PyArray_DIM(a, i));
    view->strides[i] =
        static_cast<Py_ssize_t>(PyArray_STRIDE(a, i) / static_cast<npy_intp>(sizeof(double)));
  }
  *owner = reinterpret_cast<PyObject*>(a);
  return true;
}

void init_numpy() {
  if (_import_array() < 0) throw nb::python_error();
}

void parallel_for(std::size_t n,
                  int threads,
                  const std::function<void(std::size_t, std::size_t)>& body) {
  if (threads < 0) throw std::invalid_argument("threads must be >= 0 (0: one per core)");
  std::size_t parts = threads == 0 ? std::max(1u, std::thread::hardware_concurrency())
                                   : static_cast<std::size_t>(threads);
  parts = std::max<std::size_t>(1, std::min(parts, n));
  nb::gil_scoped_release release;
  if (parts == 1) {
    body(0, n);
    return;
  }
  std::vector<std::exception_ptr> errors(parts);
  std::vector<std::thread> pool;
  pool.reserve(parts);
  for (std::size_t p = 0; p < parts; ++p) {
    const std::size_t begin = n * p / parts, end = n * (p + 1) / parts;
    pool.emplace_back([&, p, begin, end] {
      try {
        body(begin, end);
      } catch (...) {
        errors[p] = std::current_exception();
      }
    });
  }
  for (auto& t : pool) t.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

Motor<double> motor_from(const VectorArg& c, const char* what) {
  check_size(c, 8, what);
  Motor<double> M;
  for (int i = 0; i < 8; ++i) M[i] = c[i];
  return M;
}

}  // namespace conga::python
