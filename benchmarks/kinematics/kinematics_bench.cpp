// Panda forward kinematics and Jacobians: conga, Orocos KDL and Pinocchio in one program.
//
// Every library gets the same model, built in code from the same numbers (franka_panda.md §1.2:
// URDF joint origins, all axes z; the TCP = link7 · Trans(0, 0, 0.107) · RotZ(−π/4) ·
// Trans(0, 0, 0.1034)), and the same 64 random configurations inside the joint limits, cycled, so
// that no library sees a constant input. Before timing, main() checks that the three agree on the
// TCP pose and its world-aligned Jacobian.
//
// Cases (the end effector is the TCP):
//   fk_end_effector    the TCP pose (conga: motor; KDL: Frame; Pinocchio: forwardKinematics +
//                      the TCP frame placement)
//   fk_all_links       the pose of every link (conga: link motors of the Kinematics workspace)
//   fk_analytic_jacobian  conga only: M(q) and ∂M/∂q (8×7)
//   fk_geometric_jacobian M(q) and the world-aligned 6×7 Jacobian (KDL: JntToCart + JntToJac,
//                      whose reference point is the end effector and axes the base's; Pinocchio:
//                      computeFrameJacobian(LOCAL_WORLD_ALIGNED), which runs the FK itself)
//   everything         conga only: M, link motors, ∂M/∂q and the geometric Jacobian in one pass
//   batch_*            conga only: the same 64 configurations as one (64, 7) array through
//                      ChainBatch<7> (conga::native_lanes configurations per pack: 8 with
//                      AVX-512, 4 with AVX2), motors and row-major Jacobians into (64, 8) and
//                      (64, rows, 7) arrays; `configuration` is the time per configuration.
//                      batch4_fk_geometric_jacobian: four per pack whatever the build (what an
//                      AVX2 machine runs). single_call_loop_geometric_jacobian: the same arrays
//                      filled by one single call per row, for comparison.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <random>
#include <vector>

#include "conga/algebra/eigen.hpp"
#include "conga/kinematics/batch.hpp"
#include "conga/robots/franka_panda.hpp"

#if defined(CONGA_HAVE_KDL)
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/frames.hpp>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>
#endif
#if defined(CONGA_HAVE_PINOCCHIO)
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/jacobian.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <pinocchio/multibody.hpp>
#endif

namespace {

constexpr double kPi = std::numbers::pi;
constexpr int kConfigurations = 64;

// franka_panda.md §1.2: joint origin xyz and roll (all pitch = yaw = 0, all axes z).
struct Origin {
  double x, y, z, roll;
};
constexpr Origin kOrigins[7] = {
    {0, 0, 0.333, 0},        {0, 0, 0, -kPi / 2},           {0, -0.316, 0, kPi / 2},
    {0.0825, 0, 0, kPi / 2}, {-0.0825, 0.384, 0, -kPi / 2}, {0, 0, 0, kPi / 2},
    {0.088, 0, 0, kPi / 2}};

/// link7 → TCP as a rotation matrix and translation.
Eigen::Isometry3d link7_to_tcp() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translate(Eigen::Vector3d(0, 0, 0.107));
  X.rotate(Eigen::AngleAxisd(-kPi / 4, Eigen::Vector3d::UnitZ()));
  X.translate(Eigen::Vector3d(0, 0, 0.1034));
  return X;
}

/// The TCP pose as the plain product of the transforms above (URDF origin, then the joint's
/// rotation about z, for each joint; then link7 → TCP). Every peer is built from these numbers,
/// so peers_agree() checks conga against this product too, with or without any peer.
Eigen::Matrix4d urdf_tcp_pose(const Eigen::Matrix<double, 7, 1>& q) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 7; ++i) {
    const Origin& o = kOrigins[i];
    X.translate(Eigen::Vector3d(o.x, o.y, o.z));
    X.rotate(Eigen::AngleAxisd(o.roll, Eigen::Vector3d::UnitX()));
    X.rotate(Eigen::AngleAxisd(q[i], Eigen::Vector3d::UnitZ()));
  }
  return (X * link7_to_tcp()).matrix();
}

