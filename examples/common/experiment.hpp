#pragma once
// What the paper's experiments share: the dual-Panda rig with the TCP as end effector, the
// start configuration (both arms at home), a solver entry point that takes --solver into account,
// and the JSON fields every example writes. The functions that instantiate the solver, Ceres or
// the Panda's chain are defined once, in experiment.cpp (library conga_example_experiments), so
// that a program or test including this header does not compile them again.
#include <Eigen/Core>
#include <cstdio>
#include <stdexcept>
#include <string>

#include <conga/algebra/eigen.hpp>
#include <conga/cdts.hpp>
#include <conga/optim/joint_change_residual.hpp>
#include <conga/optim/problem.hpp>
#include <conga/optim/solver.hpp>
#include <conga/robots.hpp>

#include "arguments.hpp"
#include "json_writer.hpp"

namespace conga::examples {

using Rig = robots::DualArmRig<double, 7, 7>;
using System = cdts::DualArm<double, 7, 7>;
using Configuration = Eigen::Matrix<double, 14, 1>;
using Problem = optim::Problem<14>;

/// The rig of the paper's experiments: two Pandas on the table, end effector at the TCP.
inline Rig experiment_rig() {
  return robots::dual_panda_rig<double>(robots::PandaEndEffector::tcp);
}

inline Configuration home_configuration() {
  Configuration q;
  q << robots::franka_panda_home<double>(), robots::franka_panda_home<double>();
  return q;
}

/// Which solver runs the experiment: our Levenberg–Marquardt / augmented Lagrangian
/// (conga::optim::Solver) or the Ceres back-end (conga::optim::solve_with_ceres).
enum class SolverBackend { lm, ceres };

[[nodiscard]] inline const char* to_string(SolverBackend backend) {
  return backend == SolverBackend::ceres ? "ceres" : "lm";
}

/// "lm" or "ceres"; throws std::invalid_argument naming anything else.
[[nodiscard]] inline SolverBackend parse_solver_backend(const std::string& name) {
  if (name == "lm") return SolverBackend::lm;
  if (name == "ceres") return SolverBackend::ceres;
  throw std::invalid_argument("unknown solver '" + name + "' (expected lm or ceres)");
}

/// True when this build has the Ceres back-end (component conga::ceres).
[[nodiscard]] constexpr bool have_ceres_backend() {
#if defined(CONGA_HAVE_CERES_BACKEND)
  return true;
#else
  return false;
#endif
}

/// Solves `problem` from q (overwritten with the result) with the chosen back-end and options.
optim::Summary solve(SolverBackend backend,
                     const Problem& problem,
                     Configuration& q,
                     const optim::Options& options = {});

/// The pattern of eq. 23 that experiments A and C share: min ½‖q − q0‖² subject to
/// constraint(q) = 0 (`rows` rows), with the joint limits as bounds.
template <class Constraint>
Problem minimal_change_problem(const System& system,
                               const Configuration& q0,
                               int rows,
                               const Constraint& constraint,
                               const std::string& name) {
  Problem problem;
  problem.add_residual(optim::JointChangeResidual<14>(q0), 1.0, "joint change");
  problem.add_constraint(rows, constraint, name);
  problem.set_bounds(system.lower_limits(), system.upper_limits());
  return problem;
}

/// The end-effector position of arm k (1 or 2) at q.
Eigen::Vector3d end_effector_position(const System& system, const Configuration& q, int k);

/// The fields every example's JSON carries about the rig.
void write_rig(JsonWriter& json, const Rig& rig);

/// q1_initial, q2_initial, q1, q2, status, iterations, final_cost.
void write_solution(JsonWriter& json,
                    const Configuration& q0,
                    const Configuration& q,
                    const optim::Summary& summary);

inline Eigen::Vector3d to_vector(const std::array<double, 3>& a) {
  return {a[0], a[1], a[2]};
}

}  // namespace conga::examples
