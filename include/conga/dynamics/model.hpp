#pragma once
/// The dynamics model of a serial chain: one rigid body per moving joint.
///
/// Body i hangs from body i−1 (body −1 is the fixed base) through joint i. Its frame is the
/// parent's frame moved by the joint origin (R0_i, p0_i) and then by the joint motion about or
/// along the unit `axis` (given in body i's own frame, so it does not move with q):
///     parent_T_i(q) = (R0_i, p0_i) · Rot(axis, q)          revolute
///     parent_T_i(q) = (R0_i, p0_i) · Trans(axis · q)       prismatic
/// This is the kinematics module's joint description (origin motor + axis) with fixed joints
/// folded into the next origin and their bodies' inertia merged into the body they are welded to.
/// The base frame has pose world_T_base = (base_rotation, base_translation); gravity is given in
/// WORLD axes, so a tilted base changes the torques (docs/math/dynamics.md §3).
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "conga/dynamics/spatial_inertia.hpp"
#include "conga/dynamics/types.hpp"
#include "conga/kinematics/joint_type.hpp"

namespace conga::dynamics {

/// The library's joint kind (conga/kinematics/joint_type.hpp). A body's joint is revolute or
/// prismatic; a Model refuses `fixed` (a chain folds fixed joints into its origins).
using JointType = conga::JointType;

/// One moving joint and the rigid body it carries.
template <class T>
struct Body {
  JointType type = JointType::revolute;
  Vector3<T> axis = Vector3<T>::UnitZ();                ///< unit, in this body's frame
  Matrix3<T> origin_rotation = Matrix3<T>::Identity();  ///< R0: parent axes ← body axes at q=0
  Vector3<T> origin_translation = Vector3<T>::Zero();   ///< p0: body origin in parent [m]
  SpatialInertia<T> inertia;                            ///< about the body origin, body axes

  template <class U>
  Body<U> cast() const {
    Body<U> b;
    b.type = type;
    b.axis = axis.template cast<U>();
    b.origin_rotation = origin_rotation.template cast<U>();
    b.origin_translation = origin_translation.template cast<U>();
    b.inertia = inertia.template cast<U>();
    return b;
  }
};

/// Immutable joint geometry plus mutable inertias, base pose, tool frame and gravity.
///
/// `N` > 0: exactly N bodies, all storage fixed-size. `N == Eigen::Dynamic`: any count ≥ 1.
/// Construction validates every body (unit-normable axis, orthonormal origin rotation, finite
/// values, valid inertia) and throws std::invalid_argument naming the body and the problem.
template <class T, int N = Eigen::Dynamic>
class Model {
 public:
  using Scalar = T;
  static constexpr int joints_at_compile_time = N;
  using Bodies = PerBody<Body<T>, N>;

  /// Per-body constants derived once from the joint geometry so that a joint transform costs
  /// 18 multiply-adds: R(q) = R0 + sin q · A + (1 − cos q) · B with A = R0[a]×, B = R0[a]×²
  /// (Rodrigues' formula multiplied through by R0), and for a prismatic joint p(q) = p0 + q · d,
  /// d = R0 a.
  struct JointCache {
    Matrix3<T> rotation_sin = Matrix3<T>::Zero();      ///< A = R0 [a]×
    Matrix3<T> rotation_versine = Matrix3<T>::Zero();  ///< B = R0 [a]×²
    Vector3<T> slide_direction = Vector3<T>::Zero();   ///< d = R0 a
    bool axis_is_z = false;                            ///< a = (0, 0, 1) exactly: cheaper axes
  };

  explicit Model(Bodies bodies) : bodies_(std::move(bodies)) {
    if (bodies_.empty())
      throw std::invalid_argument("dynamics::Model: a chain needs at least one body");
    if constexpr (N == Eigen::Dynamic) cache_.resize(bodies_.size());
    for (std::size_t i = 0; i < bodies_.size(); ++i) prepare_body(i);
  }

  int dof() const { return static_cast<int>(bodies_.size()); }
  const Bodies& bodies() const { return bodies_; }
  const Body<T>& body(int i) const { return bodies_.at(static_cast<std::size_t>(i)); }
  const JointCache& joint_cache(int i) const { return cache_[static_cast<std::size_t>(i)]; }

