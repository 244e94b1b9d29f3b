#pragma once
/// Access to tests/data/panda_pinocchio_reference.json (Pinocchio 4.1.0 oracle, see the README
/// next to it) for the dynamics tests.
#include <string>
#include <vector>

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

}  // namespace conga::test
