#pragma once
/// A serial kinematic chain: forward kinematics M(q) (paper eq. 4), the analytic Jacobian ∂M/∂q
/// (eq. 5) and the geometric (twist) Jacobian, for a number of moving joints fixed at compile time
/// (N > 0: fixed-size Eigen and std::array storage, no heap use in evaluation) or at run time
/// (N = Eigen::Dynamic), from one implementation.
///
///     M(q) = base · Π_i M_i(q_i) · tool,      M_i(q_i) = origin_i · exp(q_i B_i)       (eq. 4)
///
/// Fixed joints are folded into the next moving joint's origin (or into the tool) when the chain
/// is built; the links they carry stay reachable as named `FixedFrame`s, and their inertials are
/// merged into the moving link they are welded to.
///
/// Derivatives (docs/math/kinematics.md): with the prefix P_i = base · M_1 ⋯ M_i,
///     ∂M/∂q_i = P_i B_i P̃_i · M = S_i M,
/// where S_i = P_i B_i P̃_i is joint i's screw (a bivector {e23, e31, e12, e1∞, e2∞, e3∞}) in world
/// coordinates. One pass over the joints yields every S_i, so the whole 8×N Jacobian costs O(N)
/// motor products. S_i also gives the geometric Jacobian: S = −½ (ω·(e23, e31, e12) + v₀·(e1∞,
/// e2∞, e3∞)) with ω the angular velocity and v₀ the velocity of the point at the world origin.
///
/// Bad input: a q of the wrong size throws std::invalid_argument (a compile error where both
/// sizes are known at compile time). Non-finite q is NOT checked on the evaluation path: NaN or
/// ±∞ joint values propagate as NaN into every coefficient they influence, and nothing crashes;
/// call `validate(q)` first to get an exception naming the joint instead.
#include <array>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "conga/algebra/motor.hpp"
#include "conga/algebra/operations.hpp"
#include "conga/algebra/products.hpp"
#include "conga/algebra/types.hpp"
#include "conga/common/detail/scalar.hpp"
#include "conga/kinematics/detail/inline.hpp"
#include "conga/kinematics/detail/sparse_motor.hpp"
#include "conga/kinematics/jacobian_frame.hpp"
#include "conga/kinematics/joint.hpp"
#include "conga/kinematics/link_inertial.hpp"
#include "conga/kinematics/motor_parts.hpp"
#include "conga/kinematics/per_joint.hpp"

namespace conga {

/// A frame rigidly attached to a link of the chain (a URDF link reached through fixed joints,
/// e.g. the Panda's flange, hand and TCP).
template <class T>
struct FixedFrame {
  std::string name;
  /// The link that carries it: −1 for the base link, i ∈ [0, dof) for moving link i (the frame of
  /// joint i).
  int body = -1;
  /// Pose of the frame in the carrying link's frame.
  Motor<T> offset = identity_motor<T>();

