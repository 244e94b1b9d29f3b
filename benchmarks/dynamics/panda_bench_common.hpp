#pragma once
// Shared by the translation units of dynamics_bench: the Panda (arm_hand: hand and closed fingers
// welded to link 7) as conga builds it, the inputs every library is timed on, and the result
// record each peer returns for the pre-timing cross-check. Each peer lives in its own translation
// unit because Pinocchio's headers alone take ~50 s and ~2 GB to compile.
#include <Eigen/Core>
#include <array>

#include "conga/dynamics/model.hpp"

namespace conga_bench {

using Vec7 = Eigen::Matrix<double, 7, 1>;
using Mat7 = Eigen::Matrix<double, 7, 7>;

constexpr int kInputs = 64;  // cycled, so that no library sees a constant input

struct Inputs {
  std::array<Vec7, kInputs> q, v, a, tau;
};
const Inputs& inputs();

/// conga's Panda model, from conga::robots::franka_panda (flange tool, arm_hand); the peers are
/// built from its bodies (joint origins, com, inertia about the com) so that all libraries
/// integrate the very same numbers.
const conga::dynamics::Model<double, 7>& panda_model();

struct Results {
  Vec7 gravity, nonlinear, rnea, ddq;
  Mat7 mass;  // full symmetric
};

#if defined(CONGA_HAVE_PINOCCHIO)
Results pinocchio_results(const Vec7& q, const Vec7& v, const Vec7& a, const Vec7& tau);
#endif
#if defined(CONGA_HAVE_KDL)
Results kdl_results(const Vec7& q, const Vec7& v, const Vec7& a, const Vec7& tau);
#endif

}  // namespace conga_bench
