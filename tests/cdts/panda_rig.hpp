#pragma once
// The two-Panda rig of the kinematics module as CDTS systems: the standard rig, variants with
// tilted/rotated bases, a 7 + 6 system (arm 2's last joint welded), and configurations.
#include <random>

#include "conga/cdts/dual_arm.hpp"
#include "conga/robots/dual_panda_rig.hpp"
#include "test_util.hpp"

namespace conga::test {

inline cdts::DualArm<double, 7, 7> panda_system() {
  const auto rig = robots::dual_panda_rig<double>();
  return {rig.arm1, rig.arm2};
}

/// The rig with both bases tilted and rotated by random rotations (and moved a little).
inline cdts::DualArm<double, 7, 7> tilted_panda_system(std::mt19937& rng) {
  auto rig = robots::dual_panda_rig<double>();
  rig.arm1.set_base(Motor<double>(rig.arm1.base() * random_unit_motor(rng, 0.2)));
  rig.arm2.set_base(Motor<double>(rig.arm2.base() * random_unit_motor(rng, 0.2)));
  return {rig.arm1, rig.arm2};
}

/// A Panda with its 7th joint welded at q7 = 0.3: a 6-joint arm with a different geometry.
inline Chain<double, 6> six_joint_panda() {
  ChainDefinition<double> def = robots::franka_panda<double>().definition();
  Joint<double>& last = def.joints.back();
  last = Joint<double>::fixed(last.name, last.transform(0.3), last.inertial, last.link);
  def.frames.clear();  // the named frames of link 7 and beyond refer to a body that is gone
  return Chain<double, 6>(def);
}

inline cdts::DualArm<double, 7, 6> panda_7_6_system() {
  const auto rig = robots::dual_panda_rig<double>();
  Chain<double, 6> arm2 = six_joint_panda();
  arm2.set_base(rig.arm2.base());
  return {rig.arm1, arm2};
}

template <class Chain>
inline typename Chain::Configuration random_within_limits(std::mt19937& rng, const Chain& chain) {
  typename Chain::Configuration q(chain.dof());
  const auto lo = chain.lower_limits(), hi = chain.upper_limits();
  for (int i = 0; i < chain.dof(); ++i)
    q[i] = std::uniform_real_distribution<double>(lo[i], hi[i])(rng);
  return q;
}

template <class System>
inline typename System::Configuration random_configuration(std::mt19937& rng, const System& s) {
  return s.stack(random_within_limits(rng, s.arm1()), random_within_limits(rng, s.arm2()));
}

/// Re-mounts arm 2 so that M̃2 M1 = M_r exactly at q (M2 = B2 K2(q2), B2 = M1 M̃_r K̃2(q2)).
template <class T, int N1, int N2>
inline cdts::DualArm<T, N1, N2> with_relative_motor(
    const cdts::DualArm<T, N1, N2>& s,
    const typename cdts::DualArm<T, N1, N2>::Configuration& q,
    const Motor<T>& M_r) {
  Chain<T, N1> arm1 = s.arm1();
  Chain<T, N2> arm2 = s.arm2();
  arm2.set_base(identity_motor<T>());
  const Motor<T> M1 = arm1.end_effector(q.head(s.dof1()));
  const Motor<T> K2 = arm2.end_effector(q.tail(s.dof2()));
  arm2.set_base(normalized(Motor<T>(M1 * reverse(M_r) * reverse(K2))));
  return {arm1, arm2};
}

}  // namespace conga::test