const std::array<Eigen::Matrix<double, 7, 1>, kConfigurations>& configurations() {
  static const auto configs = [] {
    const conga::Chain<double, 7> panda = conga::robots::franka_panda();
    std::array<Eigen::Matrix<double, 7, 1>, kConfigurations> out;
    std::mt19937 rng(2024);
    for (auto& q : out)
      for (int i = 0; i < 7; ++i)
        q[i] = std::uniform_real_distribution<double>(panda.joint(i).limits.lower,
                                                      panda.joint(i).limits.upper)(rng);
    return out;
  }();
  return configs;
}

// ---- conga ------------------------------------------------------------------------------------

void conga_fk_end_effector(benchmark::State& state) {
  const conga::Chain<double, 7> panda = conga::robots::franka_panda();
  const auto& configs = configurations();
  std::size_t k = 0;
  for (auto _ : state) {
    const conga::Motor<double> M = panda.end_effector(configs[k]);
    benchmark::DoNotOptimize(M);
    k = (k + 1) % kConfigurations;
  }
}
BENCHMARK(conga_fk_end_effector);

void conga_fk_all_links(benchmark::State& state) {
  const conga::Chain<double, 7> panda = conga::robots::franka_panda();
  conga::Kinematics<double, 7> kin;
  const auto& configs = configurations();
  std::size_t k = 0;
  for (auto _ : state) {
    panda.evaluate(configs[k], kin, {true, false, false});
    benchmark::DoNotOptimize(kin);
    k = (k + 1) % kConfigurations;
  }
}
BENCHMARK(conga_fk_all_links);

void conga_fk_analytic_jacobian(benchmark::State& state) {
  const conga::Chain<double, 7> panda = conga::robots::franka_panda();
  conga::Chain<double, 7>::MotorJacobian J;
  const auto& configs = configurations();
  std::size_t k = 0;
  for (auto _ : state) {
    const conga::Motor<double> M = panda.end_effector(configs[k], &J);
    benchmark::DoNotOptimize(M);
    benchmark::DoNotOptimize(J);
    k = (k + 1) % kConfigurations;
  }
}
BENCHMARK(conga_fk_analytic_jacobian);

void conga_fk_geometric_jacobian(benchmark::State& state) {
  const conga::Chain<double, 7> panda = conga::robots::franka_panda();
  conga::Chain<double, 7>::GeometricJacobian J;
  const auto& configs = configurations();
  std::size_t k = 0;
  for (auto _ : state) {
    const conga::Motor<double> M =
        panda.end_effector(configs[k], &J, conga::JacobianFrame::world_aligned);
    benchmark::DoNotOptimize(M);
    benchmark::DoNotOptimize(J);
    k = (k + 1) % kConfigurations;
  }
}
BENCHMARK(conga_fk_geometric_jacobian);

void conga_everything(benchmark::State& state) {
  const conga::Chain<double, 7> panda = conga::robots::franka_panda();
  conga::Kinematics<double, 7> kin;
  const auto& configs = configurations();
  std::size_t k = 0;
  for (auto _ : state) {
    panda.evaluate(configs[k], kin, {true, true, true, conga::JacobianFrame::world_aligned});
    benchmark::DoNotOptimize(kin);
    k = (k + 1) % kConfigurations;
  }
}
BENCHMARK(conga_everything);

/// The 64 configurations as one row-major (64, 7) array, and outputs for a batch of them.
struct BatchArrays {
  std::vector<double> Q, motors, jacobians;
  BatchArrays()
      : Q(7 * kConfigurations), motors(8 * kConfigurations), jacobians(56 * kConfigurations) {
    for (int k = 0; k < kConfigurations; ++k)
      for (int j = 0; j < 7; ++j)
        Q[static_cast<std::size_t>(7 * k + j)] = configurations()[static_cast<std::size_t>(k)][j];
  }
};

