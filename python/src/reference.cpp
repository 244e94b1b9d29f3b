// The C++ side of tests/python/test_reference.py: the same calls the Python tests make, on the
// same inputs, printed with every bit (one quantity per line: name, then its values as C99 hex
// floats; matrices row by row). The tests read this output and compare with ==.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "batch_kernels.hpp"
#include "conga/algebra.hpp"
#include "conga/cdts.hpp"
#include "conga/dynamics.hpp"
#include "conga/optim/joint_change_residual.hpp"
#include "conga/optim/problem.hpp"
#include "conga/optim/solver.hpp"
#include "conga/robots/dual_panda_rig.hpp"
#include "conga/robots/franka_panda.hpp"
#include "reference.hpp"
#if defined(CONGA_PYTHON_CERES)
#include "conga/optim/ceres.hpp"
#endif

namespace {

using namespace conga;
using reference::put;
using reference::put_motor;

/// Deterministic configurations inside the Panda's limits (the tests read them from here).
Eigen::Matrix<double, 7, 1> config(int k) {
  Eigen::Matrix<double, 7, 1> q = robots::franka_panda_home<double>();
  for (int j = 0; j < 7; ++j) q[j] += 0.3 * std::sin(1.7 * (k + 1) + 0.9 * j);
  return q;
}

/// Nanoseconds per call of f (best of 5 rounds of `calls` calls); f keep()s its results.
template <class F>
double time_ns(F&& f, int calls = 200000) {
  double best = 1e300;
  for (int round = 0; round < 5; ++round) {
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < calls; ++i) f(i);
    const std::chrono::duration<double, std::nano> elapsed =
        std::chrono::steady_clock::now() - start;
    best = std::min(best, elapsed.count() / calls);
  }
  return best;
}

/// Makes the compiler assume that all of *p is read here, so that no part of a result the loop
/// does not otherwise use (most of a Jacobian) is optimised away.
template <class T>
void keep(const T& value) {
  asm volatile("" : : "r"(&value) : "memory");
}

/// `--time`: the C++ cost of the calls benchmarks/python/bench_python.py times from Python.
int time_calls() {
  const Chain<double, 7> panda = robots::franka_panda<double>();
  const auto rig = robots::dual_panda_rig<double>();
  Eigen::Matrix<double, 7, 1> q = config(0);
  Eigen::Matrix<double, 8, 7> J;
  std::printf("fk %.1f\n", time_ns([&](int i) {
                q[0] = 1e-9 * (i & 1);
                const Motor<double> M = panda.end_effector(q);
                keep(M);
              }));
  std::printf("fk_jacobian %.1f\n", time_ns([&](int i) {
                q[0] = 1e-9 * (i & 1);
                const Motor<double> M = panda.end_effector(q, &J);
                keep(M);
                keep(J);
              }));
  cdts::DualArmWorkspace<double, 7, 7> ws(cdts::DualArm<double, 7, 7>(rig.arm1, rig.arm2));
  Eigen::Matrix<double, 14, 1> q2;
  q2 << config(0), config(1);
  std::printf("relative_absolute_jacobians %.1f\n", time_ns([&](int i) {
                q2[0] = 1e-9 * (i & 1);
                ws.set_configuration(q2);
                keep(ws.relative_motor_jacobian());
                keep(ws.absolute_motor_jacobian());
              }));
  {
    // The loops fk_jacobian_batch runs, in C++: 200000 configurations spread over the joint
    // ranges, the motors and row-major Jacobians written into preallocated arrays. First one
    // single call per row in a plain loop (this file's -O2, the build's instruction set), then
    // each batch kernel of batch_kernels.cpp; `fk_jacobian_loop` is the one the batch calls pick
    // on this CPU.
    constexpr int rows = 200000;
    std::vector<double> Q(7 * rows), motors(8 * rows), jacobians(56 * rows);
    const auto lower = panda.lower_limits(), upper = panda.upper_limits();
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < 7; ++j)
        Q[7 * i + j] = lower[j] + (upper[j] - lower[j]) * (0.5 + 0.5 * std::sin(1.3 * i + 2.1 * j));
    const double ns = time_ns(
        [&](int) {
          for (int i = 0; i < rows; ++i) {
            const Motor<double> M =
                panda.end_effector(Eigen::Map<const Eigen::Matrix<double, 7, 1>>(&Q[7 * i]), &J);
            std::copy(M.c.begin(), M.c.end(), &motors[8 * i]);
            Eigen::Map<Eigen::Matrix<double, 8, 7, Eigen::RowMajor>> row(&jacobians[56 * i]);
            row = J;
          }
          keep(motors);
          keep(jacobians);
        },
        1);
    std::printf("fk_jacobian_single_call_loop %.1f\n", ns / rows);
    for (const python::BatchKernel kernel : python::available_batch_kernels()) {
      const double kernel_ns = time_ns(
          [&](int) {
            python::fk_jacobian_rows(kernel, panda,
                                     python::BatchBlock{Q.data(), motors.data(), jacobians.data(),
                                                        0, static_cast<std::size_t>(rows)});
            keep(motors);
            keep(jacobians);
          },
          1);
      std::printf("fk_jacobian_loop_%s %.1f\n", python::name_of(kernel), kernel_ns / rows);
      if (kernel == python::batch_kernel())
        std::printf("fk_jacobian_loop %.1f\n", kernel_ns / rows);
    }
  }
  auto model = dynamics::model_from_chain(rig.arm1);
  dynamics::Data<double, 7> data(model);
  const Eigen::Matrix<double, 7, 1> zero = Eigen::Matrix<double, 7, 1>::Zero();
  std::printf("rnea %.1f\n", time_ns([&](int i) {
                q[0] = 1e-9 * (i & 1);
                const auto tau = dynamics::rnea(model, data, q, zero, zero);
                keep(tau);
              }));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::strcmp(argv[1], "--time") == 0) return time_calls();
