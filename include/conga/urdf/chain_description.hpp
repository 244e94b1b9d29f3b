#pragma once
/// A serial chain read from a URDF, in plain Eigen types: what the loader found between a root and
/// a tip link, after folding fixed joints and merging rigidly attached bodies. It does not depend
/// on the kinematics module; `conga/urdf/load_chain.hpp` turns it into a `conga::Chain`.
#include <Eigen/Geometry>
#include <cstddef>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace conga::urdf {

/// Mass properties of one rigid body, expressed in the frame of the body's link.
/// Invariants: mass ≥ 0 and finite; `inertia` finite, symmetric, positive semi-definite (point
/// masses and thin rods are allowed), principal moments obeying the triangle inequality; a body of
/// zero mass has com = 0 (a rotational inertia the URDF gives it is kept).
struct BodyInertia {
  double mass = 0.0;                                  ///< kg
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      ///< centre of mass, m, in the link frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< kg·m², about com, link-frame axes
  /// The URDF links this body carries (with or without an `<inertial>`), in walk order.
  std::vector<std::string> links;
};

/// One movable joint of the chain together with the rigid body it moves.
struct JointDescription {
  /// The joint types a chain can move along. URDF `fixed` joints never appear here (they are folded
  /// into origins), nor do joints locked through `LoadOptions::lock_joints`; `floating` and
  /// `planar` joints on the path are a `LoadError`. This is the file's vocabulary; the library's
  /// one joint enum is `conga::JointType` (kinematics/joint_type.hpp), onto which `load_chain`
  /// maps revolute → revolute, continuous → revolute with lower = −∞ and upper = +∞, prismatic →
  /// prismatic (docs/conventions.md §2).
  enum class Type {
    revolute,    ///< rotation about `axis`, position limits from the URDF
    continuous,  ///< rotation about `axis` without position limits (lower = −∞, upper = +∞)
    prismatic,   ///< translation along `axis`
  };

  /// Limits of one joint, in rad (rad/s, N·m) for revolute/continuous joints and m (m/s, N) for
  /// prismatic joints. An absent bound is an infinity: a continuous joint has lower = −∞ and
  /// upper = +∞, and a joint without a `<limit>` element has velocity = effort = +∞. Values the
  /// URDF gives are kept as written (a URDF velocity of 0 stays 0). Never NaN; lower ≤ upper. URDF
  /// has no acceleration limits: chains loaded from a file carry none.
  struct Limits {
    double lower = -std::numeric_limits<double>::infinity();
    double upper = std::numeric_limits<double>::infinity();
    double velocity = std::numeric_limits<double>::infinity();
    double effort = std::numeric_limits<double>::infinity();
  };

  std::string name;  ///< URDF joint name
  Type type = Type::revolute;
  std::string
      parent_link;  ///< URDF parent link of this joint (possibly reached through fixed joints)
  std::string child_link;  ///< URDF child link; its frame is the joint frame
  /// Pose of the joint frame at q = 0 in the frame of the previous moving body (the child link of
  /// the previous movable joint), or, for the first joint, in the frame of its own parent link
  /// (see `ChainDescription::base`). Fixed and locked joints in between are folded in.
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit vector, in the joint frame
  Limits limits;
  /// The child link and every link rigidly attached to it (through fixed or locked joints,
  /// on or off the root→tip path), merged, in the child link's frame.
  BodyInertia body;
};

/// A rigidly attached URDF link: which body carries it and where.
struct FrameDescription {
  std::string name;  ///< URDF link name
  /// Index of the joint whose body carries the frame, or −1 for the fixed base body (root link).
  int body = -1;
  Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();  ///< pose in that body's link frame
};

[[nodiscard]] std::string_view to_string(JointDescription::Type type) noexcept;

/// A serial chain from `root_link` to `tip_link`. Forward kinematics (all poses in the root link
/// frame):  T_tip(q) = base · Π_i (joints[i].origin · motion_i(q_i)) · tool, where motion_i is the
/// rotation by q_i about (or translation by q_i along) joints[i].axis.
struct ChainDescription {
  std::string robot_name;  ///< the URDF `<robot name>`
  std::string source;      ///< file path or "<string>"
  std::string root_link;
  std::string tip_link;
  /// Root link frame → parent link frame of the first movable joint (fixed joints folded). With no
  /// movable joint on the path, root link → tip link.
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  std::vector<JointDescription> joints;  ///< movable joints from root to tip, in order
  /// Child link frame of the last movable joint → tip link frame (identity with no movable joint).
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
  /// The root link and everything rigidly attached to it, in the root frame. It never moves.
  BodyInertia base_body;
  /// Every link carried rigidly by the base or a moving body, including the root, the tip, the
  /// child links of the joints and links off the path (e.g. a locked finger), in URDF order of
  /// appearance along the tree walk.
  std::vector<FrameDescription> frames;
  /// Links below the root that no body carries because a movable, unlocked joint off the path
  /// leads to them (their mass is NOT in any body), or that `LoadOptions::exclude_links` removed.
  std::vector<std::string> unmodelled_links;

  [[nodiscard]] std::size_t dof() const noexcept { return joints.size(); }

  /// Joint names in chain order.
  [[nodiscard]] std::vector<std::string> joint_names() const;

  /// `joints[i].origin · motion_i(q_i)`; a plain-Eigen reference, not a fast path.
  [[nodiscard]] Eigen::Isometry3d joint_transform(std::size_t i, double q) const;

  /// Poses of the moving bodies (child link frames of the joints) in the root frame. Throws
  /// std::invalid_argument when q.size() != dof().
  [[nodiscard]] std::vector<Eigen::Isometry3d> body_poses(const Eigen::VectorXd& q) const;

  /// Pose of the tip link in the root frame. Throws std::invalid_argument when q.size() != dof().
  [[nodiscard]] Eigen::Isometry3d tip_pose(const Eigen::VectorXd& q) const;

  /// The frame record of a URDF link, or nullptr when no body carries that link.
  [[nodiscard]] const FrameDescription* find_frame(std::string_view link) const noexcept;

  /// Pose of any carried link (see `frames`) in the root frame. Throws std::invalid_argument for
  /// an unknown link or a wrong q size.
  [[nodiscard]] Eigen::Isometry3d frame_pose(std::string_view link, const Eigen::VectorXd& q) const;

  /// Sum of the moving bodies' masses (the base body excluded), kg.
  [[nodiscard]] double moving_mass() const noexcept;
};

}  // namespace conga::urdf
