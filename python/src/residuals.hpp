#pragma once
/// The CDTS residuals of one workspace size, type-erased into the Python class `Residual`.
/// residuals_77.cpp, residuals_66.cpp and residuals_76.cpp instantiate it for the three sizes.
#include "common.hpp"
#include "conga/cdts.hpp"
#include "multivector.hpp"

namespace conga::python {

/// Arguments of a residual as the Python side passes them.
struct ResidualRequest {
  enum class Kind {
    cooperative_reaching,
    containment,
    primitive_reaching,
    absolute_line,
    line_alignment,
    motor_target,
    distance,
  } kind;
  Dense<double> a, b;
  Motor<double> motor;
  cdts::Motion motion = cdts::Motion::arm1;
  cdts::Chart chart = cdts::Chart::decoupled;
  cdts::Chart log_chart = cdts::Chart::screw;
  double value = 0.0;  ///< min_separation or distance
};

PyResidual make_residual_77(const std::shared_ptr<Workspace77>& ws, const ResidualRequest& r);
PyResidual make_residual_66(const std::shared_ptr<Workspace66>& ws, const ResidualRequest& r);
PyResidual make_residual_76(const std::shared_ptr<Workspace76>& ws, const ResidualRequest& r);

namespace residual_binding {

/// True when X has no blade outside M.
template <Mask M>
bool fits(const Dense<double>& X) {
  for (int i = 0; i < 32; ++i)
    if (!contains(M, i) && X[i] != 0.0) return false;
  return true;
}

template <class R>
PyResidual erase(std::string kind, R residual, int dof) {
  PyResidual out;
  out.kind = std::move(kind);
  out.rows = residual.rows();
  out.dof = dof;
  out.evaluate = [residual = std::move(residual)](const Eigen::VectorXd& q,
                                                  Eigen::Ref<Eigen::VectorXd> r,
                                                  PyResidual::Ref* J) { return residual(q, r, J); };
  return out;
}

/// Calls f(typed primitive) for the first of Ms that X fits; std::invalid_argument otherwise.
template <Mask... Ms, class F>
PyResidual with_primitive(const Dense<double>& X, const char* who, const char* kinds, F&& f) {
  PyResidual out;
  bool done = false;
  (
      [&] {
        if (!done && fits<Ms>(X)) {
          out = f(X.template eval<Ms>());
          done = true;
        }
      }(),
      ...);
  if (!done)
    throw std::invalid_argument(std::string(who) + ": expected " + kinds +
                                " (a multivector with only those blades)");
  return out;
}

template <int N1, int N2>
PyResidual make(const std::shared_ptr<cdts::DualArmWorkspace<double, N1, N2>>& ws,
                const ResidualRequest& q) {
  using K = ResidualRequest::Kind;
  const int dof = ws->dof();
  switch (q.kind) {
    case K::cooperative_reaching:
      return with_primitive<masks::point>(
          q.a, "cooperative_reaching_residual", "a point", [&](const auto& target) {
            return erase("cooperative_reaching",
                         cdts::CooperativeReachingResidual<double, N1, N2>(ws, target, q.value),
                         dof);
          });
    case K::containment:
      return with_primitive<masks::line, masks::circle, masks::plane, masks::sphere>(
          q.a, "containment_residual", "a line, circle, plane or sphere", [&](const auto& X) {
            constexpr Mask M = std::decay_t<decltype(X)>::mask;
            return erase("containment",
                         cdts::ContainmentResidual<double, N1, N2, M>(ws, X, q.value), dof);
          });
    case K::primitive_reaching:
      return with_primitive<masks::point, masks::line, masks::circle, masks::plane, masks::sphere>(
          q.a, "primitive_reaching_residual", "a point, line, circle, plane or sphere",
          [&](const auto& X) {
            constexpr Mask M = std::decay_t<decltype(X)>::mask;
            return erase("primitive_reaching",
                         cdts::PrimitiveReachingResidual<double, N1, N2, M, bit(blade::e0)>(
                             ws, q.motion, X, q.chart),
                         dof);
          });
    case K::absolute_line:
      return with_primitive<masks::line>(
          q.a, "absolute_line_residual", "a line", [&](const auto& L) {
            return erase("absolute_line",
                         cdts::AbsoluteLineResidual<double, N1, N2>(ws, L, q.chart), dof);
          });
    case K::line_alignment: {
      if (!fits<masks::line>(q.a) || !fits<masks::line>(q.b))
        throw std::invalid_argument("line_alignment_residual: expected two lines");
      return erase("line_alignment",
                   cdts::LineAlignmentResidual<double, N1, N2>(ws, q.a.template eval<masks::line>(),
                                                               q.b.template eval<masks::line>()),
                   dof);
    }
    case K::motor_target:
      return erase(
          "motor_target",
          cdts::MotorTargetResidual<double, N1, N2>(ws, q.motion, q.motor, q.chart, q.log_chart),
          dof);
    case K::distance:
      return erase("distance", cdts::EndEffectorDistanceResidual<double, N1, N2>(ws, q.value), dof);
  }
  throw std::invalid_argument("unknown residual kind");
}

}  // namespace residual_binding

}  // namespace conga::python
