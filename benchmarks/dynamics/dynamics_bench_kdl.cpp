// Orocos KDL's side of dynamics_bench.
#if defined(CONGA_HAVE_KDL)
#include <benchmark/benchmark.h>

#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfdsolver_recursive_newton_euler.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>

#include "panda_bench_common.hpp"

namespace conga_bench {
namespace {

// Segment i: joint i about the z axis of the frame (R0_i, p0_i), expressed in the parent link's
// frame (axis R0_i·z through p0_i), f_tip = (R0_i, p0_i), inertia in the tip (= link i) frame —
// the same layout kdl_parser gives a URDF.
KDL::Chain build_kdl_panda() {
  const auto& ours = panda_model();
  KDL::Chain chain;
  for (int i = 0; i < 7; ++i) {
    const auto& b = ours.body(i);
    const Eigen::Matrix3d& R = b.origin_rotation;
    const Eigen::Vector3d& p = b.origin_translation;
    const Eigen::Vector3d axis = R * b.axis;
    const KDL::Frame tip(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2),
                                       R(2, 0), R(2, 1), R(2, 2)),
                         KDL::Vector(p.x(), p.y(), p.z()));
    const KDL::Joint joint("joint" + std::to_string(i + 1), KDL::Vector(p.x(), p.y(), p.z()),
                           KDL::Vector(axis.x(), axis.y(), axis.z()), KDL::Joint::RotAxis);
    const Eigen::Vector3d c = b.inertia.com();
    const Eigen::Matrix3d Ic = b.inertia.inertia_about_com();
    const KDL::RigidBodyInertia I(
        b.inertia.mass, KDL::Vector(c.x(), c.y(), c.z()),
        KDL::RotationalInertia(Ic(0, 0), Ic(1, 1), Ic(2, 2), Ic(0, 1), Ic(0, 2), Ic(1, 2)));
    chain.addSegment(KDL::Segment("link" + std::to_string(i + 1), joint, tip, I));
  }
  return chain;
}

struct Kdl {
  KDL::Chain chain = build_kdl_panda();
  KDL::Vector gravity{0, 0, -9.81};
  KDL::ChainIdSolver_RNE id{chain, gravity};
  KDL::ChainDynParam dyn{chain, gravity};
  KDL::ChainFdSolver_RNE fd{chain, gravity};
  KDL::JntArray q{7}, v{7}, a{7}, tau{7}, out{7};
  KDL::Wrenches f_ext{7, KDL::Wrench::Zero()};
  KDL::JntSpaceInertiaMatrix H{7};
  void load(int k) {
    const auto& in = inputs();
    q.data = in.q[static_cast<std::size_t>(k)];
    v.data = in.v[static_cast<std::size_t>(k)];
    a.data = in.a[static_cast<std::size_t>(k)];
    tau.data = in.tau[static_cast<std::size_t>(k)];
  }
};

// KDL solvers take JntArrays; the inputs are converted before the loop, cycled through 64 slots.
struct KdlInputs {
  std::vector<KDL::JntArray> q, v, a, tau;
  KdlInputs() {
    const auto& in = inputs();
    for (int k = 0; k < kInputs; ++k) {
      const auto s = static_cast<std::size_t>(k);
      q.emplace_back(7);
      v.emplace_back(7);
      a.emplace_back(7);
      tau.emplace_back(7);
      q.back().data = in.q[s];
      v.back().data = in.v[s];
      a.back().data = in.a[s];
      tau.back().data = in.tau[s];
    }
  }
};

void BM_kdl_rnea(benchmark::State& state) {
  Kdl kdl;
  const KdlInputs in;
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(kdl.id.CartToJnt(in.q[k], in.v[k], in.a[k], kdl.f_ext, kdl.out));
    benchmark::ClobberMemory();
    k = (k + 1) % kInputs;
  }
}
void BM_kdl_gravity(benchmark::State& state) {
  Kdl kdl;
  const KdlInputs in;
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(kdl.dyn.JntToGravity(in.q[k], kdl.out));
    benchmark::ClobberMemory();
    k = (k + 1) % kInputs;
  }
}
void BM_kdl_mass_matrix(benchmark::State& state) {
  Kdl kdl;
  const KdlInputs in;
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(kdl.dyn.JntToMass(in.q[k], kdl.H));
    benchmark::ClobberMemory();
    k = (k + 1) % kInputs;
  }
}
void BM_kdl_forward_crba(benchmark::State& state) {
  Kdl kdl;
  const KdlInputs in;
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(kdl.fd.CartToJnt(in.q[k], in.v[k], in.tau[k], kdl.f_ext, kdl.out));
    benchmark::ClobberMemory();
    k = (k + 1) % kInputs;
  }
}

BENCHMARK(BM_kdl_rnea)->Name("kdl/rnea");
BENCHMARK(BM_kdl_gravity)->Name("kdl/gravity");
BENCHMARK(BM_kdl_mass_matrix)->Name("kdl/mass_matrix");
BENCHMARK(BM_kdl_forward_crba)->Name("kdl/forward_crba");

}  // namespace

Results kdl_results(const Vec7& q, const Vec7& v, const Vec7& a, const Vec7& tau) {
  Kdl kdl;
  kdl.q.data = q;
  kdl.v.data = v;
  kdl.a.data = a;
  kdl.tau.data = tau;
  Results r;
  KDL::JntArray zero(7);
  kdl.dyn.JntToGravity(kdl.q, kdl.out);
  r.gravity = kdl.out.data;
  kdl.id.CartToJnt(kdl.q, kdl.v, zero, kdl.f_ext, kdl.out);
  r.nonlinear = kdl.out.data;
  kdl.id.CartToJnt(kdl.q, kdl.v, kdl.a, kdl.f_ext, kdl.out);
  r.rnea = kdl.out.data;
  kdl.dyn.JntToMass(kdl.q, kdl.H);
  r.mass = kdl.H.data;
  kdl.fd.CartToJnt(kdl.q, kdl.v, kdl.tau, kdl.f_ext, kdl.out);
  r.ddq = kdl.out.data;
  return r;
}

}  // namespace conga_bench
#endif