void set_configuration_counter(benchmark::State& state) {
  state.counters["configuration"] = benchmark::Counter(
      kConfigurations, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void conga_batch_fk_end_effector(benchmark::State& state) {
  const conga::ChainBatch<7> batch(conga::robots::franka_panda());
  BatchArrays a;
  for (auto _ : state) {
    batch.end_effector(a.Q.data(), 0, kConfigurations, a.motors.data());
    benchmark::DoNotOptimize(a.motors.data());
    benchmark::ClobberMemory();
  }
  set_configuration_counter(state);
}
BENCHMARK(conga_batch_fk_end_effector);

void conga_batch_fk_analytic_jacobian(benchmark::State& state) {
  const conga::ChainBatch<7> batch(conga::robots::franka_panda());
  BatchArrays a;
  for (auto _ : state) {
    batch.end_effector(a.Q.data(), 0, kConfigurations, a.motors.data(), a.jacobians.data());
    benchmark::DoNotOptimize(a.motors.data());
    benchmark::DoNotOptimize(a.jacobians.data());
    benchmark::ClobberMemory();
  }
  set_configuration_counter(state);
}
BENCHMARK(conga_batch_fk_analytic_jacobian);

/// FK + world-aligned geometric Jacobians of the 64 configurations, W per pack.
template <int W>
void batch_fk_geometric_jacobian(benchmark::State& state) {
  const conga::ChainBatch<7, W> batch(conga::robots::franka_panda());
  BatchArrays a;
  for (auto _ : state) {
    batch.end_effector(a.Q.data(), 0, kConfigurations, a.motors.data(), a.jacobians.data(),
                       conga::JacobianFrame::world_aligned);
    benchmark::DoNotOptimize(a.motors.data());
    benchmark::DoNotOptimize(a.jacobians.data());
    benchmark::ClobberMemory();
  }
  set_configuration_counter(state);
}
void conga_batch_fk_geometric_jacobian(benchmark::State& state) {
  batch_fk_geometric_jacobian<conga::native_lanes>(state);
}
BENCHMARK(conga_batch_fk_geometric_jacobian);
void conga_batch4_fk_geometric_jacobian(benchmark::State& state) {
  batch_fk_geometric_jacobian<4>(state);
}
BENCHMARK(conga_batch4_fk_geometric_jacobian);

void conga_single_call_loop_geometric_jacobian(benchmark::State& state) {
  const conga::Chain<double, 7> panda = conga::robots::franka_panda();
  BatchArrays a;
  conga::Chain<double, 7>::GeometricJacobian J;
  for (auto _ : state) {
    for (int k = 0; k < kConfigurations; ++k) {
      const auto row = static_cast<std::size_t>(k);
      const conga::Motor<double> M =
          panda.end_effector(Eigen::Map<const Eigen::Matrix<double, 7, 1>>(&a.Q[7 * row]), &J,
                             conga::JacobianFrame::world_aligned);
      std::copy(M.c.begin(), M.c.end(), &a.motors[8 * row]);
      Eigen::Map<Eigen::Matrix<double, 6, 7, Eigen::RowMajor>> out(&a.jacobians[42 * row]);
      out = J;
    }
    benchmark::DoNotOptimize(a.motors.data());
    benchmark::DoNotOptimize(a.jacobians.data());
    benchmark::ClobberMemory();
  }
  set_configuration_counter(state);
}
BENCHMARK(conga_single_call_loop_geometric_jacobian);

void conga_fk_end_effector_dynamic(benchmark::State& state) {
  const conga::Chain<double> panda = conga::robots::franka_panda().cast<double, Eigen::Dynamic>();
  std::array<Eigen::VectorXd, kConfigurations> configs;
  for (int i = 0; i < kConfigurations; ++i)
    configs[static_cast<std::size_t>(i)] = configurations()[static_cast<std::size_t>(i)];
  std::size_t k = 0;
  for (auto _ : state) {
    const conga::Motor<double> M = panda.end_effector(configs[k]);
    benchmark::DoNotOptimize(M);
    k = (k + 1) % kConfigurations;
  }
}
BENCHMARK(conga_fk_end_effector_dynamic);

// ---- Orocos KDL -------------------------------------------------------------------------------
#if defined(CONGA_HAVE_KDL)

KDL::Chain make_kdl_panda() {
  // A KDL segment is joint-then-tip-frame, so each URDF origin becomes the tip of the previous
  // segment: a fixed segment carries origin 1, segment i (joint i) carries origin i+1, and the
  // last carries link7 → TCP.
  const auto frame = [](const Origin& o) {
    return KDL::Frame(KDL::Rotation::RPY(o.roll, 0, 0), KDL::Vector(o.x, o.y, o.z));
  };
  KDL::Chain chain;
  chain.addSegment(KDL::Segment("panda_link0", KDL::Joint(KDL::Joint::None), frame(kOrigins[0])));
  for (int i = 0; i < 6; ++i)
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), frame(kOrigins[i + 1])));
  const Eigen::Isometry3d tcp = link7_to_tcp();
  const Eigen::Matrix3d R = tcp.linear();
  chain.addSegment(KDL::Segment(
      KDL::Joint(KDL::Joint::RotZ),
      KDL::Frame(
          KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1),
                        R(2, 2)),
          KDL::Vector(tcp.translation().x(), tcp.translation().y(), tcp.translation().z()))));
  return chain;
}

