// iLQR (conga/optim/ilqr.hpp) on two Pandas (robots::dual_panda_rig, TCP frames), x = [q; q̇] ∈
// R²⁸, u = q̈ ∈ R¹⁴, Δt = 0.01 s. Two problems:
//
// Reach/N — the problem benchmarks/optim/crocoddyl_ilqr_peer.py builds in Crocoddyl, row for row:
//   semi-implicit Euler (Crocoddyl's IntegratedActionModelEuler), both TCP positions reaching
//   targets 10 cm away, x − x₀ regularisation (OcpModel::set_state_regularization), u
//   regularisation. Written in Crocoddyl's
//   convention (a running node costs Δt × its differential cost w·½‖r‖², the terminal node its
//   cost unscaled), which in ours is ½ w_ours ‖r‖² with w_ours = Δt·w running and w terminal:
//     TCP position   running 10     terminal 1000
//     x − x₀         running 1e-2   terminal 1e-1
//     u              running 1e-3
//   Start: both arms at franka_panda_home(), at rest; cold solves start from u = 0.
// Eq26 — the paper's eq. 26 as tests/optim/ilqr_dual_arm_test.cpp builds it (grasp line, level
//   absolute frame, stay close, velocity, control), horizon 10: what the controller runs at 100 Hz.
//
// Cases (for each problem):
//   Cold      — solve to convergence from u = 0; counters: iterations, cost, per_iteration (s).
//   MpcStep   — closed loop at 100 Hz: apply ū₀, step the plant (the model itself), shift(), solve
//               with max_iterations = 1. An episode is 50 ticks from the start (the cold solve
//               that opens each episode is not timed); the time is per tick.
//   Phase_*   — one forward roll-out, and compute_gains (roll-out + derivatives + adjoint
//               gradient + backward pass), at the start.
//
// `ilqr_bench --report_problem` prints the Reach problem's data as JSON (start, targets, weights,
// FK of both TCPs at two configurations, the cost of a fixed control sequence, the optimal cost
// and first control for N = 10, 20, 50, 100) and exits: the Crocoddyl script checks its model
// against it before it times anything.
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

#include "conga/algebra.hpp"
#include "conga/cdts.hpp"
#include "conga/kinematics/motor_parts.hpp"
#include "conga/optim/ilqr.hpp"
#include "conga/robots.hpp"

namespace {

using namespace conga;
using Model = optim::OcpModel<14, 28, 14>;
using Solver = optim::IlqrSolver<14, 28, 14>;
using State = optim::Vector<28>;
using Control = optim::Vector<14>;
using Q = optim::Vector<14>;

constexpr double kDt = 0.01;
constexpr int kEpisodeTicks = 50;

// ---- Reach: the problem shared with Crocoddyl ---------------------------------------------------

/// Weights in Crocoddyl's convention (see the file comment).
struct ReachWeights {
  double position_running = 10.0, position_terminal = 1000.0;
  double state_running = 1e-2, state_terminal = 1e-1;
  double control = 1e-3;
};

/// Position of one arm's TCP minus its target; Jacobian = the linear rows of the chain's
/// world-aligned geometric Jacobian, in the arm's 7 columns of q = [q1; q2]. (`r.head<3>()`, not
/// `r`: assigning a fixed 3-vector to the dynamic Ref makes g++ 12 -O3 -mavx warn -Warray-bounds
/// about a 4-wide load it never executes.)
struct TcpPosition {
  Chain<double, 7> arm;
  Eigen::Vector3d target;
  int offset = 0;
  bool operator()(const Q& q, optim::ValueRef r, optim::JacobianRef<14>* J) const {
    if (J != nullptr) {
      Eigen::Matrix<double, 6, 7> Jg;
      const Motor<double> M =
          arm.end_effector(q.segment<7>(offset), &Jg, JacobianFrame::world_aligned);
      r.head<3>() = conga::detail::translation_of(M) - target;
      J->middleCols<7>(offset) = Jg.topRows<3>();
    } else {
      r.head<3>() = conga::detail::translation_of(arm.end_effector(q.segment<7>(offset))) - target;
    }
    return true;
  }
};

struct Reach {
  robots::DualArmRig<double, 7, 7> rig = robots::dual_panda_rig();
  ReachWeights weights;
  State x0 = State::Zero();
  std::array<Eigen::Vector3d, 2> targets;

