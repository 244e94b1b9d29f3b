// Panda dynamics: conga beside Pinocchio and Orocos KDL (when found) in one program, so that the
// numbers share a run. Every library gets the same model (panda_bench_common.hpp) and the same
// 64 random states (q inside the joint limits, |q̇| ≤ 2 rad/s, |q̈| ≤ 5 rad/s², |τ| ≤ 20 N·m),
// cycled. Before timing, main() checks that the libraries agree (1e-9) on every output.
//
// Cases:
//   rnea               τ = M q̈ + C q̇ + g
//   gravity            g(q)
//   nonlinear_effects  C q̇ + g
//   mass_matrix        M(q) (conga: full symmetric; Pinocchio crba fills the upper triangle; KDL
//                      JntToMass full)
//   aba                forward dynamics by the articulated-body algorithm
//   forward_crba       forward dynamics by CRBA + RNEA + Cholesky (conga's `forward_dynamics`;
//                      KDL's ChainFdSolver_RNE does the same with its own LDLᵀ)
//   *_dynamic          conga with a run-time sized model (Eigen::Dynamic), same algorithms
#include <benchmark/benchmark.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "conga/dynamics.hpp"
#include "conga/robots/franka_panda.hpp"
#include "panda_bench_common.hpp"

namespace conga_bench {

const conga::dynamics::Model<double, 7>& panda_model() {
  static const auto model = conga::dynamics::model_from_chain(conga::robots::franka_panda<double>(
      conga::robots::PandaEndEffector::flange, conga::robots::PandaVariant::arm_hand));
  return model;
}

const Inputs& inputs() {
  static const Inputs in = [] {
    const auto chain = conga::robots::franka_panda<double>();
    Inputs out;
    std::mt19937 rng(2025);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int k = 0; k < kInputs; ++k)
      for (int i = 0; i < 7; ++i) {
        out.q[k][i] = std::uniform_real_distribution<double>(chain.joint(i).limits.lower,
                                                             chain.joint(i).limits.upper)(rng);
        out.v[k][i] = 2.0 * u(rng);
        out.a[k][i] = 5.0 * u(rng);
        out.tau[k][i] = 20.0 * u(rng);
      }
    return out;
  }();
  return in;
}

namespace {

using conga::dynamics::Data;
using conga::dynamics::Model;

Results conga_results(const Vec7& q, const Vec7& v, const Vec7& a, const Vec7& tau) {
  const auto& model = panda_model();
  Data<double, 7> data(model);
  Results r;
  r.gravity = gravity_torque(model, data, q);
  r.nonlinear = nonlinear_effects(model, data, q, v);
  r.rnea = rnea(model, data, q, v, a);
  r.mass = mass_matrix(model, data, q);
  r.ddq = aba(model, data, q, v, tau);
  const Vec7 ddq2 = forward_dynamics(model, data, q, v, tau);
  if ((ddq2 - r.ddq).cwiseAbs().maxCoeff() > 1e-9 * (1 + r.ddq.cwiseAbs().maxCoeff())) {
    std::fprintf(stderr, "conga aba and crba forward dynamics disagree\n");
    std::exit(1);
  }
  return r;
}

double worst_difference(const Results& x, const Results& y) {
  const double scale = 1.0 + y.ddq.cwiseAbs().maxCoeff();
  return std::max({(x.gravity - y.gravity).cwiseAbs().maxCoeff(),
                   (x.nonlinear - y.nonlinear).cwiseAbs().maxCoeff(),
                   (x.rnea - y.rnea).cwiseAbs().maxCoeff(), (x.mass - y.mass).cwiseAbs().maxCoeff(),
                   (x.ddq - y.ddq).cwiseAbs().maxCoeff() / scale});
}

const Model<double>& panda_model_dynamic() {
  static const Model<double> model = [] {
    const auto& fixed = panda_model();
    std::vector<conga::dynamics::Body<double>> bodies(fixed.bodies().begin(), fixed.bodies().end());
    return Model<double>(bodies);
  }();
  return model;
}

template <int N>
const Model<double, N>& model_for() {
  if constexpr (N == 7)
    return panda_model();
  else
    return panda_model_dynamic();
}

template <int N>
void BM_conga_rnea(benchmark::State& state) {
  const auto& model = model_for<N>();
  Data<double, N> data(model);
  const auto& in = inputs();
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(rnea(model, data, in.q[k], in.v[k], in.a[k]).data());
    benchmark::ClobberMemory();
    k = (k + 1) % kInputs;
  }
}