  template <class U>
  [[nodiscard]] FixedFrame<U> cast() const {
    Motor<U> o;
    for (int k = 0; k < 8; ++k) o[k] = U(offset[k]);
    return FixedFrame<U>{name, body, o};
  }
};

/// Everything a chain is built from. `joints` run from the base link to the tip and may contain
/// fixed joints anywhere; `frames` are extra rigidly attached frames (body indices count moving
/// joints only, as in FixedFrame).
template <class T>
struct ChainDefinition {
  std::string name;                     ///< robot name, used in error messages
  std::string base_link = "base";       ///< name of the base link frame
  Motor<T> base = identity_motor<T>();  ///< world → base link
  std::vector<Joint<T>> joints;         ///< base link → … → last link
  Motor<T> tool = identity_motor<T>();  ///< last link → end effector (after folded fixed joints)
  std::string tool_name = "end_effector";  ///< name of the end-effector frame
  std::vector<FixedFrame<T>> frames;       ///< extra named frames
  LinkInertial<T> base_inertial;           ///< of the base link (never moves; data only)
};

/// What `Chain::evaluate` computes besides the end-effector motor.
struct KinematicsRequest {
  bool link_motors = true;          ///< world motor of every moving link
  bool motor_jacobian = true;       ///< J_m_q (8×N analytic Jacobian) and the joint screws
  bool geometric_jacobian = false;  ///< J_twist_q (6×N) in `frame` (implies the joint screws)
  JacobianFrame frame = JacobianFrame::world_aligned;
};

/// Results of one evaluation pass, reused across calls (sized once; no allocation afterwards).
template <class T, int N = Eigen::Dynamic>
struct Kinematics {
  Motor<T> end_effector = identity_motor<T>();  ///< M(q), world ← end effector
  PerJoint<Motor<T>, N> link_motors{};          ///< world ← moving link i (joint i's frame)
  /// Column i: joint i's world screw S_i = ∂M/∂q_i · M̃, coefficients {e23, e31, e12, e1∞, e2∞,
  /// e3∞}.
  Eigen::Matrix<T, 6, N> joint_screws;
  Eigen::Matrix<T, 8, N> J_m_q;      ///< ∂M/∂q, rows in motor coefficient order
  Eigen::Matrix<T, 6, N> J_twist_q;  ///< geometric Jacobian, rows [linear; angular], in `frame`
  JacobianFrame frame = JacobianFrame::world_aligned;
};

template <class T, int N = Eigen::Dynamic>
class Chain {
  static_assert(N == Eigen::Dynamic || N > 0, "a chain has at least one moving joint");

 public:
  using Scalar = T;
  static constexpr int joints_at_compile_time = N;
  using Configuration = Eigen::Matrix<T, N, 1>;
  using MotorJacobian = Eigen::Matrix<T, 8, N>;
  using GeometricJacobian = Eigen::Matrix<T, 6, N>;
  /// What the block overloads write through: an 8×N (6×N) view with any outer stride.
  using MotorJacobianRef = Eigen::Ref<MotorJacobian>;
  using GeometricJacobianRef = Eigen::Ref<GeometricJacobian>;
  using Workspace = Kinematics<T, N>;
  using Joints = PerJoint<Joint<T>, N>;
  using Motors = PerJoint<Motor<T>, N>;

  /// Builds the chain, folding fixed joints. Throws std::invalid_argument naming the chain and
  /// the joint when: the number of moving joints is not N (or is 0), an axis is zero or not
  /// finite, an origin/base/tool is not a finite unit motor, limits are NaN or lower > upper, or
  /// an inertial is not finite or has negative mass. Axes are normalised; a frame's body index
  /// must lie in [−1, dof).
  explicit Chain(ChainDefinition<T> definition);

  // ---- description -----------------------------------------------------------------------
  [[nodiscard]] int dof() const noexcept { return static_cast<int>(joints_.size()); }
  [[nodiscard]] const std::string& name() const noexcept { return name_; }
  [[nodiscard]] const std::string& base_link() const noexcept { return base_link_; }
  [[nodiscard]] const std::string& tool_name() const noexcept { return tool_name_; }
  /// The moving joints, fixed joints folded in (origins are relative to the previous moving link).
  [[nodiscard]] const Joints& joints() const noexcept { return joints_; }
  [[nodiscard]] const Joint<T>& joint(int i) const {
    return joints_.at(static_cast<std::size_t>(i));
  }
  [[nodiscard]] std::vector<std::string> joint_names() const;
  /// Names of the moving links (joint i moves link i).
  [[nodiscard]] std::vector<std::string> link_names() const;
  /// Frames carried rigidly by the base or a moving link, in definition order.
  [[nodiscard]] const std::vector<FixedFrame<T>>& frames() const noexcept { return frames_; }
  /// Index into frames() of the frame called `name`, or −1.
  [[nodiscard]] int frame_index(std::string_view name) const noexcept;
  [[nodiscard]] const LinkInertial<T>& base_inertial() const noexcept { return base_inertial_; }

  [[nodiscard]] const Motor<T>& base() const noexcept { return base_; }
  [[nodiscard]] const Motor<T>& tool() const noexcept { return tool_; }
  /// Replaces the base (world ← base link) or tool (last link ← end effector) motor; validated as
  /// in the constructor.
  void set_base(const Motor<T>& base);
  void set_tool(const Motor<T>& tool, std::string tool_name = {});
  /// Replaces the inertial of moving link i (e.g. to add a payload).
  void set_inertial(int i, const LinkInertial<T>& inertial);

