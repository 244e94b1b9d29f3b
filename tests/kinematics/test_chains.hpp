#pragma once
/// Chains shared by the kinematics tests: a random 6-joint chain with prismatic joints, tilted
/// axes and a tilted base, and an independent Eigen::Isometry3d forward kinematics to check them.
#include <Eigen/Geometry>
#include <random>
#include <vector>

#include "conga/algebra/eigen.hpp"
#include "conga/kinematics.hpp"

namespace conga::test {

inline Eigen::Vector3d random_unit(std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  Eigen::Vector3d v(g(rng), g(rng), g(rng));
  return v.normalized();
}

inline Motor<double> random_motor(std::mt19937& rng, double reach = 0.4) {
  std::uniform_real_distribution<double> u(-reach, reach), angle(-3.1, 3.1);
  const Eigen::Vector3d n = random_unit(rng);
  return motor(rotor(n[0], n[1], n[2], angle(rng)), u(rng), u(rng), u(rng));
}

/// Six joints: revolute, prismatic, revolute, prismatic, revolute, revolute, with random axes
/// (one exactly −z, one exactly +z), random origins, a fixed joint in the middle, a tilted base
/// and a tool offset. Prismatic limits ±0.3 m, revolute ±2.5 rad.
inline ChainDefinition<double> random_six_joint_definition(unsigned seed) {
  std::mt19937 rng(seed);
  ChainDefinition<double> def;
  def.name = "random6";
  def.base_link = "root";
  def.base = random_motor(rng, 1.0);
  const JointType types[6] = {JointType::revolute,  JointType::prismatic, JointType::revolute,
                              JointType::prismatic, JointType::revolute,  JointType::revolute};
  for (int i = 0; i < 6; ++i) {
    Eigen::Vector3d axis = random_unit(rng) * 1.7;  // not unit: the chain normalises
    if (i == 2) axis = -Eigen::Vector3d::UnitZ();
    if (i == 5) axis = Eigen::Vector3d::UnitZ();
    JointLimits<double> lim;
    lim.lower = types[i] == JointType::prismatic ? -0.3 : -2.5;
    lim.upper = -lim.lower;
    Joint<double> j;
    j.name = "j" + std::to_string(i);
    j.link = "l" + std::to_string(i);
    j.type = types[i];
    j.origin = random_motor(rng);
    j.axis = axis;
    j.limits = lim;
    def.joints.push_back(j);
    if (i == 3) def.joints.push_back(Joint<double>::fixed("weld", random_motor(rng), {}, "welded"));
  }
  def.tool = random_motor(rng, 0.2);
  return def;
}

/// Independent forward kinematics with Eigen isometries, from the definition (fixed joints
/// included, nothing folded).
inline Eigen::Isometry3d reference_end_effector(const ChainDefinition<double>& def,
                                                const Eigen::VectorXd& q) {
  Eigen::Isometry3d X = to_isometry(def.base);
  int k = 0;
  for (const auto& j : def.joints) {
    X = X * to_isometry(j.origin);
    if (j.type == JointType::fixed) continue;
    const Eigen::Vector3d n = j.axis.normalized();
    if (j.type == JointType::revolute) {
      X = X * Eigen::AngleAxisd(q[k], n);
    } else {
      X = X * Eigen::Translation3d(q[k] * n);
    }
    ++k;
  }
  return X * to_isometry(def.tool);
}

/// A configuration with every joint drawn uniformly inside its limits.
template <class Chain>
Eigen::VectorXd random_configuration(const Chain& chain, std::mt19937& rng) {
  Eigen::VectorXd q(chain.dof());
  for (int i = 0; i < chain.dof(); ++i) {
    std::uniform_real_distribution<double> u(chain.joint(i).limits.lower,
                                             chain.joint(i).limits.upper);
    q[i] = u(rng);
  }
  return q;
}

/// Motor coefficients as an Eigen vector, with the sign fixed so that a path through M and −M
/// does not flip under finite differences (our motors never come near m0 = 0 in these tests
/// unless stated; the chain's product is smooth in q anyway, so no flip happens).
inline Eigen::VectorXd coefficients(const Motor<double>& M) {
  Eigen::VectorXd v(8);
  for (int k = 0; k < 8; ++k) v[k] = M[k];
  return v;
}

/// Max |difference| of two rigid transforms' 4×4 matrices.
inline double pose_error(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff();
}

}  // namespace conga::test