template <int N>
void BM_conga_gravity(benchmark::State& state) {
  const auto& model = model_for<N>();
  Data<double, N> data(model);
  const auto& in = inputs();
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(gravity_torque(model, data, in.q[k]).data());
    benchmark::ClobberMemory();
    k = (k + 1) % kInputs;
  }
}

template <int N>
void BM_conga_nonlinear_effects(benchmark::State& state) {
  const auto& model = model_for<N>();
  Data<double, N> data(model);
  const auto& in = inputs();
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(nonlinear_effects(model, data, in.q[k], in.v[k]).data());
    benchmark::ClobberMemory();
    k = (k + 1) % kInputs;
  }
}

template <int N>
void BM_conga_mass_matrix(benchmark::State& state) {
  const auto& model = model_for<N>();
  Data<double, N> data(model);
  const auto& in = inputs();
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(mass_matrix(model, data, in.q[k]).data());
    benchmark::ClobberMemory();
    k = (k + 1) % kInputs;
  }
}

template <int N>
void BM_conga_aba(benchmark::State& state) {
  const auto& model = model_for<N>();
  Data<double, N> data(model);
  const auto& in = inputs();
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(aba(model, data, in.q[k], in.v[k], in.tau[k]).data());
    benchmark::ClobberMemory();
    k = (k + 1) % kInputs;
  }
}

template <int N>
void BM_conga_forward_crba(benchmark::State& state) {
  const auto& model = model_for<N>();
  Data<double, N> data(model);
  const auto& in = inputs();
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        forward_dynamics_crba(model, data, in.q[k], in.v[k], in.tau[k]).data());
    benchmark::ClobberMemory();
    k = (k + 1) % kInputs;
  }
}

// The joint transforms alone (7 sin/cos pairs and the Rodrigues update): the floor under every
// algorithm above.
void BM_conga_joint_transforms(benchmark::State& state) {
  const auto& model = panda_model();
  Data<double, 7> data(model);
  const auto& in = inputs();
  std::size_t k = 0;
  for (auto _ : state) {
    update_joint_transforms(model, data, in.q[k]);
    benchmark::DoNotOptimize(data.rotation[6].data());
    benchmark::ClobberMemory();
    k = (k + 1) % kInputs;
  }
}

// The same route with Eigen's LLT instead of our unblocked Cholesky (cholesky.hpp), to justify
// having our own.
void BM_conga_forward_crba_eigen_llt(benchmark::State& state) {
  const auto& model = panda_model();
  Data<double, 7> data(model);
  Eigen::LLT<Mat7> llt;
  Vec7 ddq;
  const auto& in = inputs();
  std::size_t k = 0;
  for (auto _ : state) {
    mass_matrix(model, data, in.q[k]);
    nonlinear_effects(model, data, in.q[k], in.v[k]);
    llt.compute(data.mass_matrix);
    ddq = in.tau[k] - data.tau;
    llt.solveInPlace(ddq);
    benchmark::DoNotOptimize(ddq.data());
    benchmark::ClobberMemory();
    k = (k + 1) % kInputs;
  }
}

