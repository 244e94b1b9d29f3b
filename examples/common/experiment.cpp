// The shared experiment functions that instantiate the solver, the Ceres back-end and the Panda's
// chain: compiled once into conga_example_experiments (see experiment.hpp).
#include "experiment.hpp"

#if defined(CONGA_HAVE_CERES_BACKEND)
#include <conga/optim/ceres.hpp>
#endif

namespace conga::examples {

optim::Summary solve(SolverBackend backend,
                     const Problem& problem,
                     Configuration& q,
                     const optim::Options& options) {
  if (backend == SolverBackend::ceres) {
#if defined(CONGA_HAVE_CERES_BACKEND)
    return optim::solve_with_ceres(problem, q, options);
#else
    throw std::runtime_error(
        "this build of conga has no Ceres back-end (component conga::ceres was not built: "
        "Ceres 2.1 not found; Debian: libceres-dev)");
#endif
  }
  optim::Solver<14> solver(options);
  return solver.solve(problem, q);
}

Eigen::Vector3d end_effector_position(const System& system, const Configuration& q, int k) {
  const Motor<double> M =
      k == 1 ? system.arm1().end_effector(q.head<7>()) : system.arm2().end_effector(q.tail<7>());
  return translation_vector(M);
}

void write_rig(JsonWriter& json, const Rig& rig) {
  const Chain<double, 7> flange = robots::franka_panda<double>(robots::PandaEndEffector::flange);
  const Motor<double> flange_to_ee = reverse(flange.tool()) * rig.arm1.tool();
  json.key("rig").begin_object();
  json.member("base1", to_matrix(rig.base1()));
  json.member("base2", to_matrix(rig.base2()));
  json.member("flange_to_ee", to_matrix(flange_to_ee));
  json.member("ee_frame", "panda_hand_tcp");
  json.end_object();
}

void write_solution(JsonWriter& json,
                    const Configuration& q0,
                    const Configuration& q,
                    const optim::Summary& summary) {
  json.member("q1_initial", q0.head<7>());
  json.member("q2_initial", q0.tail<7>());
  json.member("q1", q.head<7>());
  json.member("q2", q.tail<7>());
  json.member("status", std::string(optim::to_string(summary.status)));
  json.member("iterations", summary.iterations);
  json.member("final_cost", summary.final_cost);
  json.member("constraint_violation", summary.constraint_violation);
}

}  // namespace conga::examples