  /// Replace body i's inertia (e.g. to add a payload); validated like in the constructor.
  void set_inertia(int i, const SpatialInertia<T>& inertia) {
    check_index(i, "set_inertia");
    inertia.validate(body_name(static_cast<std::size_t>(i)));
    bodies_[static_cast<std::size_t>(i)].inertia = inertia;
  }

  /// world_T_base. Only the rotation enters fixed-base dynamics (it turns world gravity into
  /// base axes); the translation enters the potential energy and world-aligned wrenches' lever
  /// arms are taken at the tool, so it does not matter there.
  /// `rotation` must be 3×3 and `translation` 3×1: fixed sizes that differ do not compile,
  /// run-time sizes that differ throw std::invalid_argument before anything is read (as every
  /// setter of a pose or vector here).
  template <class DerivedR, class DerivedP>
  void set_base(const Eigen::MatrixBase<DerivedR>& rotation,
                const Eigen::MatrixBase<DerivedP>& translation) {
    assign_pose(rotation, translation, "dynamics::Model::set_base", base_rotation_,
                base_translation_);
  }
  const Matrix3<T>& base_rotation() const { return base_rotation_; }
  const Vector3<T>& base_translation() const { return base_translation_; }

  /// Tool (end-effector) frame on the last body: last_T_tool. External wrenches act here.
  template <class DerivedR, class DerivedP>
  void set_tool(const Eigen::MatrixBase<DerivedR>& rotation,
                const Eigen::MatrixBase<DerivedP>& translation) {
    assign_pose(rotation, translation, "dynamics::Model::set_tool", tool_rotation_,
                tool_translation_);
  }
  const Matrix3<T>& tool_rotation() const { return tool_rotation_; }
  const Vector3<T>& tool_translation() const { return tool_translation_; }

  /// Gravitational acceleration in WORLD axes [m/s²]; default (0, 0, −9.81).
  template <class Derived>
  void set_gravity(const Eigen::MatrixBase<Derived>& gravity_world) {
    const Vector3<T> g = checked<3, 1>(gravity_world, "dynamics::Model::set_gravity");
    check_finite(g, "dynamics::Model::set_gravity");
    gravity_world_ = g;
  }
  const Vector3<T>& gravity() const { return gravity_world_; }
  /// Gravity in base axes: base_Rᵀ_world · g. This is the only place the base pose enters the
  /// rigid-body terms of a fixed-base chain.
  Vector3<T> gravity_in_base() const { return base_rotation_.transpose() * gravity_world_; }

  /// Same model in another scalar type (float, ceres::Jet, ...).
  template <class U>
  Model<U, N> cast() const {
    typename Model<U, N>::Bodies out{};
    if constexpr (N == Eigen::Dynamic) out.resize(bodies_.size());
    for (std::size_t i = 0; i < bodies_.size(); ++i) out[i] = bodies_[i].template cast<U>();
    Model<U, N> m(std::move(out));
    m.set_base(base_rotation_.template cast<U>(), base_translation_.template cast<U>());
    m.set_tool(tool_rotation_.template cast<U>(), tool_translation_.template cast<U>());
    m.set_gravity(gravity_world_.template cast<U>());
    return m;
  }

 private:
  static std::string body_name(std::size_t i) {
    return "dynamics::Model: body " + std::to_string(i);
  }

  void check_index(int i, const char* what) const {
    if (i < 0 || i >= dof())
      throw std::out_of_range(std::string("dynamics::Model::") + what + ": body index " +
                              std::to_string(i) + " out of range");
  }