  // ---- limits ----------------------------------------------------------------------------
  [[nodiscard]] Configuration lower_limits() const;
  [[nodiscard]] Configuration upper_limits() const;
  [[nodiscard]] Configuration velocity_limits() const;
  [[nodiscard]] Configuration acceleration_limits() const;
  [[nodiscard]] Configuration effort_limits() const;
  [[nodiscard]] Configuration jerk_limits() const;
  [[nodiscard]] Configuration effort_rate_limits() const;
  /// q with every joint moved into its position limits (NaN stays NaN).
  template <class Derived>
  [[nodiscard]] Configuration clamp(const Eigen::MatrixBase<Derived>& q) const;
  /// True when every joint is within its position limits ± tolerance (false for NaN).
  template <class Derived>
  [[nodiscard]] bool within(const Eigen::MatrixBase<Derived>& q, double tolerance = 0.0) const;
  /// Throws std::invalid_argument when q has the wrong size or a non-finite entry (naming the
  /// joint). Evaluation never calls this itself.
  template <class Derived>
  void validate(const Eigen::MatrixBase<Derived>& q) const;

  // ---- forward kinematics ----------------------------------------------------------------
  /// M(q) = base · Π M_i(q_i) · tool (eq. 4) and, when J_m_q is given, ∂M/∂q (eq. 5) as an 8×N
  /// matrix (rows {1, e23, e31, e12, e1∞, e2∞, e3∞, e123∞}, column i = ∂/∂q_i).
  template <class Derived>
  [[nodiscard]] Motor<T> end_effector(const Eigen::MatrixBase<Derived>& q,
                                      MotorJacobian* J_m_q = nullptr) const;
  /// M(q) and its geometric Jacobian 6×N (rows [linear; angular]) in `frame`.
  template <class Derived>
  [[nodiscard]] Motor<T> end_effector(const Eigen::MatrixBase<Derived>& q,
                                      GeometricJacobian* J_twist_q,
                                      JacobianFrame frame) const;
  /// The same two, writing the Jacobian straight into J_m_q / J_twist_q: an Eigen matrix or a
  /// block of a larger one with unit inner stride, e.g. `J.leftCols<7>()` of the 8×14 Jacobian
  /// of two arms (no copy; conventions §3). It must be 8×dof() (6×dof()): compile-time sizes
  /// that differ do not compile, run-time sizes that differ throw std::invalid_argument before
  /// anything is written. Bit for bit the pointer forms.
  template <class Derived, class DerivedJ>
  [[nodiscard]] Motor<T> end_effector(const Eigen::MatrixBase<Derived>& q,
                                      const Eigen::MatrixBase<DerivedJ>& J_m_q) const;
  template <class Derived, class DerivedJ>
  [[nodiscard]] Motor<T> end_effector(const Eigen::MatrixBase<Derived>& q,
                                      const Eigen::MatrixBase<DerivedJ>& J_twist_q,
                                      JacobianFrame frame) const;
  /// ∂M/∂q alone.
  template <class Derived>
  [[nodiscard]] MotorJacobian motor_jacobian(const Eigen::MatrixBase<Derived>& q) const;
  /// The geometric Jacobian of the end effector alone.
  template <class Derived>
  [[nodiscard]] GeometricJacobian geometric_jacobian(
      const Eigen::MatrixBase<Derived>& q,
      JacobianFrame frame = JacobianFrame::world_aligned) const;

