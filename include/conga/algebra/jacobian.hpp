#pragma once
/// A small dense row-major matrix for the Jacobians of the algebra core, so that the core needs no
/// Eigen. `conga/algebra/eigen.hpp` maps it to an Eigen matrix without copying.
#include <array>
#include <cstddef>

namespace conga {

template <class T, int Rows, int Cols>
struct Jacobian {
  static constexpr int rows = Rows;
  static constexpr int cols = Cols;
  std::array<T, static_cast<std::size_t>(Rows* Cols)> data{};  ///< row-major

  [[nodiscard]] constexpr T& operator()(int r, int c) noexcept {
    return data[static_cast<std::size_t>(r * Cols + c)];
  }
  [[nodiscard]] constexpr const T& operator()(int r, int c) const noexcept {
    return data[static_cast<std::size_t>(r * Cols + c)];
  }
};

}  // namespace conga
