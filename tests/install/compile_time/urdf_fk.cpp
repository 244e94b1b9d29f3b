// Compile-time program 1 of 3 (scripts/measure_compile_time.sh): a robot loaded from URDF, its
// end-effector motor and both Jacobians. Run by the install test with the installed Panda.
#include <conga/kinematics.hpp>
#include <conga/urdf.hpp>
#include <cstdio>
#include <string>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: urdf_fk ROBOT.urdf\n");
    return 1;
  }
  conga::urdf::LoadOptions options;
  options.tip_link = "panda_hand_tcp";
  const auto chain = conga::urdf::load_chain(argv[1], options);
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(chain.dof(), 0.3);
  Eigen::Matrix<double, 8, Eigen::Dynamic> J_m_q(8, chain.dof());
  const conga::Motor<double> M = chain.end_effector(q, &J_m_q);
  const auto J_twist_q = chain.geometric_jacobian(q);
  std::printf("urdf_fk: %d joints, |dM/dq| = %.6f, |J| = %.6f, M[0] = %.6f\n", chain.dof(),
              J_m_q.norm(), J_twist_q.norm(), M[0]);
  return J_m_q.allFinite() && J_twist_q.allFinite() ? 0 : 1;
}
