#pragma once
/// Access to tests/data/panda_pinocchio_reference.json (Pinocchio 4.1.0 oracle, see the README
/// next to it) for the dynamics tests.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "conga/dynamics/data.hpp"

#include "dynamics/json_reader.hpp"
#include "dynamics/panda_dynamics_model.hpp"

namespace conga::test {

inline const Json& pinocchio_reference() {
  static const Json j =
      load_json(std::string(CONGA_TEST_DATA_DIR) + "/panda_pinocchio_reference.json");
  return j;
}

inline const std::vector<std::string>& reference_configs() {
  static const std::vector<std::string> names = {"zero", "home", "pose_a", "pose_b", "pose_c"};
  return names;
}

inline const char* variant_key(PandaVariant v) {
  return v == PandaVariant::arm_hand ? "arm_hand" : "arm_only";
}

inline Eigen::Matrix<double, 7, 1> ref_vector(const Json& node) {
  const Eigen::VectorXd v = node.as_vector();
  if (v.size() != 7) throw std::runtime_error("reference vector is not 7 long");
  return v;
}
inline Eigen::Matrix<double, 7, 7> ref_matrix(const Json& node) {
  const Eigen::MatrixXd m = node.as_matrix();
  if (m.rows() != 7 || m.cols() != 7) throw std::runtime_error("reference matrix is not 7x7");
  return m;
}

/// Runs `forward(model, data, q, v, tau)` at every reference configuration (Pinocchio's v and τ)
/// and expects its joint accelerations within `bound` of Pinocchio's ABA; returns the largest
/// deviation [rad/s²].
template <class Forward>
double worst_error_against_pinocchio_aba(PandaVariant variant, double bound, Forward forward) {
  const Json& ref = pinocchio_reference();
  const auto model = panda_dynamics_model<double>(variant);
  dynamics::Data<double, 7> data(model);
  const Eigen::Matrix<double, 7, 1> v = ref_vector(ref["v_fixed"]);
  const Eigen::Matrix<double, 7, 1> tau = ref_vector(ref["tau_fixed"]);
  double worst = 0;
  for (const auto& name : reference_configs()) {
    SCOPED_TRACE(name);
    const Json& c = ref["variants"][variant_key(variant)]["configs"][name];
    const Eigen::Matrix<double, 7, 1> ddq = forward(model, data, ref_vector(c["q"]), v, tau);
    const double error = (ddq - ref_vector(c["aba"])).cwiseAbs().maxCoeff();
    EXPECT_LT(error, bound);
    worst = std::max(worst, error);
  }
  return worst;
}

}  // namespace conga::test