std::array<KDL::JntArray, kConfigurations> kdl_configurations() {
  std::array<KDL::JntArray, kConfigurations> out;
  for (int c = 0; c < kConfigurations; ++c) {
    out[static_cast<std::size_t>(c)] = KDL::JntArray(7);
    for (int i = 0; i < 7; ++i)
      out[static_cast<std::size_t>(c)](static_cast<unsigned>(i)) =
          configurations()[static_cast<std::size_t>(c)][i];
  }
  return out;
}

void kdl_fk_end_effector(benchmark::State& state) {
  const KDL::Chain chain = make_kdl_panda();
  KDL::ChainFkSolverPos_recursive fk(chain);
  const auto configs = kdl_configurations();
  KDL::Frame tcp;
  std::size_t k = 0;
  for (auto _ : state) {
    fk.JntToCart(configs[k], tcp);
    benchmark::DoNotOptimize(tcp);
    k = (k + 1) % kConfigurations;
  }
}
BENCHMARK(kdl_fk_end_effector);

void kdl_fk_all_links(benchmark::State& state) {
  const KDL::Chain chain = make_kdl_panda();
  KDL::ChainFkSolverPos_recursive fk(chain);
  const auto configs = kdl_configurations();
  std::vector<KDL::Frame> frames(chain.getNrOfSegments());
  std::size_t k = 0;
  for (auto _ : state) {
    fk.JntToCart(configs[k], frames);
    benchmark::DoNotOptimize(frames.data());
    benchmark::ClobberMemory();
    k = (k + 1) % kConfigurations;
  }
}
BENCHMARK(kdl_fk_all_links);

void kdl_fk_geometric_jacobian(benchmark::State& state) {
  const KDL::Chain chain = make_kdl_panda();
  KDL::ChainFkSolverPos_recursive fk(chain);
  KDL::ChainJntToJacSolver jac(chain);
  const auto configs = kdl_configurations();
  KDL::Frame tcp;
  KDL::Jacobian J(7);
  std::size_t k = 0;
  for (auto _ : state) {
    fk.JntToCart(configs[k], tcp);
    jac.JntToJac(configs[k], J);
    benchmark::DoNotOptimize(tcp);
    benchmark::DoNotOptimize(J.data.data());
    benchmark::ClobberMemory();
    k = (k + 1) % kConfigurations;
  }
}
BENCHMARK(kdl_fk_geometric_jacobian);

#endif

// ---- Pinocchio --------------------------------------------------------------------------------
#if defined(CONGA_HAVE_PINOCCHIO)

struct PinocchioPanda {
  pinocchio::Model model;
  pinocchio::FrameIndex tcp = 0;
};

PinocchioPanda make_pinocchio_panda() {
  PinocchioPanda p;
  using SE3 = pinocchio::SE3;
  pinocchio::JointIndex parent = 0;
  for (int i = 0; i < 7; ++i) {
    const Origin& o = kOrigins[i];
    const SE3 placement(Eigen::AngleAxisd(o.roll, Eigen::Vector3d::UnitX()).toRotationMatrix(),
                        Eigen::Vector3d(o.x, o.y, o.z));
    parent = p.model.addJoint(parent, pinocchio::JointModelRZ(), placement,
                              "panda_joint" + std::to_string(i + 1));
  }
  const Eigen::Isometry3d tcp = link7_to_tcp();
  p.tcp = p.model.addFrame(pinocchio::Frame(
      "panda_hand_tcp", parent, SE3(tcp.linear(), tcp.translation()), pinocchio::OP_FRAME));
  return p;
}

void pinocchio_fk_end_effector(benchmark::State& state) {
  const PinocchioPanda p = make_pinocchio_panda();
  pinocchio::Data data(p.model);
  const auto& configs = configurations();
  std::size_t k = 0;
  for (auto _ : state) {
    pinocchio::forwardKinematics(p.model, data, configs[k]);
    pinocchio::updateFramePlacement(p.model, data, p.tcp);
    benchmark::DoNotOptimize(data.oMf[p.tcp]);
    k = (k + 1) % kConfigurations;
  }
}
BENCHMARK(pinocchio_fk_end_effector);

