// The translation unit whose compile time docs/benchmarks.md reports for the kinematics module:
// it includes <conga/kinematics.hpp> and the built-in Panda, and evaluates the forward kinematics
// with both Jacobians once (scripts/measure_compile_time.sh
// benchmarks/kinematics/compile_time_panda.cpp).
#include <conga/kinematics.hpp>
#include <conga/robots/franka_panda.hpp>
#include <cstdio>

int main() {
  const conga::Chain<double, 7> panda = conga::robots::franka_panda();
  conga::Kinematics<double, 7> kin;
  panda.evaluate(conga::robots::franka_panda_home(), kin, {true, true, true});
  std::printf("%g %g\n", kin.end_effector[0], kin.J_twist_q(0, 0));
  return 0;
}