#if defined(CONGA_PYTHON_RENDER)
  if (argc > 2 && std::strcmp(argv[1], "--render") == 0)
    return reference::render_reference(argv[2]);
#endif
  if (argc > 1 && std::strcmp(argv[1], "--ilqr") == 0) {
    reference::ilqr_reference();
    reference::sim_reference();
    return 0;
  }
  const Chain<double, 7> panda = robots::franka_panda<double>();
  for (int k = 0; k < 4; ++k) {
    const auto q = config(k);
    const std::string s = std::to_string(k);
    put("q" + s, q);
    Eigen::Matrix<double, 8, 7> J;
    put_motor("fk" + s, panda.end_effector(q, &J));
    put("fk_jacobian" + s, J);
    Eigen::Matrix<double, 6, 7> G;
    put_motor("fk_geometric_motor" + s, panda.end_effector(q, &G, JacobianFrame::world_aligned));
    put("fk_geometric" + s, G);
    (void)panda.end_effector(q, &G, JacobianFrame::body);
    put("fk_geometric_body" + s, G);
  }
  const auto q0 = config(0), q1 = config(1);
  const auto links = panda.link_motors(q0);
  for (int i = 0; i < 7; ++i) put_motor("link_motor" + std::to_string(i), links[i]);

  // ---- algebra ---------------------------------------------------------------------------
  const Motor<double> A = panda.end_effector(q0), B = panda.end_effector(q1);
  put_motor("motor_product", A * B);
  put_motor("motor_reverse", reverse(A));
  const MotorBivector<double> L = log(A);
  put("motor_log", L.c.data(), 6);
  put_motor("motor_exp_log", exp(L));
  put("motor_log_decoupled", log_decoupled(A).c.data(), 6);
  put_motor("motor_interpolate", interpolate(A, B, 0.3));
  const Point<double> X = point(0.1, -0.2, 0.3), Y = point(0.4, 0.5, -0.6),
                      Z = point(1.0, 0.2, 0.0);
  put("point_x", X);
  put("point_pair_xy", point_pair(X, Y));
  put("circle_xyz", circle(X, Y, Z));
  put("line_xy", line(X, Y));
  put("plane_xyz", plane(X, Y, Z));
  put("moved_point", Point<double>(apply(A, X)));
  const auto pos = position(Point<double>(apply(A, X)));
  put("moved_position", pos.data(), 3);

  // ---- the dual-arm workspace -------------------------------------------------------------
  const auto rig = robots::dual_panda_rig<double>();
  auto ws = cdts::make_workspace(cdts::DualArm<double, 7, 7>(rig.arm1, rig.arm2));
  Eigen::Matrix<double, 14, 1> q;
  q << q0, q1;
  ws->set_configuration(q);
  put_motor("ws_relative", ws->relative_motor());
  put("ws_relative_jacobian", ws->relative_motor_jacobian());
  put_motor("ws_absolute_decoupled", ws->absolute_motor(cdts::Chart::decoupled));
  put("ws_absolute_decoupled_jacobian", ws->absolute_motor_jacobian(cdts::Chart::decoupled));
  put_motor("ws_absolute_screw", ws->absolute_motor(cdts::Chart::screw));
  put("ws_absolute_screw_jacobian", ws->absolute_motor_jacobian(cdts::Chart::screw));
  put("ws_pointpair", ws->cooperative_pointpair());
  put("ws_pointpair_jacobian", ws->cooperative_pointpair_jacobian());
  put("ws_relative_twist_body", ws->relative_twist_jacobian(JacobianFrame::body));
  put("ws_absolute_twist_world",
      ws->absolute_twist_jacobian(cdts::Chart::decoupled, JacobianFrame::world_aligned));

  // ---- residuals ----------------------------------------------------------------------------
  const auto residual = [&](const std::string& name, const auto& r) {
    Eigen::VectorXd v(r.rows());
    Eigen::MatrixXd Jr = Eigen::MatrixXd::Zero(r.rows(), 14);
    Eigen::Ref<Eigen::MatrixXd> ref(Jr);
    r(Eigen::VectorXd(q), v, &ref);
    put(name, v);
    put(name + "_jacobian", Jr);
  };
  residual("res_distance", cdts::EndEffectorDistanceResidual<double, 7, 7>(ws, 0.3));
  residual("res_cooperative_reaching",
           cdts::CooperativeReachingResidual<double, 7, 7>(ws, point(0.5, 0.1, 1.3)));
  const Sphere<double> ball = sphere(std::array<double, 3>{0.4, 0.0, 1.4}, 0.3);
  residual("res_containment_sphere",
           cdts::ContainmentResidual<double, 7, 7, masks::sphere>(ws, ball));
  residual("res_primitive_reaching_point",
           cdts::PrimitiveReachingResidual(ws, cdts::Motion::absolute, point(0.5, 0.0, 1.5)));
  const Line<double> rail = line(std::array<double, 3>{0.5, 0.0, 1.2}, {0.0, 1.0, 0.0});
  residual("res_primitive_reaching_line",
           cdts::PrimitiveReachingResidual(ws, cdts::Motion::arm1, rail));
  residual("res_absolute_line", cdts::AbsoluteLineResidual<double, 7, 7>(ws, rail));
  const Line<double> x_axis = line(std::array<double, 3>{0, 0, 0}, {1.0, 0.0, 0.0});
  residual("res_line_alignment", cdts::LineAlignmentResidual<double, 7, 7>(ws, x_axis, x_axis));
  residual("res_motor_target",
           cdts::MotorTargetResidual<double, 7, 7>(
               ws, cdts::Motion::relative, translator(0.0, 0.3, 0.0) * identity_motor<double>()));

  // ---- a solve ------------------------------------------------------------------------------
  // 14 variables: the fixed-size problem and solver, as the C++ experiments (and the Python
  // Problem(14)) use them.
  optim::Problem<14> problem;
  problem.add_constraint(cdts::EndEffectorDistanceResidual<double, 7, 7>(ws, 0.3));
  problem.add_residual(optim::JointChangeResidual<14>(q), 1.0);
  problem.set_bounds(ws->system().lower_limits(), ws->system().upper_limits());
  optim::Solver<14> solver;
  Eigen::Matrix<double, 14, 1> qs = q;
  const optim::Summary summary = solver.solve(problem, qs);
  put("solve_q", qs);
  const double cost = summary.final_cost;
  put("solve_cost", &cost, 1);