void pinocchio_fk_all_links(benchmark::State& state) {
  const PinocchioPanda p = make_pinocchio_panda();
  pinocchio::Data data(p.model);
  const auto& configs = configurations();
  std::size_t k = 0;
  for (auto _ : state) {
    pinocchio::forwardKinematics(p.model, data, configs[k]);
    benchmark::DoNotOptimize(data.oMi.back());
    k = (k + 1) % kConfigurations;
  }
}
BENCHMARK(pinocchio_fk_all_links);

void pinocchio_fk_geometric_jacobian(benchmark::State& state) {
  const PinocchioPanda p = make_pinocchio_panda();
  pinocchio::Data data(p.model);
  pinocchio::Data::Matrix6x J(6, 7);
  J.setZero();
  const auto& configs = configurations();
  std::size_t k = 0;
  for (auto _ : state) {
    // Runs the forward kinematics itself and leaves data.oMf[tcp] updated.
    pinocchio::computeFrameJacobian(p.model, data, configs[k], p.tcp,
                                    pinocchio::LOCAL_WORLD_ALIGNED, J);
    benchmark::DoNotOptimize(J.data());
    benchmark::ClobberMemory();
    k = (k + 1) % kConfigurations;
  }
}
BENCHMARK(pinocchio_fk_geometric_jacobian);

#endif

/// The libraries must agree before their times mean anything.
bool peers_agree() {
  const conga::Chain<double, 7> panda = conga::robots::franka_panda();
  bool ok = true;
  for (int c = 0; c < 4; ++c) {
    const Eigen::Matrix<double, 7, 1>& q = configurations()[static_cast<std::size_t>(c)];
    conga::Chain<double, 7>::GeometricJacobian J;
    const Eigen::Matrix4d X =
        conga::to_matrix(panda.end_effector(q, &J, conga::JacobianFrame::world_aligned));
    {
      const double e = (urdf_tcp_pose(q) - X).cwiseAbs().maxCoeff();
      std::printf("kinematics_bench: URDF transforms vs conga, config %d: max difference %.2e\n", c,
                  e);
      ok = ok && e < 1e-12;
    }
    (void)J;  // compared with the peers' Jacobians below, when there are peers
#if defined(CONGA_HAVE_KDL)
    {
      const KDL::Chain chain = make_kdl_panda();
      KDL::ChainFkSolverPos_recursive fk(chain);
      KDL::ChainJntToJacSolver jac(chain);
      KDL::JntArray qk(7);
      for (int i = 0; i < 7; ++i) qk(static_cast<unsigned>(i)) = q[i];
      KDL::Frame tcp;
      KDL::Jacobian Jk(7);
      fk.JntToCart(qk, tcp);
      jac.JntToJac(qk, Jk);
      double e = 0;
      for (int r = 0; r < 3; ++r) {
        e = std::max(e, std::abs(tcp.p(r) - X(r, 3)));
        for (int s = 0; s < 3; ++s) e = std::max(e, std::abs(tcp.M(r, s) - X(r, s)));
      }
      e = std::max(e, (Jk.data - J).cwiseAbs().maxCoeff());
      std::printf("kinematics_bench: KDL vs conga, config %d: max difference %.2e\n", c, e);
      ok = ok && e < 1e-12;
    }
#endif
#if defined(CONGA_HAVE_PINOCCHIO)
    {
      const PinocchioPanda p = make_pinocchio_panda();
      pinocchio::Data data(p.model);
      pinocchio::Data::Matrix6x Jp(6, 7);
      Jp.setZero();
      pinocchio::computeFrameJacobian(p.model, data, q, p.tcp, pinocchio::LOCAL_WORLD_ALIGNED, Jp);
      pinocchio::updateFramePlacement(p.model, data, p.tcp);
      const double e = std::max((data.oMf[p.tcp].toHomogeneousMatrix() - X).cwiseAbs().maxCoeff(),
                                (Jp - J).cwiseAbs().maxCoeff());
      std::printf("kinematics_bench: Pinocchio vs conga, config %d: max difference %.2e\n", c, e);
      ok = ok && e < 1e-12;
    }
#endif
  }
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  if (!peers_agree()) {
    std::fprintf(stderr, "kinematics_bench: the libraries disagree on the same Panda\n");
    return EXIT_FAILURE;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return EXIT_FAILURE;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return EXIT_SUCCESS;
}