  /// World motor of every moving link (link i = frame of joint i).
  template <class Derived>
  [[nodiscard]] Motors link_motors(const Eigen::MatrixBase<Derived>& q) const;
  /// World motor of a named frame: the base link, a moving link, a fixed frame, or the tool.
  /// Throws std::invalid_argument for an unknown name.
  template <class Derived>
  [[nodiscard]] Motor<T> frame_motor(const Eigen::MatrixBase<Derived>& q,
                                     std::string_view frame) const;
  /// World motor of any named frame (as above) and, when J_twist_q is given, its geometric
  /// Jacobian 6×N (rows [linear; angular], in `frame`): the velocity of that frame's origin and
  /// its angular velocity. Columns of joints that do not move the frame (after its link) are 0.
  template <class Derived>
  [[nodiscard]] Motor<T> frame_motor(
      const Eigen::MatrixBase<Derived>& q,
      std::string_view frame,
      GeometricJacobian* J_twist_q,
      JacobianFrame jacobian_frame = JacobianFrame::world_aligned) const;
  /// The same, writing the geometric Jacobian into a matrix or a block of one (see end_effector).
  template <class Derived, class DerivedJ>
  [[nodiscard]] Motor<T> frame_motor(
      const Eigen::MatrixBase<Derived>& q,
      std::string_view frame,
      const Eigen::MatrixBase<DerivedJ>& J_twist_q,
      JacobianFrame jacobian_frame = JacobianFrame::world_aligned) const;
  /// World motor of frames()[index] from already computed link motors (see evaluate()).
  [[nodiscard]] Motor<T> frame_motor(const Motors& link_motors, int index) const;

  /// Everything in one pass: the end-effector motor, and as requested the link motors, the joint
  /// screws, ∂M/∂q and the geometric Jacobian. `out` is resized on first use for a dynamic chain
  /// and then reused without allocation.
  template <class Derived>
  void evaluate(const Eigen::MatrixBase<Derived>& q,
                Workspace& out,
                const KinematicsRequest& what = {}) const;

  /// The same chain with another scalar type (double → float, ceres::Jet…) and/or storage size
  /// (e.g. a fixed Chain<double, 7> ↔ Chain<double, Eigen::Dynamic>; M must equal dof() or be
  /// Dynamic).
  template <class U, int M = N>
  [[nodiscard]] Chain<U, M> cast() const;

  /// The definition this chain was built from, with fixed joints already folded.
  [[nodiscard]] ChainDefinition<T> definition() const;

 private:
  template <class U, int M>
  friend class Chain;

  /// Moving joint i, in its canonical frame: the joint frame rotated by `alignment` so that the
  /// joint axis is the local z axis. Then exp(q B_i) = A_i exp(q B_z) Ã_i and the chain product
  /// becomes K_0 Z(q_0) K_1 Z(q_1) ⋯ Z(q_{N−1}) K_N with constant motors K (`stage`) and the
  /// two-coefficient versors Z (a z rotor {cos, e12} or a z translator {1, e3∞}), which is what
  /// makes a joint step cheap.
  struct Stage {
    /// K_i = Ã_{i−1} · origin_i · A_i (K_0 without the base), as typed sparse factors.
    detail::SparseMotor<T> stage;
    Rotor<T> alignment{{T(1), T(0), T(0), T(0)}};  ///< A_i
    bool aligned = true;                           ///< A_i is the identity (axis = +z)
    bool revolute = true;
  };

  template <class Derived>
  void check_size(const Eigen::MatrixBase<Derived>& q) const;
  /// Checks a Jacobian block's size (Rows × dof()) and returns a view of it to write through.
  template <int Rows, class DerivedJ>
  Eigen::Ref<Eigen::Matrix<T, Rows, N>> jacobian_block(const Eigen::MatrixBase<DerivedJ>& J) const;
  /// The bodies of the Jacobian calls, for a plain matrix (sized) or a Ref (checked) alike.
  template <class Derived, class Out>
  Motor<T> end_effector_motor_jacobian(const Eigen::MatrixBase<Derived>& q, Out& J_m_q) const;
  template <class Derived, class Out>
  Motor<T> end_effector_geometric_jacobian(const Eigen::MatrixBase<Derived>& q,
                                           Out& J_twist_q,
                                           JacobianFrame frame) const;
  template <class Derived, class Out>
  Motor<T> frame_geometric_jacobian(const Eigen::MatrixBase<Derived>& q,
                                    std::string_view frame,
                                    Out& J_twist_q,
                                    JacobianFrame jacobian_frame) const;
  void rebuild_stages();
  void validate_motor(const Motor<T>& M, const std::string& what) const;
  [[noreturn]] void fail(const std::string& message) const;

