#pragma once
/// The Python Multivector is conga::Dense<double> (all 32 blades, blade order). Typed C++ values
/// enter it without loss; leaving it for a typed argument checks that no other blade is set.
#include <cmath>
#include <stdexcept>
#include <string>

#include "conga/algebra.hpp"

namespace conga::python {

template <Mask M>
[[nodiscard]] Dense<double> to_dense(const Multivector<double, M>& x) {
  return x.template eval<masks::all>();
}

/// The blades of M of X; std::invalid_argument naming `who` when X has any other blade.
template <Mask M>
[[nodiscard]] Multivector<double, M> typed(const Dense<double>& X, const char* who) {
  for (int i = 0; i < 32; ++i) {
    if (!contains(M, i) && X[i] != 0.0)
      throw std::invalid_argument(std::string(who) +
                                  ": the multivector has blades outside the expected type "
                                  "(coefficient " +
                                  std::to_string(i) + " is not zero)");
  }
  return X.template eval<M>();
}

// The full 32 x 32 products, compiled once in dense.cpp.
Dense<double> dense_geometric(const Dense<double>& a, const Dense<double>& b);
Dense<double> dense_outer(const Dense<double>& a, const Dense<double>& b);
Dense<double> dense_inner(const Dense<double>& a, const Dense<double>& b);
Dense<double> dense_left_contraction(const Dense<double>& a, const Dense<double>& b);
Dense<double> dense_right_contraction(const Dense<double>& a, const Dense<double>& b);
Dense<double> dense_dual(const Dense<double>& a);
Dense<double> dense_undual(const Dense<double>& a);
Dense<double> dense_grade(const Dense<double>& a, int k);

}  // namespace conga::python
