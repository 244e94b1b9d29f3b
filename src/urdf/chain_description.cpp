#include <conga/urdf/chain_description.hpp>

#include <stdexcept>

namespace conga::urdf {

std::string_view to_string(JointDescription::Type type) noexcept {
  switch (type) {
    case JointDescription::Type::revolute:
      return "revolute";
    case JointDescription::Type::continuous:
      return "continuous";
    case JointDescription::Type::prismatic:
      return "prismatic";
  }
  return "unknown";
}

std::vector<std::string> ChainDescription::joint_names() const {
  std::vector<std::string> names;
  names.reserve(joints.size());
  for (const JointDescription& joint : joints) names.push_back(joint.name);
  return names;
}

Eigen::Isometry3d ChainDescription::joint_transform(std::size_t i, double q) const {
  const JointDescription& joint = joints.at(i);
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  if (joint.type == JointDescription::Type::prismatic) {
    motion.translation() = q * joint.axis;
  } else {
    motion.linear() = Eigen::AngleAxisd(q, joint.axis).toRotationMatrix();
  }
  return joint.origin * motion;
}

namespace {
void check_size(const ChainDescription& chain, const Eigen::VectorXd& q) {
  if (static_cast<std::size_t>(q.size()) != chain.dof()) {
    throw std::invalid_argument("conga::urdf::ChainDescription: q has " + std::to_string(q.size()) +
                                " entries, the chain '" + chain.robot_name + "' has " +
                                std::to_string(chain.dof()) + " joints");
  }
}
}  // namespace

std::vector<Eigen::Isometry3d> ChainDescription::body_poses(const Eigen::VectorXd& q) const {
  check_size(*this, q);
  std::vector<Eigen::Isometry3d> poses;
  poses.reserve(joints.size());
  Eigen::Isometry3d pose = base;
  for (std::size_t i = 0; i < joints.size(); ++i) {
    pose = pose * joint_transform(i, q[static_cast<Eigen::Index>(i)]);
    poses.push_back(pose);
  }
  return poses;
}

Eigen::Isometry3d ChainDescription::tip_pose(const Eigen::VectorXd& q) const {
  check_size(*this, q);
  if (joints.empty()) return base;
  return body_poses(q).back() * tool;
}

const FrameDescription* ChainDescription::find_frame(std::string_view link) const noexcept {
  for (const FrameDescription& frame : frames) {
    if (frame.name == link) return &frame;
  }
  return nullptr;
}

Eigen::Isometry3d ChainDescription::frame_pose(std::string_view link,
                                               const Eigen::VectorXd& q) const {
  check_size(*this, q);
  const FrameDescription* frame = find_frame(link);
  if (frame == nullptr) {
    throw std::invalid_argument("conga::urdf::ChainDescription: no body of '" + robot_name +
                                "' carries a link named '" + std::string(link) + "'");
  }
  if (frame->body < 0) return frame->offset;
  return body_poses(q)[static_cast<std::size_t>(frame->body)] * frame->offset;
}

double ChainDescription::moving_mass() const noexcept {
  double mass = 0.0;
  for (const JointDescription& joint : joints) mass += joint.body.mass;
  return mass;
}

}  // namespace conga::urdf