  /// P · K_i · Z(q_i) (for i = 0: base · K_0 · Z(q_0)), given sin and cos of q_i/2. Forced inline:
  /// called once per joint in the hot loop, and an out-of-line call returns the motor through
  /// memory.
  CONGA_KINEMATICS_ALWAYS_INLINE Motor<T> joint_step(
      const Motor<T>& P, int i, const T& qi, const T& sin_half, const T& cos_half) const;
  /// The forward pass: returns M(q); fills link motors and/or the joints' unit twists (6×N
  /// column-major, detail::joint_twist) when the pointers are non-null.
  template <class Derived>
  Motor<T> forward(const Eigen::MatrixBase<Derived>& q, Motor<T>* links, T* twists) const;
  template <class Twists, class Out>
  static void motor_jacobian_from_twists(const Twists& twists, const Motor<T>& M, Out& J);
  template <class Twists, class Out>
  static void geometric_jacobian_from_twists(const Twists& twists,
                                             const Motor<T>& M,
                                             JacobianFrame frame,
                                             Out& J);

  std::string name_;
  std::string base_link_;
  std::string tool_name_;
  Joints joints_{};
  PerJoint<Stage, N> stages_{};
  Motor<T> base_ = identity_motor<T>();
  Motor<T> tool_ = identity_motor<T>();
  Motor<T> first_stage_ = identity_motor<T>();  ///< base · K_0
  detail::SparseMotor<T> last_stage_;           ///< K_N = Ã_{N−1} · tool
  std::vector<FixedFrame<T>> frames_;
  LinkInertial<T> base_inertial_;
};

}  // namespace conga

#include "conga/kinematics/detail/chain_impl.hpp"

// The evaluations of a double chain of 6, 7 or a run-time number of joints at its own
// Configuration type are compiled once, in conga::precompiled (src/precompiled/chain.cpp): a
// translation unit that links it (CONGA_PRECOMPILED) does not compile forward kinematics and the
// Jacobians again. Member by member, not `extern template class`: that would also make the
// chain's construction and every other member external, which cost each including unit about
// 1 s of g++ (the class's Eigen members are instantiated) and left a non-template member
// undefined under g++ 12 (docs/benchmarks.md, compile time). Other argument types (blocks, maps)
// and scalars instantiate from the definitions above. `link_motors` is left out: g++ 12 emits
// its explicit instantiation as a local symbol (at -O0 not at all), so a declaration here would
// leave it undefined (the same happened to `frame_motor(links, index)`); both take or return
// `Motors`.
#define CONGA_CHAIN_EVALUATION_INSTANTIATION(PREFIX, N)                                            \
  PREFIX Motor<double> Chain<double, N>::end_effector(                                             \
      const Eigen::MatrixBase<Chain<double, N>::Configuration>&, Chain<double, N>::MotorJacobian*) \
      const;                                                                                       \
  PREFIX Motor<double> Chain<double, N>::end_effector(                                             \
      const Eigen::MatrixBase<Chain<double, N>::Configuration>&,                                   \
      Chain<double, N>::GeometricJacobian*, JacobianFrame) const;                                  \
  PREFIX Chain<double, N>::MotorJacobian Chain<double, N>::motor_jacobian(                         \
      const Eigen::MatrixBase<Chain<double, N>::Configuration>&) const;                            \
  PREFIX Chain<double, N>::GeometricJacobian Chain<double, N>::geometric_jacobian(                 \
      const Eigen::MatrixBase<Chain<double, N>::Configuration>&, JacobianFrame) const;             \
  PREFIX void Chain<double, N>::evaluate(                                                          \
      const Eigen::MatrixBase<Chain<double, N>::Configuration>&, Chain<double, N>::Workspace&,     \
      const KinematicsRequest&) const;

#if defined(CONGA_PRECOMPILED)
namespace conga {
CONGA_CHAIN_EVALUATION_INSTANTIATION(extern template, 7)
CONGA_CHAIN_EVALUATION_INSTANTIATION(extern template, 6)
CONGA_CHAIN_EVALUATION_INSTANTIATION(extern template, Eigen::Dynamic)
}  // namespace conga
#endif
