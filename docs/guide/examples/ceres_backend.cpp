// Guide: the Ceres back-end (docs/guide/ceres.md). Component conga::ceres.
#include <Eigen/Core>
#include <conga/optim.hpp>
#include <conga/optim/ceres.hpp>
#include <cstdio>

int main() {
  using namespace conga::optim;
  // The same Problem solves with conga's Solver or with Ceres: here min ½‖q − q0‖² subject to
  // q0 + q1 + q2 = 1 (eq. 23's pattern) within 0 ≤ q ≤ 0.5.
  const Vector<3> q0(0.2, -0.1, 0.4);
  Problem<3> problem;
  problem.add_residual(JointChangeResidual(q0), 1.0, "joint change");
  problem.add_constraint(
      1,
      [](const Vector<3>& q, ValueRef c, JacobianRef<3>* A) {
        c[0] = q.sum() - 1.0;
        if (A != nullptr) A->setOnes();
        return true;
      },
      "sum is one");
  problem.set_bounds(Vector<3>::Zero(), Vector<3>::Constant(0.5));

  Vector<3> ours = q0, theirs = q0;
  const Summary a = Solver<3>().solve(problem, ours);
  const Summary b = solve_with_ceres(problem, theirs);
  std::printf("conga: %s\nceres: %s\n", a.brief_report().c_str(), b.brief_report().c_str());
  std::printf("q = (%.6f, %.6f, %.6f) and (%.6f, %.6f, %.6f)\n", ours[0], ours[1], ours[2],
              theirs[0], theirs[1], theirs[2]);
  return a.success() && b.success() && (ours - theirs).cwiseAbs().maxCoeff() < 1e-6 ? 0 : 1;
}
