// dynamics::Data: a workspace knows the model it was made for, and a result held in it may be
// passed straight back into the next call.
#include "conga/dynamics/data.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <random>
#include <stdexcept>
#include <vector>

#include "conga/dynamics/aba.hpp"
#include "conga/dynamics/crba.hpp"
#include "conga/dynamics/energy.hpp"
#include "conga/dynamics/forward_dynamics.hpp"
#include "conga/dynamics/franka_panda_friction.hpp"
#include "conga/dynamics/rnea.hpp"
#include "dynamics/panda_dynamics_model.hpp"
#include "dynamics/test_util.hpp"

namespace {

using conga::dynamics::Body;
using conga::dynamics::Data;
using conga::dynamics::Model;
using conga::test::Vec7;

Model<double> run_time_sized_panda() {
  const auto fixed = conga::test::panda_dynamics_model<double>();
  return Model<double>(std::vector<Body<double>>(fixed.bodies().begin(), fixed.bodies().end()));
}

// Issue 17: a Data of a 2-joint model handed to rnea with a 7-joint model wrote past its
// buffers (ASan: heap-buffer-overflow). Every entry point now refuses it before writing.
TEST(Data, RefusesAModelOfAnotherSize) {
  const Model<double> small(std::vector<Body<double>>(2));
  const Model<double> panda = run_time_sized_panda();
  Data<double> data(small);
  EXPECT_EQ(data.dof(), 2);
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(7);
  const Eigen::VectorXd tau = Eigen::VectorXd::Constant(7, 1.0);
  EXPECT_THROW(rnea(panda, data, z, z, z), std::invalid_argument);
  EXPECT_THROW(gravity_torque(panda, data, z), std::invalid_argument);
  EXPECT_THROW(nonlinear_effects(panda, data, z, z), std::invalid_argument);
  EXPECT_THROW(mass_matrix(panda, data, z), std::invalid_argument);
  EXPECT_THROW(forward_dynamics(panda, data, z, z, tau), std::invalid_argument);
  EXPECT_THROW(forward_dynamics_crba(panda, data, z, z, tau), std::invalid_argument);
  EXPECT_THROW(aba(panda, data, z, z, tau), std::invalid_argument);
  EXPECT_THROW(update_joint_transforms(panda, data, z), std::invalid_argument);
  EXPECT_THROW(kinetic_energy(panda, data, z, z), std::invalid_argument);
  EXPECT_THROW(potential_energy(panda, data, z), std::invalid_argument);
  try {
    rnea(panda, data, z, z, z);
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "conga::dynamics::rnea: the Data was made for a model with 2 joints, this model "
              "has 7");
  }
  // The Data still works with its own model.
  EXPECT_NO_THROW(gravity_torque(small, data, Eigen::VectorXd::Zero(2)));
}

// Issue 15: `const auto& g = gravity_torque(model, data, q); forward_dynamics(..., g)` returned
// zero acceleration because forward_dynamics overwrote data.tau (= g) before reading it. Every
// output held in a Data, passed back as any input of any entry point on the same Data, must give
// the result that a copy of it gives.
template <int N>
void expect_outputs_may_be_passed_back(const Model<double, N>& model) {
  std::mt19937 rng(3);
  const auto friction = conga::dynamics::franka_panda_friction<double>();
  using V = conga::dynamics::JointVector<double, N>;
  for (int trial = 0; trial < 5; ++trial) {
    const V q = conga::test::random_panda_q(rng);
    const V qd = conga::test::random_vector(rng, 1.5);
    const V qdd = conga::test::random_vector(rng, 3.0);
    const V tau = conga::test::random_vector(rng, 20.0);
    // Each entry point as a function of its three joint vectors (some ignore one).
    const auto fd = [&](Data<double, N>& d, const V& a, const V& b, const V& c) -> V {
      return forward_dynamics(model, d, a, b, c);
    };
    const auto fd_crba = [&](Data<double, N>& d, const V& a, const V& b, const V& c) -> V {
      return forward_dynamics_crba(model, d, a, b, c);
    };
    const auto fd_friction = [&](Data<double, N>& d, const V& a, const V& b, const V& c) -> V {
      return forward_dynamics(model, d, a, b, c, friction);
    };
    const auto fd_aba = [&](Data<double, N>& d, const V& a, const V& b, const V& c) -> V {
      return aba(model, d, a, b, c);
    };
    const auto inverse = [&](Data<double, N>& d, const V& a, const V& b, const V& c) -> V {
      return rnea(model, d, a, b, c);
    };
    const auto nle = [&](Data<double, N>& d, const V& a, const V& b, const V&) -> V {
      return nonlinear_effects(model, d, a, b);
    };
    const std::vector<std::function<V(Data<double, N>&, const V&, const V&, const V&)>> calls{
        fd, fd_crba, fd_friction, fd_aba, inverse, nle};
    for (std::size_t c = 0; c < calls.size(); ++c) {
      for (int slot = 0; slot < 3; ++slot) {
        for (int source = 0; source < 2; ++source) {  // data.tau (by rnea), data.qdd (by aba)
          Data<double, N> data(model);
          const V& out =
              source == 0 ? gravity_torque(model, data, q) : aba(model, data, q, qd, tau);
          const V copy = out;
          V args[3] = {q, qd, slot == 2 ? tau : qdd};
          args[slot] = copy;
          Data<double, N> fresh(model);
          const V expected = calls[c](fresh, args[0], args[1], args[2]);
          const V& a0 = slot == 0 ? out : args[0];
          const V& a1 = slot == 1 ? out : args[1];
          const V& a2 = slot == 2 ? out : args[2];
          const V got = calls[c](data, a0, a1, a2);
          EXPECT_LT((got - expected).cwiseAbs().maxCoeff(), 1e-9)
              << "call " << c << ", input " << slot << " aliasing data."
              << (source == 0 ? "tau" : "qdd");
        }
      }
    }
  }
}

TEST(Data, OutputsMayBePassedBackAsInputs) {
  expect_outputs_may_be_passed_back(conga::test::panda_dynamics_model<double>());
}

TEST(Data, GravityCompensationThenForwardDynamicsMoves) {
  const auto model = conga::test::panda_dynamics_model<double>();
  Data<double, 7> data(model);
  Data<double, 7> other(model);
  std::mt19937 rng(5);
  const Vec7 q = conga::test::random_panda_q(rng);
  const Vec7 qd = conga::test::random_vector(rng, 1.0);
  const auto& g = gravity_torque(model, data, q);
  const Vec7 g_copy = g;
  const Vec7 expected = forward_dynamics(model, other, q, qd, g_copy);
  const Vec7 got = forward_dynamics(model, data, q, qd, g);
  EXPECT_GT(expected.norm(), 1e-3);  // a moving arm under gravity compensation still accelerates
  EXPECT_LT((got - expected).cwiseAbs().maxCoeff(), 1e-12);
}

}  // namespace