  // The size check comes before the conversion to a fixed-size matrix: converting a shorter
  // run-time vector would read past its end in a Release build (conventions §4).
  template <int kRows, int kCols, class Derived>
  static Eigen::Matrix<T, kRows, kCols> checked(const Eigen::MatrixBase<Derived>& x,
                                                const std::string& what) {
    static_assert(
        std::is_same_v<typename Derived::Scalar, T>,
        "dynamics::Model: the argument's scalar type differs from the model's (cast one)");
    static_assert(
        Derived::RowsAtCompileTime == Eigen::Dynamic || Derived::RowsAtCompileTime == kRows,
        "dynamics::Model: a rotation is 3x3, a translation or gravity 3x1");
    static_assert(
        Derived::ColsAtCompileTime == Eigen::Dynamic || Derived::ColsAtCompileTime == kCols,
        "dynamics::Model: a rotation is 3x3, a translation or gravity 3x1");
    if (x.rows() != kRows || x.cols() != kCols)
      throw std::invalid_argument(what + " is " + std::to_string(x.rows()) + "x" +
                                  std::to_string(x.cols()) + ", expected " + std::to_string(kRows) +
                                  "x" + std::to_string(kCols));
    return x;
  }

  /// Checks a pose (sizes, then a finite rotation matrix and translation) before storing it.
  template <class DerivedR, class DerivedP>
  static void assign_pose(const Eigen::MatrixBase<DerivedR>& rotation,
                          const Eigen::MatrixBase<DerivedP>& translation,
                          const std::string& what,
                          Matrix3<T>& rotation_out,
                          Vector3<T>& translation_out) {
    const Matrix3<T> R = checked<3, 3>(rotation, what + ": rotation");
    const Vector3<T> p = checked<3, 1>(translation, what + ": translation");
    check_rotation(R, what + ": rotation");
    check_finite(p, what + ": translation");
    rotation_out = R;
    translation_out = p;
  }

  template <class Derived>
  static void check_finite(const Eigen::MatrixBase<Derived>& x, const std::string& what) {
    using std::isfinite;
    for (Eigen::Index r = 0; r < x.rows(); ++r)
      for (Eigen::Index c = 0; c < x.cols(); ++c)
        if (!isfinite(x(r, c))) throw std::invalid_argument(what + " is not finite");
  }

  static void check_rotation(const Matrix3<T>& R, const std::string& what) {
    using std::abs;
    check_finite(R, what);
    const Matrix3<T> E = R.transpose() * R - Matrix3<T>::Identity();
    T worst(0);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        if (abs(E(r, c)) > worst) worst = abs(E(r, c));
    // float inertial data is typed with ~7 digits; 1e-5 still rejects anything that is not a
    // rotation while accepting a rounded one.
    if (worst > T(1e-5) || R.determinant() < T(0))
      throw std::invalid_argument(what + " is not a rotation matrix (RᵀR ≠ 1 or det < 0)");
  }

  void prepare_body(std::size_t i) {
    using std::sqrt;
    Body<T>& b = bodies_[i];
    const std::string name = body_name(i);
    if (b.type != JointType::revolute && b.type != JointType::prismatic)
      throw std::invalid_argument(name + ": joint type must be revolute or prismatic, not " +
                                  std::string(to_string(b.type)));
    check_finite(b.axis, name + ": joint axis");
    const T norm = sqrt(b.axis.squaredNorm());
    if (!(norm > T(1e-9))) throw std::invalid_argument(name + ": joint axis has zero length");
    b.axis /= norm;
    check_rotation(b.origin_rotation, name + ": joint origin rotation");
    check_finite(b.origin_translation, name + ": joint origin translation");
    b.inertia.validate(name + " inertia");
    const Matrix3<T> S = detail::skew(b.axis);
    cache_[i].rotation_sin = b.origin_rotation * S;
    cache_[i].rotation_versine = cache_[i].rotation_sin * S;
    cache_[i].slide_direction = b.origin_rotation * b.axis;
    cache_[i].axis_is_z = b.axis[0] == T(0) && b.axis[1] == T(0) && b.axis[2] == T(1);
  }

  Bodies bodies_;
  PerBody<JointCache, N> cache_{};
  Matrix3<T> base_rotation_ = Matrix3<T>::Identity();
  Vector3<T> base_translation_ = Vector3<T>::Zero();
  Matrix3<T> tool_rotation_ = Matrix3<T>::Identity();
  Vector3<T> tool_translation_ = Vector3<T>::Zero();
  Vector3<T> gravity_world_ = Vector3<T>(T(0), T(0), T(-9.81));
};

}  // namespace conga::dynamics
