#pragma once
/// Shared helpers of the dynamics tests: random states, an independent forward kinematics of a
/// dynamics::Model written with Eigen transforms, and a finite-difference geometric Jacobian.
#include <Eigen/Geometry>
#include <random>

#include "conga/dynamics/model.hpp"

namespace conga::test {

using Vec7 = Eigen::Matrix<double, 7, 1>;
using Mat7 = Eigen::Matrix<double, 7, 7>;

/// Uniform within the Panda's joint limits (franka_panda.md §3.1).
inline Vec7 random_panda_q(std::mt19937& rng) {
  const Vec7 lo =
      (Vec7() << -2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973).finished();
  const Vec7 hi = (Vec7() << 2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973).finished();
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Vec7 q;
  for (int i = 0; i < 7; ++i) q[i] = lo[i] + u(rng) * (hi[i] - lo[i]);
  return q;
}

inline Vec7 random_vector(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Vec7 v;
  for (int i = 0; i < 7; ++i) v[i] = u(rng);
  return v;
}

inline Eigen::Matrix3d random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Quaterniond r(n(rng), n(rng), n(rng), n(rng));
  return r.normalized().toRotationMatrix();
}

/// world_T_tool of a revolute/prismatic chain, composed with Eigen::Isometry3d — a code path
/// that shares nothing with the dynamics algorithms' joint transforms.
template <int N>
Eigen::Isometry3d world_T_tool(const dynamics::Model<double, N>& model, const Eigen::VectorXd& q) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = model.base_rotation();
  X.translation() = model.base_translation();
  for (int i = 0; i < model.dof(); ++i) {
    const auto& b = model.body(i);
    Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
    origin.linear() = b.origin_rotation;
    origin.translation() = b.origin_translation;
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    if (b.type == dynamics::JointType::revolute)
      motion.linear() = Eigen::AngleAxisd(q[i], b.axis).toRotationMatrix();
    else
      motion.translation() = q[i] * b.axis;
    X = X * origin * motion;
  }
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
  tool.linear() = model.tool_rotation();
  tool.translation() = model.tool_translation();
  return X * tool;
}

/// Geometric Jacobian of the tool frame, rows [linear; angular], world-aligned, by central
/// differences of world_T_tool (the angular rows from the rotation vector of R(q+h)R(q−h)ᵀ).
template <int N>
Eigen::MatrixXd tool_jacobian_world_aligned_fd(const dynamics::Model<double, N>& model,
                                               const Eigen::VectorXd& q,
                                               double h = 1e-6) {
  Eigen::MatrixXd J(6, model.dof());
  for (int i = 0; i < model.dof(); ++i) {
    Eigen::VectorXd qp = q, qm = q;
    qp[i] += h;
    qm[i] -= h;
    const Eigen::Isometry3d Xp = world_T_tool(model, qp), Xm = world_T_tool(model, qm);
    J.col(i).head<3>() = (Xp.translation() - Xm.translation()) / (2 * h);
    const Eigen::AngleAxisd aa(Eigen::Matrix3d(Xp.linear() * Xm.linear().transpose()));
    J.col(i).tail<3>() = aa.axis() * aa.angle() / (2 * h);
  }
  return J;
}

/// Mixed absolute/relative distance max_i |a_i − b_i| / (1 + |b_i|).
template <class A, class B>
double mixed_error(const A& a, const B& b) {
  return ((a - b).array().abs() / (1.0 + b.array().abs())).maxCoeff();
}

}  // namespace conga::test