// The run-time sized model takes Eigen::VectorXd inputs; convert once, outside the loop.
template <>
void BM_conga_rnea<Eigen::Dynamic>(benchmark::State& state) {
  const auto& model = panda_model_dynamic();
  Data<double> data(model);
  const auto& in = inputs();
  std::vector<Eigen::VectorXd> q(in.q.begin(), in.q.end()), v(in.v.begin(), in.v.end()),
      a(in.a.begin(), in.a.end());
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(rnea(model, data, q[k], v[k], a[k]).data());
    benchmark::ClobberMemory();
    k = (k + 1) % kInputs;
  }
}
template <>
void BM_conga_mass_matrix<Eigen::Dynamic>(benchmark::State& state) {
  const auto& model = panda_model_dynamic();
  Data<double> data(model);
  const auto& in = inputs();
  std::vector<Eigen::VectorXd> q(in.q.begin(), in.q.end());
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(mass_matrix(model, data, q[k]).data());
    benchmark::ClobberMemory();
    k = (k + 1) % kInputs;
  }
}
template <>
void BM_conga_forward_crba<Eigen::Dynamic>(benchmark::State& state) {
  const auto& model = panda_model_dynamic();
  Data<double> data(model);
  const auto& in = inputs();
  std::vector<Eigen::VectorXd> q(in.q.begin(), in.q.end()), v(in.v.begin(), in.v.end()),
      t(in.tau.begin(), in.tau.end());
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(forward_dynamics_crba(model, data, q[k], v[k], t[k]).data());
    benchmark::ClobberMemory();
    k = (k + 1) % kInputs;
  }
}
template <>
void BM_conga_aba<Eigen::Dynamic>(benchmark::State& state) {
  const auto& model = panda_model_dynamic();
  Data<double> data(model);
  const auto& in = inputs();
  std::vector<Eigen::VectorXd> q(in.q.begin(), in.q.end()), v(in.v.begin(), in.v.end()),
      t(in.tau.begin(), in.tau.end());
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(aba(model, data, q[k], v[k], t[k]).data());
    benchmark::ClobberMemory();
    k = (k + 1) % kInputs;
  }
}

BENCHMARK(BM_conga_joint_transforms)->Name("conga/joint_transforms");
BENCHMARK(BM_conga_rnea<7>)->Name("conga/rnea");
BENCHMARK(BM_conga_gravity<7>)->Name("conga/gravity");
BENCHMARK(BM_conga_nonlinear_effects<7>)->Name("conga/nonlinear_effects");
BENCHMARK(BM_conga_mass_matrix<7>)->Name("conga/mass_matrix");
BENCHMARK(BM_conga_aba<7>)->Name("conga/aba");
BENCHMARK(BM_conga_forward_crba<7>)->Name("conga/forward_crba");
BENCHMARK(BM_conga_forward_crba_eigen_llt)->Name("conga/forward_crba_eigen_llt");
BENCHMARK(BM_conga_rnea<Eigen::Dynamic>)->Name("conga/rnea_dynamic");
BENCHMARK(BM_conga_mass_matrix<Eigen::Dynamic>)->Name("conga/mass_matrix_dynamic");
BENCHMARK(BM_conga_aba<Eigen::Dynamic>)->Name("conga/aba_dynamic");
BENCHMARK(BM_conga_forward_crba<Eigen::Dynamic>)->Name("conga/forward_crba_dynamic");

}  // namespace
}  // namespace conga_bench

int main(int argc, char** argv) {
  using namespace conga_bench;
  // Agreement before speed: every peer must compute the same numbers as conga. The check below is
  // the same code whichever peers were found; only the table of peers changes (a peer that was not
  // built has no function), so a build without any peer still compiles and uses all of it.
  struct Peer {
    const char* name;
    Results (*results)(const Vec7&, const Vec7&, const Vec7&, const Vec7&);  // null: not built
    double worst = 0.0;
  };
  Peer peers[] = {
#if defined(CONGA_HAVE_PINOCCHIO)
    {"Pinocchio", &pinocchio_results},
#else
    {"Pinocchio", nullptr},
#endif
#if defined(CONGA_HAVE_KDL)
    {"KDL", &kdl_results},
#else
    {"KDL", nullptr},
#endif
  };
  const auto& in = inputs();
  for (int k = 0; k < kInputs; ++k) {
    const Results ours = conga_results(in.q[k], in.v[k], in.a[k], in.tau[k]);
    for (Peer& peer : peers)
      if (peer.results != nullptr)
        peer.worst = std::max(
            peer.worst, worst_difference(peer.results(in.q[k], in.v[k], in.a[k], in.tau[k]), ours));
  }
  bool agree = true;
  for (const Peer& peer : peers) {
    if (peer.results == nullptr) {
      std::printf("check: %s not found, not compared\n", peer.name);
      continue;
    }
    std::printf(
        "check: conga vs %-9s worst difference %.3g (g, C q̇ + g, τ, M absolute; q̈ relative)\n",
        peer.name, peer.worst);
    agree = agree && peer.worst <= 1e-9;
  }
  if (!agree) {
    std::fprintf(stderr, "peers disagree with conga; refusing to time different computations\n");
    return 1;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
