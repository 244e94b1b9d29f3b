// Shared helpers of the bindings: argument checks, output arrays, the batch thread split.
#include <algorithm>
#include <cmath>
#include <exception>
#include <thread>

#include "common.hpp"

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
  std::size_t count = 1;
  for (std::size_t s : shape) count *= s;
  double* data = new double[std::max<std::size_t>(count, 1)]();
  nb::capsule owner(data, [](void* p) noexcept { delete[] static_cast<double*>(p); });
  OutBuffer out;
  out.data = data;
  out.array = OutArray(data, shape.size(), shape.begin(), owner);
  return out;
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
