#pragma once
// What the two translation units of the C++ reference program (reference.cpp, reference_sim.cpp)
// share: printing values with every bit (name, then C99 hex floats; matrices row by row).
#include <cstdio>
#include <string>

#include <Eigen/Core>

#include "conga/algebra.hpp"

namespace conga::reference {

inline void put(const std::string& name, const double* v, int n) {
  std::printf("%s", name.c_str());
  for (int i = 0; i < n; ++i) std::printf(" %a", v[i]);
  std::printf("\n");
}
template <Mask M>
inline void put(const std::string& name, const Multivector<double, M>& x) {
  const Dense<double> d = x.template eval<masks::all>();
  put(name, d.c.data(), 32);
}
inline void put_motor(const std::string& name, const Motor<double>& M) {
  put(name, M.c.data(), 8);
}
template <class Derived>
inline void put(const std::string& name, const Eigen::MatrixBase<Derived>& m) {
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> r = m;
  put(name, r.data(), static_cast<int>(r.size()));
}

/// `--ilqr`: an OCP of eq. 26 solved by iLQR and one MPC tick (reference_sim.cpp).
void ilqr_reference();
/// `--ilqr` too: experiment D's controller, plant and a short closed loop.
void sim_reference();
/// `--render PATH`: one scene as a PNG (with the render component).
int render_reference(const char* path);

}  // namespace conga::reference
