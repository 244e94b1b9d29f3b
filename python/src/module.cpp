// The extension module conga._core; python/conga/__init__.py re-exports it as `conga`.
#include "common.hpp"

NB_MODULE(_core, m) {
  m.doc() =
      "conga: conformal geometric algebra for robotics and the cooperative dual-task space "
      "(C++ core, nanobind bindings).";
  conga::python::init_numpy();
  conga::python::bind_algebra(m);
  conga::python::bind_kinematics(m);
  conga::python::bind_batch(m);
  conga::python::bind_dynamics(m);
  conga::python::bind_cdts(m);
  conga::python::bind_residuals(m);
  conga::python::bind_optim(m);
  conga::python::bind_ilqr(m);
  conga::python::bind_sim(m);
#if defined(CONGA_PYTHON_RENDER)
  conga::python::bind_render(m);
  m.attr("has_render") = true;
#else
  m.attr("has_render") = false;
#endif
#if defined(CONGA_PYTHON_CERES)
  conga::python::bind_ceres(m);
#else
  m.attr("has_ceres") = false;
#endif
}