  Reach() {
    const Eigen::Matrix<double, 7, 1> home = robots::franka_panda_home();
    x0.head<7>() = home;
    x0.segment<7>(7) = home;
    // 10 cm forward and down, and 10 cm towards the other arm (arm 1 stands at y = −0.5).
    targets[0] = tcp(0, x0.head<14>()) + Eigen::Vector3d(0.10, 0.10, -0.10);
    targets[1] = tcp(1, x0.head<14>()) + Eigen::Vector3d(0.10, -0.10, -0.10);
  }

  [[nodiscard]] const Chain<double, 7>& arm(int i) const { return i == 0 ? rig.arm1 : rig.arm2; }
  [[nodiscard]] Eigen::Vector3d tcp(int i, const Q& q) const {
    return conga::detail::translation_of(arm(i).end_effector(q.segment<7>(7 * i)));
  }

  [[nodiscard]] Model model(int horizon) const {
    Model m(horizon, optim::DoubleIntegrator{kDt, optim::Discretization::semi_implicit_euler});
    const ReachWeights& w = weights;
    for (int i = 0; i < 2; ++i)
      m.add_configuration_residual(
          3, TcpPosition{arm(i), targets[i], 7 * i},
          optim::NodeWeights{kDt * w.position_running, w.position_terminal},
          i == 0 ? "tcp 1" : "tcp 2");
    // x − x₀ as the diagonal state regularisation (½σ‖x − x₀‖², derivatives in O(n_x)): the
    // same cost as a 28-row state residual with an identity Jacobian.
    m.set_state_regularization(x0, State::Ones(),
                               optim::NodeWeights{kDt * w.state_running, w.state_terminal});
    m.set_control_weight(kDt * w.control);
    return m;
  }
};

const Reach& reach() {
  static const Reach instance;
  return instance;
}

// ---- Eq. 26: tests/optim/ilqr_dual_arm_test.cpp's model, horizon 10
// -------------------------------

struct Eq26 {
  Model model;
  State x0;
};

Eq26 make_eq26(int horizon) {
  const double pi = std::numbers::pi;
  const auto rig = robots::dual_panda_rig();
  const cdts::DualArm<double, 7, 7> system(rig.arm1, rig.arm2);
  auto ws = cdts::make_workspace(system);
  Eigen::Matrix<double, 7, 1> ready;
  ready << 0.0, -pi / 4, 0.0, -3 * pi / 4, 0.0, pi / 2, pi / 4;
  Q q_level;
  q_level << ready, ready;
  Q q_start = q_level;
  q_start[1] += 0.1;  // both hands pitched about world y: the absolute frame tilts by 5.7°
  q_start[8] += 0.1;

  ws->set_configuration(q_level);
  const auto p1 = position(apply(ws->motor1(), point(0.0, 0.0, 0.0)));
  const auto p2 = position(apply(ws->motor2(), point(0.0, 0.0, 0.0)));
  const Line<double> grasp_world = line(point(p1[0], p1[1], p1[2]), point(p2[0], p2[1], p2[2]));
  const Line<double> L1 = apply(reverse(ws->motor1()), grasp_world);
  const Line<double> L2 = apply(reverse(ws->motor2()), grasp_world);
  const Line<double> z_axis = line(std::array{0.0, 0.0, 0.0}, std::array{0.0, 0.0, 1.0});

  Model model(horizon, optim::DoubleIntegrator{kDt});
  model.add_configuration_residual(cdts::LineAlignmentResidual(ws, L1, L2),
                                   optim::NodeWeights{100.0, 100.0}, "eq. 24");
  model.add_configuration_residual(cdts::AbsoluteLineResidual(ws, z_axis),
                                   optim::NodeWeights{100.0, 100.0}, "eq. 25");
  model.add_configuration_residual(
      14,
      [q_start](const Q& q, optim::ValueRef r, optim::JacobianRef<14>* J) {
        r = q - q_start;
        if (J != nullptr) J->setIdentity();
      },
      optim::NodeWeights{1e-2, 1e-2}, "stay close");
  // Velocity ½w‖q̇‖² as the diagonal state regularisation (reference 0, weights 0 on q, 1 on q̇).
  State velocity_weights = State::Zero();
  velocity_weights.tail<14>().setOnes();
  model.set_state_regularization(State::Zero(), velocity_weights, optim::NodeWeights{1e-2, 10.0});
  model.set_control_weight(1e-5);
  State x0 = State::Zero();
  x0.head<14>() = q_start;
  return Eq26{std::move(model), x0};
}

// ---- the cases
// ------------------------------------------------------------------------------------

std::vector<Control> zero_controls(int horizon) {
  return std::vector<Control>(static_cast<std::size_t>(horizon), Control::Zero());
}

void cold(benchmark::State& state, const Model& model, const State& x0) {
  Solver solver;
  optim::IlqrSummary summary;
  const std::vector<Control> zeros = zero_controls(model.horizon());
  solver.solve(model, x0, zeros, summary);  // sizes everything
  double iterations = 0.0;
  for (auto _ : state) {
    solver.solve(model, x0, zeros, summary);
    iterations += summary.iterations;
    benchmark::DoNotOptimize(summary.final_cost);
  }
  if (summary.status != optim::IlqrStatus::converged)
    state.SkipWithError(("not converged: " + summary.brief_report()).c_str());
  state.counters["iterations"] = summary.iterations;
  state.counters["cost"] = summary.final_cost;
  state.counters["per_iteration"] =
      benchmark::Counter(iterations, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void mpc_step(benchmark::State& state, const Model& model, const State& x0) {
  Solver solver;
  optim::IlqrSummary summary;
  const std::vector<Control> zeros = zero_controls(model.horizon());
  const optim::IlqrOptions cold_options;
  optim::IlqrOptions tick_options;
  tick_options.max_iterations = 1;
  State x = x0, next;
  int tick = kEpisodeTicks;
  double ticks = 0.0, iterations = 0.0;
  bool failed = false;
  for (auto _ : state) {
    if (tick == kEpisodeTicks) {  // a new episode: cold solve at the start, not timed
      state.PauseTiming();
      solver.set_options(cold_options);
      solver.solve(model, x0, zeros, summary);
      solver.set_options(tick_options);
      x = x0;
      tick = 0;
      state.ResumeTiming();
    }
    // The plant is the model: one step with the first control of the last solution.
    model.step(x, solver.controls().front(), next, nullptr, nullptr);
    x = next;
    solver.shift();
    solver.solve(model, x, summary);
    failed = failed || summary.status == optim::IlqrStatus::numerical_failure ||
             summary.status == optim::IlqrStatus::bad_input;
    iterations += summary.iterations;
    ticks += 1.0;
    ++tick;
    benchmark::DoNotOptimize(summary.final_cost);
  }
  if (failed) state.SkipWithError("an MPC tick failed");
  state.counters["iterations_per_tick"] = ticks > 0.0 ? iterations / ticks : 0.0;
}

/// One roll-out of the current controls (α = 0) at the start.
void phase_rollout(benchmark::State& state, const Model& model, const State& x0) {
  Solver solver;
  solver.set_controls(model, zero_controls(model.horizon()));
  if (!solver.compute_gains(model, x0)) state.SkipWithError("compute_gains failed");
  for (auto _ : state) benchmark::DoNotOptimize(solver.trial_cost(model, x0, 0.0));
}

/// Roll-out, derivatives of every node, the adjoint gradient and one backward pass at the start.
void phase_gains(benchmark::State& state, const Model& model, const State& x0) {
  Solver solver;
  const std::vector<Control> zeros = zero_controls(model.horizon());
  solver.set_controls(model, zeros);
  bool ok = true;
  for (auto _ : state) {
    ok = solver.compute_gains(model, x0) && ok;
    benchmark::DoNotOptimize(solver.gains().front().data());
  }
  if (!ok) state.SkipWithError("compute_gains failed");
}

void Reach_Cold(benchmark::State& state) {
  const Model model = reach().model(static_cast<int>(state.range(0)));
  cold(state, model, reach().x0);
}
void Reach_MpcStep(benchmark::State& state) {
  const Model model = reach().model(static_cast<int>(state.range(0)));
  mpc_step(state, model, reach().x0);
}
void Reach_Phase_Rollout(benchmark::State& state) {
  const Model model = reach().model(static_cast<int>(state.range(0)));
  phase_rollout(state, model, reach().x0);
}
void Reach_Phase_Gains(benchmark::State& state) {
  const Model model = reach().model(static_cast<int>(state.range(0)));
  phase_gains(state, model, reach().x0);
}
void Eq26_Cold(benchmark::State& state) {
  const Eq26 p = make_eq26(static_cast<int>(state.range(0)));
  cold(state, p.model, p.x0);
}
void Eq26_MpcStep(benchmark::State& state) {
  const Eq26 p = make_eq26(static_cast<int>(state.range(0)));
  mpc_step(state, p.model, p.x0);
}
void Eq26_Phase_Gains(benchmark::State& state) {
  const Eq26 p = make_eq26(static_cast<int>(state.range(0)));
  phase_gains(state, p.model, p.x0);
}

BENCHMARK(Reach_Cold)->Arg(10)->Arg(20)->Arg(50)->Arg(100)->Unit(benchmark::kMicrosecond);
BENCHMARK(Reach_MpcStep)->Arg(10)->Arg(20)->Arg(50)->Arg(100)->Unit(benchmark::kMicrosecond);
BENCHMARK(Reach_Phase_Rollout)->Arg(10)->Arg(100)->Unit(benchmark::kMicrosecond);
BENCHMARK(Reach_Phase_Gains)->Arg(10)->Arg(100)->Unit(benchmark::kMicrosecond);
BENCHMARK(Eq26_Cold)->Arg(10)->Unit(benchmark::kMicrosecond);
BENCHMARK(Eq26_MpcStep)->Arg(10)->Unit(benchmark::kMicrosecond);
BENCHMARK(Eq26_Phase_Gains)->Arg(10)->Unit(benchmark::kMicrosecond);

// ---- --report_problem
// ----------------------------------------------------------------------------

void print_vector(const char* name, const Eigen::Ref<const Eigen::VectorXd>& v, bool comma = true) {
  std::printf("\"%s\": [", name);
  for (Eigen::Index i = 0; i < v.size(); ++i) std::printf("%s%.17g", i == 0 ? "" : ", ", v[i]);
  std::printf("]%s\n", comma ? "," : "");
}

/// A fixed, non-trivial control sequence for the cost check.
std::vector<Control> test_controls(int horizon) {
  std::vector<Control> u(static_cast<std::size_t>(horizon));
  for (int k = 0; k < horizon; ++k)
    for (int i = 0; i < 14; ++i) u[static_cast<std::size_t>(k)][i] = 2.0 * std::sin(0.7 * k + i);
  return u;
}

int report_problem() {
  const Reach& p = reach();
  const ReachWeights& w = p.weights;
  std::printf("{\n\"dt\": %.17g,\n", kDt);
  std::printf(
      "\"weights\": {\"position_running\": %.17g, \"position_terminal\": %.17g, "
      "\"state_running\": %.17g, \"state_terminal\": %.17g, \"control\": %.17g},\n",
      w.position_running, w.position_terminal, w.state_running, w.state_terminal, w.control);
  print_vector("x0", p.x0);
  print_vector("target1", p.targets[0]);
  print_vector("target2", p.targets[1]);
  std::printf("\"fk\": [\n");
  Q q_other;
  for (int i = 0; i < 14; ++i) q_other[i] = 0.3 * std::cos(1.3 * i + 0.2);
  const std::array<Q, 2> configurations{Q(p.x0.head<14>()), q_other};
  for (std::size_t c = 0; c < configurations.size(); ++c) {
    std::printf("{");
    print_vector("q", configurations[c]);
    print_vector("tcp1", p.tcp(0, configurations[c]));
    print_vector("tcp2", p.tcp(1, configurations[c]), false);
    std::printf("}%s\n", c + 1 < configurations.size() ? "," : "");
  }
  std::printf("],\n");
  {
    const int horizon = 10;
    const Model model = p.model(horizon);
    Solver solver;
    const std::vector<Control> u = test_controls(horizon);
    solver.set_controls(model, u);
    if (!solver.compute_gains(model, p.x0)) return 1;
    std::printf("\"cost_check\": {\"horizon\": %d, \"cost\": %.17g, \"controls\": [\n", horizon,
                solver.trial_cost(model, p.x0, 0.0));
    for (int k = 0; k < horizon; ++k) {
      std::printf("[");
      for (int i = 0; i < 14; ++i)
        std::printf("%s%.17g", i == 0 ? "" : ", ", u[static_cast<std::size_t>(k)][i]);
      std::printf("]%s\n", k + 1 < horizon ? "," : "");
    }
    std::printf("]},\n");
  }
  std::printf("\"solutions\": [\n");
  const std::array<int, 4> horizons{10, 20, 50, 100};
  for (std::size_t h = 0; h < horizons.size(); ++h) {
    const Model model = p.model(horizons[h]);
    Solver solver;
    optim::IlqrSummary summary;
    solver.solve(model, p.x0, zero_controls(horizons[h]), summary);
    std::printf("{\"horizon\": %d, \"status\": \"%s\", \"iterations\": %d, \"cost\": %.17g, ",
                horizons[h], std::string(optim::to_string(summary.status)).c_str(),
                summary.iterations, summary.final_cost);
    print_vector("u0", solver.controls().front(), false);
    std::printf("}%s\n", h + 1 < horizons.size() ? "," : "");
  }
  std::printf("]\n}\n");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--report_problem") == 0) return report_problem();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