#if defined(CONGA_PYTHON_CERES)
  {
    Eigen::Matrix<double, 14, 1> qc = q;
    const optim::Summary s = optim::solve_with_ceres(problem, qc);
    put("ceres_q", qc);
    const double figures[] = {s.final_cost, static_cast<double>(s.status)};
    put("ceres_summary", figures, 2);
  }
#endif

  // ---- dynamics -----------------------------------------------------------------------------
  auto model = dynamics::model_from_chain(rig.arm1);
  dynamics::Data<double, 7> data(model);
  Eigen::Matrix<double, 7, 1> qd, qdd;
  for (int j = 0; j < 7; ++j) {
    qd[j] = 0.1 * (j + 1);
    qdd[j] = -0.2 * j + 0.05;
  }
  put("dyn_qd", qd);
  put("dyn_qdd", qdd);
  put("dyn_rnea", dynamics::rnea(model, data, q0, qd, qdd));
  put("dyn_gravity", dynamics::gravity_torque(model, data, q0));
  put("dyn_nle", dynamics::nonlinear_effects(model, data, q0, qd));
  put("dyn_mass_matrix", dynamics::mass_matrix(model, data, q0));
  put("dyn_aba", dynamics::aba(model, data, q0, qd, qdd));
  put("dyn_forward", dynamics::forward_dynamics(model, data, q0, qd, qdd));
  const double ke = dynamics::kinetic_energy(model, data, q0, qd);
  const double pe = dynamics::potential_energy(model, data, q0);
  put("dyn_kinetic", &ke, 1);
  put("dyn_potential", &pe, 1);
  return 0;
}
