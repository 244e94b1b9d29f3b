#pragma once
/// What a dynamics call did, and the input checks every entry point runs before it reads anything.
///
/// Error policy (docs/conventions.md §4): every algorithm has a throwing form (`rnea`, ...) and a
/// `noexcept` form for the control path (`try_rnea`, ...) that returns a `Status` instead. Both run
/// the same checks, in the same order, before touching an input's coefficients or the Data:
///   1. the Data was made for a model of this size (a programming error: `wrong_size`);
///   2. every joint vector has one entry per joint (a programming error: `wrong_size`);
///   3. every entry is finite (bad data: `non_finite_input`).
/// A numerical failure of the algorithm itself (a mass matrix that is not positive definite) is
/// `not_positive_definite`. The throwing forms turn 1–2 and 3 into std::invalid_argument naming
/// the argument, and a numerical failure into std::runtime_error.
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "conga/dynamics/data.hpp"
#include "conga/dynamics/external_wrench.hpp"
#include "conga/dynamics/model.hpp"

namespace conga::dynamics {

enum class Status : std::uint8_t {
  ok,                     ///< the outputs hold the result
  wrong_size,             ///< a joint vector or the Data does not fit the model; nothing computed
  non_finite_input,       ///< an input entry (or the external wrench) is NaN or ±∞
  not_positive_definite,  ///< M(q) (or an articulated inertia) is not positive definite
};

[[nodiscard]] constexpr const char* to_string(Status s) noexcept {
  switch (s) {
    case Status::ok:
      return "ok";
    case Status::wrong_size:
      return "wrong size";
    case Status::non_finite_input:
      return "non-finite input";
    case Status::not_positive_definite:
      return "mass matrix not positive definite";
  }
  return "unknown";
}

namespace detail {

/// A joint vector of the wrong scalar or of a compile-time size other than N never compiles.
template <class T, int N, class Derived>
constexpr void static_check_joint_vector() {
  static_assert(std::is_same_v<typename Derived::Scalar, T>,
                "conga::dynamics: the joint vector's scalar type differs from the model's (cast "
                "one of them)");
  static_assert(Derived::ColsAtCompileTime == 1 || Derived::ColsAtCompileTime == Eigen::Dynamic,
                "conga::dynamics: a joint vector must be a column vector");
  static_assert(N == Eigen::Dynamic || Derived::RowsAtCompileTime == Eigen::Dynamic ||
                    Derived::RowsAtCompileTime == N,
                "conga::dynamics: the joint vector's size differs from the model's joint count");
}

template <class T, int N>
[[nodiscard]] inline Status data_status(const Model<T, N>& model, const Data<T, N>& data) noexcept {
  return data.dof() == model.dof() ? Status::ok : Status::wrong_size;
}

/// Size first, then finiteness: no coefficient of a wrongly sized vector is ever read.
template <class T, int N, class Derived>
[[nodiscard]] inline Status input_status(const Model<T, N>& model,
                                         const Eigen::MatrixBase<Derived>& x) noexcept {
  static_check_joint_vector<T, N, Derived>();
  using std::isfinite;
  if (x.rows() != model.dof() || x.cols() != 1) return Status::wrong_size;
  bool finite = true;
  if constexpr (std::is_floating_point_v<T>) {
    // x − x is 0 for finite x and NaN otherwise: one pass, no branch per entry.
    T sum(0);
    for (int i = 0; i < model.dof(); ++i) sum += x[i] - x[i];
    finite = sum == T(0);
  } else {
    for (int i = 0; i < model.dof(); ++i) finite = finite && isfinite(x[i]);
  }
  return finite ? Status::ok : Status::non_finite_input;
}

template <class T>
[[nodiscard]] inline Status wrench_status(const ExternalWrench<T>* ext) noexcept {
  using std::isfinite;
  if (ext == nullptr) return Status::ok;
  for (int i = 0; i < 6; ++i)
    if (!isfinite(ext->wrench[i])) return Status::non_finite_input;
  return Status::ok;
}

/// The first failure of a list of checks (evaluated in order, as written by the caller).
[[nodiscard]] constexpr Status first_failure(std::initializer_list<Status> statuses) noexcept {
  for (Status s : statuses)
    if (s != Status::ok) return s;
  return Status::ok;
}

template <class T, int N>
inline void check_data(const Model<T, N>& model, const Data<T, N>& data, const char* who) {
  if (data_status(model, data) != Status::ok)
    throw std::invalid_argument(
        std::string("conga::dynamics::") + who + ": the Data was made for a model with " +
        std::to_string(data.dof()) + " joints, this model has " + std::to_string(model.dof()));
}

/// The throwing check of one joint vector: names the argument, the sizes or the entry.
template <class T, int N, class Derived>
inline void check_input(const Model<T, N>& model,
                        const Eigen::MatrixBase<Derived>& x,
                        const char* what) {
  using std::isfinite;
  switch (input_status(model, x)) {
    case Status::ok:
      return;
    case Status::wrong_size:
      throw std::invalid_argument(std::string("conga::dynamics: ") + what + " has " +
                                  std::to_string(x.size()) + " entries, the model has " +
                                  std::to_string(model.dof()) + " joints");
    default:
      for (int i = 0; i < model.dof(); ++i)
        if (!isfinite(x[i]))
          throw std::invalid_argument(std::string("conga::dynamics: ") + what + "[" +
                                      std::to_string(i) + "] is not finite");
      throw std::invalid_argument(std::string("conga::dynamics: ") + what + " is not finite");
  }
}

/// A checked joint vector in the one type gravity_sweep is instantiated for (rnea.hpp): the
/// vector itself when it is a JointVector<T, N>, otherwise (a block, a map, a run-time sized
/// vector) a copy of its N entries on the stack, so that a dual-arm program's `q.head<7>()` uses
/// the sweep conga::precompiled holds. A run-time joint count passes the vector through: its copy
/// would allocate.
template <class T, int N, class Derived>
[[nodiscard]] decltype(auto) joint_vector_argument(const Eigen::MatrixBase<Derived>& x) {
  if constexpr (N == Eigen::Dynamic || std::is_same_v<Derived, JointVector<T, N>>)
    return x.derived();
  else
    return JointVector<T, N>(x);
}

template <class T>
inline void check_wrench(const ExternalWrench<T>* ext) {
  using std::isfinite;
  if (ext == nullptr) return;
  for (int i = 0; i < 6; ++i)
    if (!isfinite(ext->wrench[i]))
      throw std::invalid_argument("conga::dynamics: external wrench entry " + std::to_string(i) +
                                  " is not finite");
}

}  // namespace detail
}  // namespace conga::dynamics
