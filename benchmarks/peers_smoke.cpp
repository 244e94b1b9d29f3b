// Smoke test of the two benchmark peers: builds the same three-joint arm in Orocos KDL and in
// Pinocchio, checks that their forward kinematics agree (so a module benchmark can trust that the
// peers are wired up correctly), and times one forward-kinematics call of each.
//
// The arm: revolute z at the base, a 0.3 m link along z, revolute y, a 0.25 m link along x,
// revolute x, a 0.1 m tool offset along x.
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <pinocchio/multibody.hpp>

namespace {

KDL::Chain make_kdl_arm() {
  KDL::Chain chain;
  chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame(KDL::Vector(0, 0, 0.3))));
  chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotY), KDL::Frame(KDL::Vector(0.25, 0, 0))));
  chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotX), KDL::Frame(KDL::Vector(0.1, 0, 0))));
  return chain;
}

// Pinocchio places each joint at the end of the previous link, so the link offsets move to the
// next joint's placement, and the tool offset becomes a frame on the last joint.
pinocchio::Model make_pinocchio_arm() {
  pinocchio::Model model;
  using SE3 = pinocchio::SE3;
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  auto j1 = model.addJoint(0, pinocchio::JointModelRZ(), SE3::Identity(), "j1");
  auto j2 = model.addJoint(j1, pinocchio::JointModelRY(), SE3(I, Eigen::Vector3d(0, 0, 0.3)), "j2");
  auto j3 = model.addJoint(j2, pinocchio::JointModelRX(), SE3(I, Eigen::Vector3d(0.25, 0, 0)), "j3");
  model.addFrame(pinocchio::Frame("tool", j3, SE3(I, Eigen::Vector3d(0.1, 0, 0)),
                                  pinocchio::OP_FRAME));
  return model;
}

const double kAngles[3] = {0.3, -0.7, 1.1};

Eigen::Vector3d kdl_tool(const KDL::Chain& chain) {
  KDL::ChainFkSolverPos_recursive solver(chain);
  KDL::JntArray q(3);
  for (int i = 0; i < 3; ++i) q(i) = kAngles[i];
  KDL::Frame tool;
  solver.JntToCart(q, tool);
  return Eigen::Vector3d(tool.p.x(), tool.p.y(), tool.p.z());
}

Eigen::Vector3d pinocchio_tool(const pinocchio::Model& model) {
  pinocchio::Data data(model);
  const Eigen::Vector3d q(kAngles[0], kAngles[1], kAngles[2]);
  pinocchio::forwardKinematics(model, data, q);
  const auto& joint = data.oMi[model.frames.back().parentJoint];
  return joint.act(model.frames.back().placement.translation());
}

void BM_kdl_forward_kinematics(benchmark::State& state) {
  const KDL::Chain chain = make_kdl_arm();
  KDL::ChainFkSolverPos_recursive solver(chain);
  KDL::JntArray q(3);
  for (int i = 0; i < 3; ++i) q(i) = kAngles[i];
  KDL::Frame tool;
  for (auto _ : state) {
    solver.JntToCart(q, tool);
    benchmark::DoNotOptimize(tool);
  }
}
BENCHMARK(BM_kdl_forward_kinematics);

void BM_pinocchio_forward_kinematics(benchmark::State& state) {
  const pinocchio::Model model = make_pinocchio_arm();
  pinocchio::Data data(model);
  const Eigen::Vector3d q(kAngles[0], kAngles[1], kAngles[2]);
  for (auto _ : state) {
    pinocchio::forwardKinematics(model, data, q);
    benchmark::DoNotOptimize(data.oMi.back());
  }
}
BENCHMARK(BM_pinocchio_forward_kinematics);

}  // namespace

int main(int argc, char** argv) {
  const Eigen::Vector3d kdl = kdl_tool(make_kdl_arm());
  const Eigen::Vector3d pin = pinocchio_tool(make_pinocchio_arm());
  const double difference = (kdl - pin).norm();
  std::printf("peers: KDL tool at (%.6f, %.6f, %.6f), Pinocchio %s, difference %.3g m\n", kdl.x(),
              kdl.y(), kdl.z(), PINOCCHIO_VERSION, difference);
  if (!(difference < 1e-12)) {
    std::fprintf(stderr, "peers: KDL and Pinocchio disagree on the same arm\n");
    return EXIT_FAILURE;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return EXIT_FAILURE;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return EXIT_SUCCESS;
}
