#pragma once
/// Implementation of conga::Chain (included by conga/kinematics/chain.hpp only).
#include <cmath>
#include <limits>

#include "conga/common/detail/sincos.hpp"

namespace conga {

namespace detail {

/// Resizes a per-joint container when it is a std::vector; checks nothing for std::array.
template <class X, std::size_t K>
void resize(std::array<X, K>&, std::size_t) {}
template <class X>
void resize(std::vector<X>& v, std::size_t n) {
  v.resize(n);
}

/// Rotor A taking the local z axis to the unit vector n (A e3 Ã = n).
template <class T>
Rotor<T> alignment_rotor(const Eigen::Matrix<T, 3, 1>& n) {
  using std::sqrt;
  // Quaternion (1 + z·n, z × n), normalised; z × n = (−n_y, n_x, 0).
  const T w = T(1) + n[2];
  if (!(value_of(w) > 1e-9)) return rotor_from_quaternion(T(0), T(1), T(0), T(0));  // π about x
  const T inv = T(1) / sqrt(w * w + n[0] * n[0] + n[1] * n[1]);
  return rotor_from_quaternion(w * inv, -n[1] * inv, n[0] * inv, T(0));
}

}  // namespace detail

// ---- construction --------------------------------------------------------------------------

template <class T, int N>
[[noreturn]] void Chain<T, N>::fail(const std::string& message) const {
  throw std::invalid_argument("conga::Chain '" + name_ + "': " + message);
}

template <class T, int N>
void Chain<T, N>::validate_motor(const Motor<T>& M, const std::string& what) const {
  using detail::value_of;
  for (int k = 0; k < 8; ++k)
    if (!std::isfinite(value_of(M[k]))) fail(what + " has a non-finite coefficient");
  const double a = value_of(M[0]), b = value_of(M[1]), c = value_of(M[2]), d = value_of(M[3]);
  const double norm2 = a * a + b * b + c * c + d * d;
  const double dual =
      a * value_of(M[7]) - b * value_of(M[4]) - c * value_of(M[5]) - d * value_of(M[6]);
  // Loose enough for float data, tight enough to catch a non-motor.
  const double tol = std::is_same_v<T, float> ? 1e-5 : 1e-9;
  if (std::abs(norm2 - 1.0) > tol ||
      std::abs(dual) > tol * (1.0 + std::abs(value_of(M[4])) + std::abs(value_of(M[5])) +
                              std::abs(value_of(M[6]))))
    fail(what + " is not a unit motor (M M~ != 1)");
}

template <class T, int N>
Chain<T, N>::Chain(ChainDefinition<T> def)
    : name_(std::move(def.name)),
      base_link_(std::move(def.base_link)),
      tool_name_(std::move(def.tool_name)),
      base_(def.base),
      tool_(def.tool),
      base_inertial_(def.base_inertial) {
  using detail::value_of;
  validate_motor(base_, "the base motor");
  validate_motor(tool_, "the tool motor");

  int moving = 0;
  for (const auto& j : def.joints)
    if (j.type != JointType::fixed) ++moving;
  if (moving == 0) fail("a chain needs at least one moving joint");
  if constexpr (N != Eigen::Dynamic) {
    if (moving != N)
      fail("has " + std::to_string(moving) + " moving joints, the chain type expects " +
           std::to_string(N));
  }
  detail::resize(joints_, static_cast<std::size_t>(moving));
  detail::resize(stages_, static_cast<std::size_t>(moving));

  // Fold: `pending` accumulates fixed origins since the last moving joint.
  Motor<T> pending = identity_motor<T>();
  int body = -1;
  std::vector<FixedFrame<T>> folded_frames;
  const auto inertial_ok = [](const LinkInertial<T>& I) {
    bool ok = std::isfinite(value_of(I.mass)) && value_of(I.mass) >= 0.0;
    for (int r = 0; r < 3; ++r) {
      ok = ok && std::isfinite(value_of(I.com[r]));
      for (int c = 0; c < 3; ++c) ok = ok && std::isfinite(value_of(I.inertia(r, c)));
    }
    return ok;
  };
  for (auto& j : def.joints) {
    const std::string label = "joint '" + j.name + "'";
    validate_motor(j.origin, "the origin of " + label);
    if (!inertial_ok(j.inertial)) fail(label + ": inertial is not finite or has negative mass");
    if (j.type == JointType::fixed) {
      pending = eval(pending * j.origin);
      folded_frames.push_back(FixedFrame<T>{j.link.empty() ? j.name : j.link, body, pending});
      if (value_of(j.inertial.mass) > 0.0) {
        LinkInertial<T>& target =
            body < 0 ? base_inertial_ : joints_[static_cast<std::size_t>(body)].inertial;
        target = combine(target, j.inertial, detail::rotation_of(pending),
                         detail::translation_of(pending));
      }
      continue;
    }
    const double ax = value_of(j.axis[0]), ay = value_of(j.axis[1]), az = value_of(j.axis[2]);
    const double length = std::sqrt(ax * ax + ay * ay + az * az);
    if (!std::isfinite(length) || !(length > 1e-12))
      fail(label + ": the axis is zero or not finite");
    const double lo = value_of(j.limits.lower), hi = value_of(j.limits.upper);
    if (std::isnan(lo) || std::isnan(hi) || lo > hi)
      fail(label + ": position limits are NaN or lower > upper");
    if (std::isnan(value_of(j.limits.velocity)) || std::isnan(value_of(j.limits.acceleration)) ||
        std::isnan(value_of(j.limits.effort)) || std::isnan(value_of(j.limits.jerk)) ||
        std::isnan(value_of(j.limits.effort_rate)) || value_of(j.limits.velocity) < 0.0 ||
        value_of(j.limits.acceleration) < 0.0 || value_of(j.limits.effort) < 0.0 ||
        value_of(j.limits.jerk) < 0.0 || value_of(j.limits.effort_rate) < 0.0)
      fail(label + ": velocity, acceleration, jerk, effort and effort-rate limits must be >= 0");
    ++body;
    Joint<T>& out = joints_[static_cast<std::size_t>(body)];
    out = std::move(j);
    if (out.link.empty()) out.link = out.name;
    // Renormalise only what is not already unit, so that a chain rebuilt from its own
    // definition (cast, definition()) is bit-identical.
    if (std::abs(length - 1.0) > 4 * std::numeric_limits<double>::epsilon())
      out.axis = out.axis / T(length);
    out.origin = eval(pending * out.origin);
    pending = identity_motor<T>();
  }
  tool_ = eval(pending * tool_);
  frames_ = std::move(folded_frames);
  for (auto& f : def.frames) {
    if (f.body < -1 || f.body >= moving)
      fail("frame '" + f.name + "' refers to body " + std::to_string(f.body) + ", not in [-1, " +
           std::to_string(moving) + ")");
    validate_motor(f.offset, "the offset of frame '" + f.name + "'");
    frames_.push_back(std::move(f));
  }
  rebuild_stages();
}

template <class T, int N>
void Chain<T, N>::rebuild_stages() {
  const std::size_t n = joints_.size();
  Rotor<T> previous_inverse{{T(1), T(0), T(0), T(0)}};
  for (std::size_t i = 0; i < n; ++i) {
    const Joint<T>& j = joints_[i];
    Stage& s = stages_[i];
    s.revolute = j.type == JointType::revolute;
    s.aligned = j.axis[0] == T(0) && j.axis[1] == T(0) && j.axis[2] == T(1);
    s.alignment = s.aligned ? Rotor<T>{{T(1), T(0), T(0), T(0)}} : detail::alignment_rotor(j.axis);
    s.stage = detail::split(eval(detail::motor_from(previous_inverse) * j.origin * s.alignment));
    previous_inverse = eval(reverse(s.alignment));
  }
  first_stage_ = eval(base_ * stages_[0].stage.motor);
  last_stage_ = detail::split(eval(detail::motor_from(previous_inverse) * tool_));
}

template <class T, int N>
void Chain<T, N>::set_base(const Motor<T>& base) {
  validate_motor(base, "the base motor");
  base_ = base;
  first_stage_ = eval(base_ * stages_[0].stage.motor);
}

template <class T, int N>
void Chain<T, N>::set_tool(const Motor<T>& tool, std::string tool_name) {
  validate_motor(tool, "the tool motor");
  tool_ = tool;
  if (!tool_name.empty()) tool_name_ = std::move(tool_name);
  rebuild_stages();
}

template <class T, int N>
void Chain<T, N>::set_inertial(int i, const LinkInertial<T>& inertial) {
  if (i < 0 || i >= dof()) fail("set_inertial: no moving link " + std::to_string(i));
  joints_[static_cast<std::size_t>(i)].inertial = inertial;
}

// ---- description ---------------------------------------------------------------------------

template <class T, int N>
std::vector<std::string> Chain<T, N>::joint_names() const {
  std::vector<std::string> out;
  for (const auto& j : joints_) out.push_back(j.name);
  return out;
}

template <class T, int N>
std::vector<std::string> Chain<T, N>::link_names() const {
  std::vector<std::string> out;
  for (const auto& j : joints_) out.push_back(j.link);
  return out;
}

template <class T, int N>
int Chain<T, N>::frame_index(std::string_view name) const noexcept {
  for (std::size_t i = 0; i < frames_.size(); ++i)
    if (frames_[i].name == name) return static_cast<int>(i);
  return -1;
}

template <class T, int N>
ChainDefinition<T> Chain<T, N>::definition() const {
  ChainDefinition<T> def;
  def.name = name_;
  def.base_link = base_link_;
  def.base = base_;
  def.joints.assign(joints_.begin(), joints_.end());
  def.tool = tool_;
  def.tool_name = tool_name_;
  def.frames = frames_;
  def.base_inertial = base_inertial_;
  return def;
}

template <class T, int N>
template <class U, int M>
Chain<U, M> Chain<T, N>::cast() const {
  ChainDefinition<U> def;
  def.name = name_;
  def.base_link = base_link_;
  for (int k = 0; k < 8; ++k) {
    def.base[k] = U(base_[k]);
    def.tool[k] = U(tool_[k]);
  }
  for (const auto& j : joints_) def.joints.push_back(j.template cast<U>());
  def.tool_name = tool_name_;
  for (const auto& f : frames_) def.frames.push_back(f.template cast<U>());
  def.base_inertial = base_inertial_.template cast<U>();
  return Chain<U, M>(std::move(def));
}

// ---- limits --------------------------------------------------------------------------------

#define CONGA_CHAIN_LIMIT_VECTOR(function, member)                                               \
  template <class T, int N>                                                                      \
  typename Chain<T, N>::Configuration Chain<T, N>::function() const {                            \
    Configuration out(dof());                                                                    \
    for (int i = 0; i < dof(); ++i) out[i] = joints_[static_cast<std::size_t>(i)].limits.member; \
    return out;                                                                                  \
  }
CONGA_CHAIN_LIMIT_VECTOR(lower_limits, lower)
CONGA_CHAIN_LIMIT_VECTOR(upper_limits, upper)
CONGA_CHAIN_LIMIT_VECTOR(velocity_limits, velocity)
CONGA_CHAIN_LIMIT_VECTOR(acceleration_limits, acceleration)
CONGA_CHAIN_LIMIT_VECTOR(effort_limits, effort)
CONGA_CHAIN_LIMIT_VECTOR(jerk_limits, jerk)
CONGA_CHAIN_LIMIT_VECTOR(effort_rate_limits, effort_rate)
#undef CONGA_CHAIN_LIMIT_VECTOR

template <class T, int N>
template <class Derived>
void Chain<T, N>::check_size(const Eigen::MatrixBase<Derived>& q) const {
  static_assert(std::is_same_v<typename Derived::Scalar, T>,
                "q must have the chain's scalar type (use chain.template cast<U>())");
  static_assert(Derived::ColsAtCompileTime == 1 || Derived::ColsAtCompileTime == Eigen::Dynamic,
                "q must be a column vector");
  constexpr int size = Derived::SizeAtCompileTime;
  if constexpr (N != Eigen::Dynamic && size != Eigen::Dynamic) {
    static_assert(size == N, "q has the wrong number of joints for this chain");
  } else {
    if (q.size() != dof() || q.cols() != 1)
      fail("q has " + std::to_string(q.rows()) + "x" + std::to_string(q.cols()) +
           " entries, the chain has " + std::to_string(dof()) + " joints");
  }
}

template <class T, int N>
template <class Derived>
typename Chain<T, N>::Configuration Chain<T, N>::clamp(const Eigen::MatrixBase<Derived>& q) const {
  check_size(q);
  Configuration out(dof());
  for (int i = 0; i < dof(); ++i) out[i] = joints_[static_cast<std::size_t>(i)].limits.clamp(q(i));
  return out;
}

template <class T, int N>
template <class Derived>
bool Chain<T, N>::within(const Eigen::MatrixBase<Derived>& q, double tolerance) const {
  check_size(q);
  for (int i = 0; i < dof(); ++i)
    if (!joints_[static_cast<std::size_t>(i)].limits.within(q(i), tolerance)) return false;
  return true;
}

template <class T, int N>
template <class Derived>
void Chain<T, N>::validate(const Eigen::MatrixBase<Derived>& q) const {
  check_size(q);
  for (int i = 0; i < dof(); ++i)
    if (!std::isfinite(detail::value_of(q(i))))
      fail("q[" + std::to_string(i) + "] (joint '" + joints_[static_cast<std::size_t>(i)].name +
           "') is not finite");
}

// ---- evaluation ----------------------------------------------------------------------------

namespace detail {

/// The unit twist of a joint about (revolute) or along (prismatic) the local z axis of the frame
/// P, in world coordinates at the world origin, written out: with ω = R e_z and t the origin of P,
///   revolute:  (ω, t × ω)   (t × ω: the velocity of the point at the world origin)
///   prismatic: (0, ω).
/// Its joint screw is S = P B P̃ = −½ (twist) on {e23, e31, e12, e1∞, e2∞, e3∞}; the forward pass
/// stores the twist, not S, because the geometric Jacobian is the twist itself (the −½ and the
/// −2 back cost 12 multiplications per joint), and the motor Jacobian takes the −½ into its
/// 8 × 6 factor. Both factors are powers of two, so every result has the bits it had with S.
template <class T>
CONGA_KINEMATICS_ALWAYS_INLINE void joint_twist(const Motor<T>& P, bool revolute, T* out) {
  // R e_z from the rotor (quaternion w = P0, (x, y, z) = −(P1, P2, P3)).
  const T wx = T(2) * (P[1] * P[3] - P[0] * P[2]);
  const T wy = T(2) * (P[2] * P[3] + P[0] * P[1]);
  const T wz = T(1) - T(2) * (P[1] * P[1] + P[2] * P[2]);
  if (revolute) {
    // The moment t × ω straight from the motor's coefficients: as a dual quaternion r + ε d with
    // d = ½ t r, t × ω = 2 vec(d e_z r*), bilinear in the rotor and dual parts (the cubic form
    // with t and ω written out reduces to it on unit motors). 12 products instead of 18, and
    // two roundings shallower.
    out[0] = wx;
    out[1] = wy;
    out[2] = wz;
    out[3] = T(2) * (P[6] * P[1] - P[0] * P[5] + P[4] * P[3] + P[7] * P[2]);
    out[4] = T(2) * (P[6] * P[2] + P[0] * P[4] - P[7] * P[1] + P[5] * P[3]);
    out[5] = T(2) * (P[6] * P[3] - P[0] * P[7] - P[5] * P[2] - P[4] * P[1]);
  } else {
    out[0] = T(0);
    out[1] = T(0);
    out[2] = T(0);
    out[3] = wx;
    out[4] = wy;
    out[5] = wz;
  }
}

}  // namespace detail

template <class T, int N>
CONGA_KINEMATICS_ALWAYS_INLINE Motor<T> Chain<T, N>::joint_step(
    const Motor<T>& P, int i, const T& qi, const T& sin_half, const T& cos_half) const {
  using ZRotor = Multivector<T, masks::scalar | bit(blade::e12)>;
  using ZTranslator = Multivector<T, masks::scalar | bit(blade::e3inf)>;
  const Stage& s = stages_[static_cast<std::size_t>(i)];
  const Motor<T> PK = i == 0 ? first_stage_ : detail::times(P, s.stage);
  if (s.revolute) return PK * ZRotor{{cos_half, -sin_half}};  // rotation by q about z
  return PK * ZTranslator{{T(1), T(-0.5) * qi}};              // translation by q along z
}

template <class T, int N>
template <class Derived>
Motor<T> Chain<T, N>::forward(const Eigen::MatrixBase<Derived>& q,
                              Motor<T>* links,
                              T* twists) const {
  // Canonical product K_0 Z(q_0) K_1 Z(q_1) ⋯ Z(q_{N−1}) K_N (see Stage), each constant K_i
  // applied as its typed sparse factors and each Z as a two-coefficient versor
  // cos(q/2) − sin(q/2) e12 (revolute) or 1 − ½ q e3∞ (prismatic).
  const int n = dof();
  // The half-angle sines and cosines first, in one pass off the product's dependency chain
  // (for prismatic joints the values are unused). Fixed N: on the stack; dynamic: a stack
  // buffer for up to 32 joints, otherwise computed per joint.
  constexpr int buffer = N == Eigen::Dynamic ? 32 : N;
  std::array<T, static_cast<std::size_t>(buffer)> sin_half, cos_half;
  const bool batched = n <= buffer;
  if (batched) detail::sincos_all(q.derived(), n, T(0.5), sin_half.data(), cos_half.data());
  Motor<T> P = identity_motor<T>();
  for (int i = 0; i < n; ++i) {
    const Stage& s = stages_[static_cast<std::size_t>(i)];
    if (batched) {
      P = joint_step(P, i, q(i), sin_half[static_cast<std::size_t>(i)],
                     cos_half[static_cast<std::size_t>(i)]);
    } else {
      T sn, cs;
      detail::sincos(T(0.5) * q(i), sn, cs);
      P = joint_step(P, i, q(i), sn, cs);
    }
    if (links != nullptr) {
      links[i] = s.aligned ? P : Motor<T>(P * ~s.alignment);  // joint frame = P_i Ã_i
    }
    if (twists != nullptr) detail::joint_twist(P, s.revolute, twists + 6 * i);
  }
  return detail::times(P, last_stage_);
}

template <class T, int N>
template <class Twists, class Out>
void Chain<T, N>::motor_jacobian_from_twists(const Twists& twists, const Motor<T>& M, Out& J) {
  // ∂M/∂q_i = S_i M (eq. 5 in the prefix form of docs/math/kinematics.md §2), S_i = −½ twist_i.
  // S ↦ S M is linear, so all columns are one small matrix product J = −½ Φ(M) · [twist_1 …] with
  // Φ's columns e23 M, e31 M, e12 M, e1∞ M, e2∞ M, e3∞ M (six single-blade products, 8
  // multiplications each; the −½ is exact, so J has the bits of Φ · [S_1 …]).
  Eigen::Matrix<T, 8, 6> Phi;
  const auto column = [&](int c, const auto& blade_times_M) {
    const Motor<T> d = blade_times_M;
    for (int k = 0; k < 8; ++k) Phi(k, c) = T(-0.5) * d[k];
  };
  column(0, Multivector<T, bit(blade::e23)>{{T(1)}} * M);
  column(1, Multivector<T, bit(blade::e31)>{{T(1)}} * M);
  column(2, Multivector<T, bit(blade::e12)>{{T(1)}} * M);
  column(3, Multivector<T, bit(blade::e1inf)>{{T(1)}} * M);
  column(4, Multivector<T, bit(blade::e2inf)>{{T(1)}} * M);
  column(5, Multivector<T, bit(blade::e3inf)>{{T(1)}} * M);
  J.noalias() = Phi * twists;
}

template <class T, int N>
template <class Twists, class Out>
void Chain<T, N>::geometric_jacobian_from_twists(const Twists& twists,
                                                 const Motor<T>& M,
                                                 JacobianFrame frame,
                                                 Out& J) {
  // A joint's unit twist (ω, v₀) gives the velocity v₀ of the point at the world origin; the
  // end-effector origin t moves with v = v₀ + ω × t.
  const Eigen::Matrix<T, 3, 1> t = detail::translation_of(M);
  const bool body = frame == JacobianFrame::body;
  const Eigen::Matrix<T, 3, 3> R =
      body ? detail::rotation_of(M) : Eigen::Matrix<T, 3, 3>::Identity();
  for (Eigen::Index i = 0; i < twists.cols(); ++i) {
    const T wx = twists(0, i), wy = twists(1, i), wz = twists(2, i);
    const T vx = twists(3, i) + (wy * t[2] - wz * t[1]);
    const T vy = twists(4, i) + (wz * t[0] - wx * t[2]);
    const T vz = twists(5, i) + (wx * t[1] - wy * t[0]);
    if (body) {  // Rᵀ v, Rᵀ ω
      J(0, i) = R(0, 0) * vx + R(1, 0) * vy + R(2, 0) * vz;
      J(1, i) = R(0, 1) * vx + R(1, 1) * vy + R(2, 1) * vz;
      J(2, i) = R(0, 2) * vx + R(1, 2) * vy + R(2, 2) * vz;
      J(3, i) = R(0, 0) * wx + R(1, 0) * wy + R(2, 0) * wz;
      J(4, i) = R(0, 1) * wx + R(1, 1) * wy + R(2, 1) * wz;
      J(5, i) = R(0, 2) * wx + R(1, 2) * wy + R(2, 2) * wz;
    } else {
      J(0, i) = vx;
      J(1, i) = vy;
      J(2, i) = vz;
      J(3, i) = wx;
      J(4, i) = wy;
      J(5, i) = wz;
    }
  }
}

template <class T, int N>
template <int Rows, class DerivedJ>
Eigen::Ref<Eigen::Matrix<T, Rows, N>> Chain<T, N>::jacobian_block(
    const Eigen::MatrixBase<DerivedJ>& J) const {
  static_assert(std::is_same_v<typename DerivedJ::Scalar, T>,
                "the Jacobian must have the chain's scalar type");
  static_assert(
      DerivedJ::RowsAtCompileTime == Eigen::Dynamic || DerivedJ::RowsAtCompileTime == Rows,
      "the Jacobian block has the wrong number of rows (8 for dM/dq, 6 for a twist)");
  static_assert(N == Eigen::Dynamic || DerivedJ::ColsAtCompileTime == Eigen::Dynamic ||
                    DerivedJ::ColsAtCompileTime == N,
                "the Jacobian block has the wrong number of columns for this chain");
  // Sizes first: an Eigen::Ref of fixed size made from a shorter run-time block would be
  // written past the block's end.
  if (J.rows() != Rows || J.cols() != dof())
    fail("the Jacobian block is " + std::to_string(J.rows()) + "x" + std::to_string(J.cols()) +
         ", the chain needs " + std::to_string(Rows) + "x" + std::to_string(dof()));
  // Eigen's idiom for an expression given as an output (its "writing functions" guide).
  return Eigen::Ref<Eigen::Matrix<T, Rows, N>>(
      const_cast<Eigen::MatrixBase<DerivedJ>&>(J).derived());
}

template <class T, int N>
template <class Derived, class Out>
Motor<T> Chain<T, N>::end_effector_motor_jacobian(const Eigen::MatrixBase<Derived>& q,
                                                  Out& J_m_q) const {
  Eigen::Matrix<T, 6, N> twists(6, dof());
  const Motor<T> M = forward(q, nullptr, twists.data());
  motor_jacobian_from_twists(twists, M, J_m_q);
  return M;
}

template <class T, int N>
template <class Derived, class Out>
Motor<T> Chain<T, N>::end_effector_geometric_jacobian(const Eigen::MatrixBase<Derived>& q,
                                                      Out& J_twist_q,
                                                      JacobianFrame frame) const {
  Eigen::Matrix<T, 6, N> twists(6, dof());
  const Motor<T> M = forward(q, nullptr, twists.data());
  geometric_jacobian_from_twists(twists, M, frame, J_twist_q);
  return M;
}

template <class T, int N>
template <class Derived>
Motor<T> Chain<T, N>::end_effector(const Eigen::MatrixBase<Derived>& q,
                                   MotorJacobian* J_m_q) const {
  check_size(q);
  if (J_m_q == nullptr) return forward(q, nullptr, nullptr);
  J_m_q->resize(8, dof());
  return end_effector_motor_jacobian(q, *J_m_q);
}

template <class T, int N>
template <class Derived, class DerivedJ>
Motor<T> Chain<T, N>::end_effector(const Eigen::MatrixBase<Derived>& q,
                                   const Eigen::MatrixBase<DerivedJ>& J_m_q) const {
  check_size(q);
  MotorJacobianRef J = jacobian_block<8>(J_m_q);
  return end_effector_motor_jacobian(q, J);
}

template <class T, int N>
template <class Derived>
Motor<T> Chain<T, N>::end_effector(const Eigen::MatrixBase<Derived>& q,
                                   GeometricJacobian* J_twist_q,
                                   JacobianFrame frame) const {
  check_size(q);
  if (J_twist_q == nullptr) return forward(q, nullptr, nullptr);
  J_twist_q->resize(6, dof());
  return end_effector_geometric_jacobian(q, *J_twist_q, frame);
}

template <class T, int N>
template <class Derived, class DerivedJ>
Motor<T> Chain<T, N>::end_effector(const Eigen::MatrixBase<Derived>& q,
                                   const Eigen::MatrixBase<DerivedJ>& J_twist_q,
                                   JacobianFrame frame) const {
  check_size(q);
  GeometricJacobianRef J = jacobian_block<6>(J_twist_q);
  return end_effector_geometric_jacobian(q, J, frame);
}

template <class T, int N>
template <class Derived>
typename Chain<T, N>::MotorJacobian Chain<T, N>::motor_jacobian(
    const Eigen::MatrixBase<Derived>& q) const {
  MotorJacobian J(8, dof());
  (void)end_effector(q, &J);
  return J;
}

template <class T, int N>
template <class Derived>
typename Chain<T, N>::GeometricJacobian Chain<T, N>::geometric_jacobian(
    const Eigen::MatrixBase<Derived>& q, JacobianFrame frame) const {
  GeometricJacobian J(6, dof());
  (void)end_effector(q, &J, frame);
  return J;
}

template <class T, int N>
template <class Derived>
typename Chain<T, N>::Motors Chain<T, N>::link_motors(const Eigen::MatrixBase<Derived>& q) const {
  check_size(q);
  Motors out{};
  detail::resize(out, static_cast<std::size_t>(dof()));
  (void)forward(q, out.data(), nullptr);
  return out;
}

template <class T, int N>
Motor<T> Chain<T, N>::frame_motor(const Motors& links, int index) const {
  if (index < 0 || index >= static_cast<int>(frames_.size()))
    fail("frame_motor: no frame " + std::to_string(index));
  const FixedFrame<T>& f = frames_[static_cast<std::size_t>(index)];
  const Motor<T>& carrier = f.body < 0 ? base_ : links[static_cast<std::size_t>(f.body)];
  return carrier * f.offset;
}

template <class T, int N>
template <class Derived>
Motor<T> Chain<T, N>::frame_motor(const Eigen::MatrixBase<Derived>& q,
                                  std::string_view frame) const {
  check_size(q);
  if (frame == base_link_) return base_;
  if (frame == tool_name_) return end_effector(q);
  const Motors links = link_motors(q);
  for (int i = 0; i < dof(); ++i)
    if (joints_[static_cast<std::size_t>(i)].link == frame)
      return links[static_cast<std::size_t>(i)];
  const int index = frame_index(frame);
  if (index < 0) fail("frame_motor: no frame named '" + std::string(frame) + "'");
  return frame_motor(links, index);
}

template <class T, int N>
template <class Derived, class Out>
Motor<T> Chain<T, N>::frame_geometric_jacobian(const Eigen::MatrixBase<Derived>& q,
                                               std::string_view frame,
                                               Out& J_twist_q,
                                               JacobianFrame jacobian_frame) const {
  // The frame's carrier: −1 the base link, i moving link i (the tool rides on the last link).
  int body = -2, index = -1;
  if (frame == base_link_) body = -1;
  if (body == -2 && frame == tool_name_) body = dof() - 1;
  for (int i = 0; body == -2 && i < dof(); ++i)
    if (joints_[static_cast<std::size_t>(i)].link == frame) body = i;
  if (body == -2) {
    index = frame_index(frame);
    if (index < 0) fail("frame_motor: no frame named '" + std::string(frame) + "'");
    body = frames_[static_cast<std::size_t>(index)].body;
  }
  Motors links{};
  detail::resize(links, static_cast<std::size_t>(dof()));
  Eigen::Matrix<T, 6, N> twists(6, dof());
  const Motor<T> tool = forward(q, links.data(), twists.data());
  const Motor<T> M = index >= 0            ? frame_motor(links, index)
                     : frame == tool_name_ ? tool
                     : body < 0            ? base_
                                           : links[static_cast<std::size_t>(body)];
  // Joint j's world screw S_j (its twist) depends on q_0 … q_j only (eq. 5), so the frame's
  // Jacobian is the twists of the joints up to its carrier, taken at the frame's origin.
  geometric_jacobian_from_twists(twists, M, jacobian_frame, J_twist_q);
  J_twist_q.rightCols(dof() - 1 - body).setZero();
  return M;
}

template <class T, int N>
template <class Derived>
Motor<T> Chain<T, N>::frame_motor(const Eigen::MatrixBase<Derived>& q,
                                  std::string_view frame,
                                  GeometricJacobian* J_twist_q,
                                  JacobianFrame jacobian_frame) const {
  if (J_twist_q == nullptr) return frame_motor(q, frame);
  check_size(q);
  J_twist_q->resize(6, dof());
  return frame_geometric_jacobian(q, frame, *J_twist_q, jacobian_frame);
}

template <class T, int N>
template <class Derived, class DerivedJ>
Motor<T> Chain<T, N>::frame_motor(const Eigen::MatrixBase<Derived>& q,
                                  std::string_view frame,
                                  const Eigen::MatrixBase<DerivedJ>& J_twist_q,
                                  JacobianFrame jacobian_frame) const {
  check_size(q);
  GeometricJacobianRef J = jacobian_block<6>(J_twist_q);
  return frame_geometric_jacobian(q, frame, J, jacobian_frame);
}

template <class T, int N>
template <class Derived>
void Chain<T, N>::evaluate(const Eigen::MatrixBase<Derived>& q,
                           Workspace& out,
                           const KinematicsRequest& what) const {
  check_size(q);
  const Eigen::Index n = dof();
  const bool need_screws = what.motor_jacobian || what.geometric_jacobian;
  if (what.link_motors) detail::resize(out.link_motors, static_cast<std::size_t>(n));
  if (need_screws && out.joint_screws.cols() != n) out.joint_screws.resize(6, n);
  // The forward pass leaves the joints' twists in joint_screws; both Jacobians are taken from
  // them, then the twists become the screws S = −½ twist that the field holds.
  out.end_effector = forward(q, what.link_motors ? out.link_motors.data() : nullptr,
                             need_screws ? out.joint_screws.data() : nullptr);
  if (what.motor_jacobian) {
    if (out.J_m_q.cols() != n) out.J_m_q.resize(8, n);
    motor_jacobian_from_twists(out.joint_screws, out.end_effector, out.J_m_q);
  }
  if (what.geometric_jacobian) {
    if (out.J_twist_q.cols() != n) out.J_twist_q.resize(6, n);
    geometric_jacobian_from_twists(out.joint_screws, out.end_effector, what.frame, out.J_twist_q);
    out.frame = what.frame;
  }
  if (need_screws) out.joint_screws *= T(-0.5);
}

}  // namespace conga
