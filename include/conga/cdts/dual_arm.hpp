#pragma once
/// A dual-arm system and its evaluation workspace: every CDTS quantity at one configuration,
/// computed on demand and at most once.
///
///   cdts::DualArm<double, 7, 7> system(rig.arm1, rig.arm2);   // chains with their base motors
///   cdts::DualArmWorkspace<double, 7, 7> ws(system);
///   ws.set_configuration(q);                 // q = [q1; q2], 14 entries
///   const Motor<double>& M_a = ws.absolute_motor();          // FK of both arms, M_r, M_a
///   const auto& J_p = ws.cooperative_pointpair_jacobian();  // reuses both arms' FK Jacobians
///
/// Base motors: each chain carries its own base motor (world ← base link, `Chain::set_base`), so
/// M1 and M2 are world-frame end-effector motors and every CDTS quantity is in the world frame.
///
/// Caching: `set_configuration` only stores q. The first accessor that needs an arm's FK runs it
/// (motor only, or motor and 8×N_k Jacobian when a Jacobian is asked for; the chain writes that
/// Jacobian straight into arm k's columns of the stacked 8×N matrix `motor_jacobian(Motion::armK)`,
/// whose other columns stay zero, so no copy is made); each derived quantity
/// (relative motor, absolute motor per chart, translator, points, pointpair, with or without
/// Jacobian) is computed the first time it is asked for and kept until q changes. Setting a q equal
/// (bitwise; double and float only) to the current one keeps everything, so several residual terms
/// sharing one workspace compute the kinematics once per solver evaluation. References returned by
/// accessors stay valid until the next `set_configuration` with a different q. A workspace used
/// directly (set_configuration, accessors) is not thread-safe. Shared by the residuals of a problem
/// that several threads solve at once, each thread evaluates in its own workspace:
/// `for_this_thread()` gives the first thread that asks this object and every other thread a
/// private copy made on its first call (the residuals' call operator uses it; residual.hpp).
///
/// Column order of every Jacobian: [q1 | q2], arm 1's N1 joints first.
#include <Eigen/Core>
#include <atomic>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

#include "conga/cdts/absolute_motor.hpp"
#include "conga/cdts/cooperative_pointpair.hpp"
#include "conga/cdts/relative_motor.hpp"
#include "conga/cdts/types.hpp"
#include "conga/kinematics/chain.hpp"
#include "conga/kinematics/twist.hpp"

namespace conga::cdts {

/// Two serial chains, each with its base motor. Joint counts may differ (e.g. 7 + 6) and may be
/// Eigen::Dynamic.
template <class T, int N1, int N2>
class DualArm {
 public:
  using Scalar = T;
  using Chain1 = Chain<T, N1>;
  using Chain2 = Chain<T, N2>;
  static constexpr int joints_at_compile_time = joint_sum(N1, N2);
  /// Stacked configuration [q1; q2].
  using Configuration = Eigen::Matrix<T, joints_at_compile_time, 1>;

  DualArm(Chain1 arm1, Chain2 arm2) : arm1_(std::move(arm1)), arm2_(std::move(arm2)) {}

  [[nodiscard]] const Chain1& arm1() const noexcept { return arm1_; }
  [[nodiscard]] const Chain2& arm2() const noexcept { return arm2_; }
  [[nodiscard]] int dof1() const noexcept { return arm1_.dof(); }
  [[nodiscard]] int dof2() const noexcept { return arm2_.dof(); }
  [[nodiscard]] int dof() const noexcept { return dof1() + dof2(); }

  /// [q1; q2] from the two arms' configurations.
  template <class D1, class D2>
  [[nodiscard]] Configuration stack(const Eigen::MatrixBase<D1>& q1,
                                    const Eigen::MatrixBase<D2>& q2) const {
    if (q1.size() != dof1() || q2.size() != dof2())
      throw std::invalid_argument("conga::cdts::DualArm::stack: expected " +
                                  std::to_string(dof1()) + " + " + std::to_string(dof2()) +
                                  " joint values, got " + std::to_string(q1.size()) + " + " +
                                  std::to_string(q2.size()));
    Configuration q(dof());
    q.head(dof1()) = q1;
    q.tail(dof2()) = q2;
    return q;
  }
  /// Stacked position limits (for a solver's box constraints).
  [[nodiscard]] Configuration lower_limits() const {
    return stack(arm1_.lower_limits(), arm2_.lower_limits());
  }
  [[nodiscard]] Configuration upper_limits() const {
    return stack(arm1_.upper_limits(), arm2_.upper_limits());
  }

 private:
  Chain1 arm1_;
  Chain2 arm2_;
};

/// Everything the CDTS computes at one configuration of a DualArm (see the file comment).
template <class T, int N1, int N2>
class DualArmWorkspace {
 public:
  using System = DualArm<T, N1, N2>;
  static constexpr int joints_at_compile_time = System::joints_at_compile_time;
  using Configuration = typename System::Configuration;
  using MotorJacobianType = MotorJacobian<T, joints_at_compile_time>;
  using TranslatorJacobianType = MultivectorJacobian<T, masks::translator, joints_at_compile_time>;
  using PointPairJacobianType = MultivectorJacobian<T, masks::point_pair, joints_at_compile_time>;
  using TwistJacobianType = Eigen::Matrix<T, 6, joints_at_compile_time>;

  /// Keeps a copy of the system (chains are small), so the workspace is self-contained.
  explicit DualArmWorkspace(System system) : system_(std::move(system)) {
    const int n = system_.dof();
    q_.resize(n);
    arm1_.jacobian.resize(8, system_.dof1());
    arm2_.jacobian.resize(8, system_.dof2());
    J_mr_q_.resize(8, n);
    // The other arm's columns of each arm's stacked Jacobian are zero once and for all: the chain
    // only ever writes its own block (arm_with_jacobian).
    for (auto& J : J_mk_q_) J.setZero(8, n);
    for (auto& J : J_ma_q_) J.resize(8, n);
    for (auto& J : J_ta_q_) J.resize(4, n);
    J_x1_q1_.resize(5, system_.dof1());
    J_x2_q2_.resize(5, system_.dof2());
    J_p_q_.resize(10, n);
  }

  [[nodiscard]] const System& system() const noexcept { return system_; }
  [[nodiscard]] int dof() const noexcept { return system_.dof(); }

  /// The workspace the calling thread evaluates in: this object for the first thread that calls
  /// (its owner), a private copy of the same system for every other thread, made on that thread's
  /// first call (it allocates then, and takes a lock on every call; the owner's path is one atomic
  /// load). Copies live as long as this object; a thread id the system reuses after a thread
  /// ended gets that thread's copy. Safe to call from any number of threads at once.
  DualArmWorkspace& for_this_thread() {
    const std::thread::id me = std::this_thread::get_id();
    std::thread::id owner = threads_.owner.load(std::memory_order_acquire);
    if (owner == me) return *this;
    if (owner == std::thread::id() &&
        threads_.owner.compare_exchange_strong(owner, me, std::memory_order_acq_rel))
      return *this;
    const std::lock_guard<std::mutex> lock(threads_.mutex);
    for (auto& [id, copy] : threads_.copies)
      if (id == me) return *copy;
    threads_.copies.emplace_back(me, std::make_unique<DualArmWorkspace>(system_));
    return *threads_.copies.back().second;
  }

  /// Sets q = [q1; q2] (size dof(), else std::invalid_argument). Nothing is computed here.
  /// Non-finite entries are accepted and propagate into the results as NaN (no exception on the
  /// solver's path); `Chain::validate` gives a named error instead.
  template <class Derived>
  void set_configuration(const Eigen::MatrixBase<Derived>& q) {
    if (q.size() != dof())
      throw std::invalid_argument("conga::cdts::DualArmWorkspace::set_configuration: expected " +
                                  std::to_string(dof()) + " joint values, got " +
                                  std::to_string(q.size()));
    // Keep the caches only for a bitwise-equal q of a plain arithmetic scalar: an autodiff scalar
    // (ceres::Jet) compares values only, and the same value may carry other derivatives.
    if constexpr (std::is_arithmetic_v<T>) {
      if (has_configuration_ && (q.derived().array() == q_.array()).all()) return;
    }
    q_ = q;
    has_configuration_ = true;
    valid_ = 0;
    jacobians_requested_ = false;
  }
  /// Says that Jacobians will be asked for at the current configuration: from now until q
  /// changes, the value accessors (motor1, point1, ...) compute each arm's FK together with its
  /// Jacobian, instead of a motor-only pass that the first Jacobian accessor would repeat. The
  /// residuals' call operator requests them when it is asked for a Jacobian, so that a check on
  /// a value first (the pointpair residuals' separation) costs no second FK per arm.
  void request_jacobians() noexcept { jacobians_requested_ = true; }
  template <class D1, class D2>
  void set_configuration(const Eigen::MatrixBase<D1>& q1, const Eigen::MatrixBase<D2>& q2) {
    set_configuration(system_.stack(q1, q2));
  }
  [[nodiscard]] const Configuration& configuration() const noexcept { return q_; }
  /// The two arms' parts of q (fixed-size blocks when the joint counts are).
  [[nodiscard]] auto q1() const {
    if constexpr (N1 != Eigen::Dynamic && N2 != Eigen::Dynamic) {
      return q_.template head<N1>();
    } else {
      return q_.head(system_.dof1());
    }
  }
  [[nodiscard]] auto q2() const {
    if constexpr (N1 != Eigen::Dynamic && N2 != Eigen::Dynamic) {
      return q_.template tail<N2>();
    } else {
      return q_.tail(system_.dof2());
    }
  }

  // ---- the two arms (FK, eq. 4–5) ---------------------------------------------------------
  /// End-effector motor of arm k in the world frame (FK only, eq. 4).
  const Motor<T>& motor1();
  const Motor<T>& motor2();
  /// End-effector motor of arm k and its 8 × N_k analytic Jacobian ∂M_k/∂q_k (eq. 4–5), as a
  /// value the CDTS functions take: a copy of arm k's columns of motor_jacobian(Motion::armK),
  /// made on the first call after set_configuration (the workspace itself reads those columns in
  /// place). (`DualArm::arm1()` is the chain itself.)
  const ArmKinematics<T, N1>& arm1_kinematics();
  const ArmKinematics<T, N2>& arm2_kinematics();
  [[deprecated("use arm1_kinematics(); DualArm::arm1() is the chain")]] const ArmKinematics<T, N1>&
  arm1() {
    return arm1_kinematics();
  }
  [[deprecated("use arm2_kinematics(); DualArm::arm2() is the chain")]] const ArmKinematics<T, N2>&
  arm2() {
    return arm2_kinematics();
  }

  // ---- relative motor (eq. 6–7) -----------------------------------------------------------
  const Motor<T>& relative_motor();
  const MotorJacobianType& relative_motor_jacobian();

  // ---- absolute motor (eq. 8–10) and translator (eq. 25) -----------------------------------
  const Motor<T>& absolute_motor(Chart chart = Chart::decoupled);
  const MotorJacobianType& absolute_motor_jacobian(Chart chart = Chart::decoupled);
  /// T_a: the translation part of M_a (for Chart::decoupled, to the end effectors' midpoint).
  const Translator<T>& absolute_translator(Chart chart = Chart::decoupled);
  /// ∂T_a/∂q, 4 × N rows {1, e1∞, e2∞, e3∞} (first row zero).
  const TranslatorJacobianType& absolute_translator_jacobian(Chart chart = Chart::decoupled);

  // ---- any of the four motors by name ------------------------------------------------------
  /// M1, M2, M_r or M_a(chart).
  const Motor<T>& motor(Motion motion, Chart chart = Chart::decoupled);
  /// Its Jacobian with respect to all of q (8 × N; an arm's motor has zero columns for the other
  /// arm's joints: for Motion::arm1/arm2 this is the matrix the chain computes its Jacobian into).
  const MotorJacobianType& motor_jacobian(Motion motion, Chart chart = Chart::decoupled);

  // ---- geometric (twist) Jacobians, 6 × N, rows [linear; angular] -------------------------
  /// Of M_r: frame 1's motion relative to frame 2; `world_aligned` = in frame 2's axes, `body` =
  /// in frame 1's axes. Computed on each call from the cached analytic Jacobian.
  TwistJacobianType relative_twist_jacobian(JacobianFrame frame = JacobianFrame::world_aligned);
  /// Of M_a: the absolute frame's motion; `world_aligned` = in world axes, `body` = in the
  /// absolute frame's axes.
  TwistJacobianType absolute_twist_jacobian(Chart chart = Chart::decoupled,
                                            JacobianFrame frame = JacobianFrame::world_aligned);

  // ---- end-effector points and the cooperative pointpair (eq. 11–14) ----------------------
  /// X_k = M_k e0 M̃_k.
  const Point<T>& point1();
  const Point<T>& point2();
  /// ∂X_k/∂q_k, 5 × N_k (own arm's joints only).
  const MultivectorJacobian<T, masks::point, N1>& point1_jacobian();
  const MultivectorJacobian<T, masks::point, N2>& point2_jacobian();
  /// P = X1 ∧ X2.
  const PointPair<T>& cooperative_pointpair();
  /// ∂P/∂q, 10 × N, columns [q1 | q2].
  const PointPairJacobianType& cooperative_pointpair_jacobian();

  /// Computes every quantity above with its Jacobian (both charts only if asked): the "full
  /// evaluation" of the benchmarks.
  void evaluate_all(bool both_charts = false);

 private:
  // One bit per cached quantity.
  enum : unsigned {
    cached_arm1_value = 1u << 0,
    cached_arm1_jacobian = 1u << 1,
    cached_arm2_value = 1u << 2,
    cached_arm2_jacobian = 1u << 3,
    cached_relative_value = 1u << 4,
    cached_relative_jacobian = 1u << 5,
    cached_point1_value = 1u << 6,
    cached_point1_jacobian = 1u << 7,
    cached_point2_value = 1u << 8,
    cached_point2_jacobian = 1u << 9,
    cached_pointpair_value = 1u << 10,
    cached_pointpair_jacobian = 1u << 11,
    cached_arm1_copy = 1u << 20,
    cached_arm2_copy = 1u << 21,
  };
  static constexpr unsigned cached_absolute_value[2] = {1u << 12, 1u << 13};
  static constexpr unsigned cached_absolute_jacobian[2] = {1u << 14, 1u << 15};
  static constexpr unsigned cached_translator_value[2] = {1u << 16, 1u << 17};
  static constexpr unsigned cached_translator_jacobian[2] = {1u << 18, 1u << 19};

  [[nodiscard]] bool has(unsigned bits) const noexcept { return (valid_ & bits) == bits; }
  void mark(unsigned bits) noexcept { valid_ |= bits; }
  static int index(Chart chart) noexcept { return chart == Chart::decoupled ? 0 : 1; }

  void require_configuration() const {
    if (!has_configuration_)
      throw std::logic_error(
          "conga::cdts::DualArmWorkspace: no configuration set (call set_configuration first)");
  }

  template <int K>
  auto& arm_storage() {
    if constexpr (K == 1)
      return arm1_;
    else
      return arm2_;
  }
  template <int K>
  const auto& arm_value() {
    constexpr unsigned value_bit = K == 1 ? cached_arm1_value : cached_arm2_value;
    if (jacobians_requested_) (void)arm_with_jacobian<K>();
    if (!has(value_bit)) {
      require_configuration();
      if constexpr (K == 1) {
        arm1_.motor = system_.arm1().end_effector(q1());
      } else {
        arm2_.motor = system_.arm2().end_effector(q2());
      }
      mark(value_bit);
    }
    return arm_storage<K>();
  }
  /// Arm k's 8 × N_k Jacobian: its columns of the stacked J_mk_q_[k − 1] (a fixed-size block when
  /// N_k is fixed), valid after arm_with_jacobian<K>().
  template <int K>
  auto arm_jacobian() {
    MotorJacobianType& J = J_mk_q_[K - 1];
    if constexpr (K == 1) {
      if constexpr (N1 != Eigen::Dynamic) {
        return J.template leftCols<N1>();
      } else {
        return J.leftCols(system_.dof1());
      }
    } else {
      if constexpr (N2 != Eigen::Dynamic) {
        return J.template rightCols<N2>();
      } else {
        return J.rightCols(system_.dof2());
      }
    }
  }
  /// FK of arm k with its Jacobian, written by the chain into arm_jacobian<K>() (no copy).
  template <int K>
  const Motor<T>& arm_with_jacobian() {
    constexpr unsigned value_bit = K == 1 ? cached_arm1_value : cached_arm2_value;
    constexpr unsigned jacobian_bit = K == 1 ? cached_arm1_jacobian : cached_arm2_jacobian;
    auto& arm = arm_storage<K>();
    if (!has(jacobian_bit)) {
      require_configuration();
      const Motor<T> before = arm.motor;
      if constexpr (K == 1) {
        arm.motor = system_.arm1().end_effector(q1(), arm_jacobian<1>());
      } else {
        arm.motor = system_.arm2().end_effector(q2(), arm_jacobian<2>());
      }
      // The Jacobian pass must agree with any value computed before from the motor-only pass;
      // if it does not (bitwise), drop every derived value so that all results stay consistent.
      if (has(value_bit) && before.c != arm.motor.c)
        valid_ &=
            (cached_arm1_value | cached_arm1_jacobian | cached_arm2_value | cached_arm2_jacobian);
      mark(value_bit | jacobian_bit);
    }
    return arm.motor;
  }
  /// arm_with_jacobian<K>() as an ArmKinematics value (its Jacobian copied out once per q).
  template <int K>
  const auto& arm_kinematics_copy() {
    constexpr unsigned bit = K == 1 ? cached_arm1_copy : cached_arm2_copy;
    (void)arm_with_jacobian<K>();
    auto& arm = arm_storage<K>();
    if (!has(bit)) {
      arm.jacobian = arm_jacobian<K>();
      mark(bit);
    }
    return arm;
  }
  template <int K>
  const Point<T>& point_value() {
    constexpr unsigned bit = K == 1 ? cached_point1_value : cached_point2_value;
    Point<T>& X = K == 1 ? X1_ : X2_;
    if (jacobians_requested_) point_with_jacobian<K>();
    if (!has(bit)) {
      X = end_effector_point(arm_value<K>().motor);
      mark(bit);
    }
    return X;
  }
  template <int K>
  void point_with_jacobian() {
    constexpr unsigned bits = K == 1 ? (cached_point1_value | cached_point1_jacobian)
                                     : (cached_point2_value | cached_point2_jacobian);
    if (has(bits)) return;
    // X_k = M_k e0 M̃_k with J_x = ∂X_k/∂M_k · ∂M_k/∂q_k, read from the arm's columns in place
    // (the computation of end_effector_point(arm, &J)).
    const Motor<T>& M = arm_with_jacobian<K>();
    if constexpr (K == 1) {
      X1_ = detail::origin_sandwich_jacobian(M, arm_jacobian<1>(), J_x1_q1_);
    } else {
      X2_ = detail::origin_sandwich_jacobian(M, arm_jacobian<2>(), J_x2_q2_);
    }
    mark(bits);
  }

  /// Who evaluates in this object, and the other threads' copies (for_this_thread). A copy of a
  /// workspace starts with neither: it is a new object that no thread has claimed yet.
  struct ThreadCopies {
    std::atomic<std::thread::id> owner{};
    std::mutex mutex;
    std::vector<std::pair<std::thread::id, std::unique_ptr<DualArmWorkspace>>> copies;
    ThreadCopies() = default;
    ThreadCopies(const ThreadCopies&) {}
    ThreadCopies& operator=(const ThreadCopies&) { return *this; }
  };

  System system_;
  ThreadCopies threads_;
  Configuration q_;
  bool has_configuration_ = false;
  bool jacobians_requested_ = false;  // request_jacobians() since q last changed
  unsigned valid_ = 0;

  ArmKinematics<T, N1> arm1_;  // the motor; the Jacobian only as arm1_kinematics()' copy
  ArmKinematics<T, N2> arm2_;
  MotorJacobianType J_mk_q_[2];  // arm k's Jacobian, in its own columns of all of q (the storage)
  Motor<T> M_r_;
  MotorJacobianType J_mr_q_;
  Motor<T> M_a_[2];
  MotorJacobianType J_ma_q_[2];
  Translator<T> T_a_[2];
  TranslatorJacobianType J_ta_q_[2];
  Point<T> X1_, X2_;
  MultivectorJacobian<T, masks::point, N1> J_x1_q1_;
  MultivectorJacobian<T, masks::point, N2> J_x2_q2_;
  PointPair<T> P_;
  PointPairJacobianType J_p_q_;
};

// ---- the workspace's accessors, defined out of the class: not `inline`, so that the explicit
// instantiation declarations below keep a program that links conga::precompiled from compiling
// them again for the common rigs ----

template <class T, int N1, int N2>
auto DualArmWorkspace<T, N1, N2>::motor1() -> const Motor<T>& {
  return arm_value<1>().motor;
}

template <class T, int N1, int N2>
auto DualArmWorkspace<T, N1, N2>::motor2() -> const Motor<T>& {
  return arm_value<2>().motor;
}

template <class T, int N1, int N2>
auto DualArmWorkspace<T, N1, N2>::arm1_kinematics() -> const ArmKinematics<T, N1>& {
  return arm_kinematics_copy<1>();
}

template <class T, int N1, int N2>
auto DualArmWorkspace<T, N1, N2>::arm2_kinematics() -> const ArmKinematics<T, N2>& {
  return arm_kinematics_copy<2>();
}

template <class T, int N1, int N2>
auto DualArmWorkspace<T, N1, N2>::relative_motor() -> const Motor<T>& {
  if (!has(cached_relative_value)) {
    M_r_ = cdts::relative_motor(motor1(), motor2());
    mark(cached_relative_value);
  }
  return M_r_;
}

template <class T, int N1, int N2>
auto DualArmWorkspace<T, N1, N2>::relative_motor_jacobian() -> const MotorJacobianType& {
  if (!has(cached_relative_jacobian)) {
    const Motor<T>& M1 = arm_with_jacobian<1>();
    const Motor<T>& M2 = arm_with_jacobian<2>();
    M_r_ = detail::relative_motor_jacobian(M1, arm_jacobian<1>(), M2, arm_jacobian<2>(), J_mr_q_);
    mark(cached_relative_value | cached_relative_jacobian);
  }
  return J_mr_q_;
}

template <class T, int N1, int N2>
auto DualArmWorkspace<T, N1, N2>::absolute_motor(Chart chart) -> const Motor<T>& {
  const int c = index(chart);
  if (!has(cached_absolute_value[c])) {
    M_a_[c] = motor2() * half_motor(relative_motor(), chart);
    mark(cached_absolute_value[c]);
  }
  return M_a_[c];
}

template <class T, int N1, int N2>
auto DualArmWorkspace<T, N1, N2>::absolute_motor_jacobian(Chart chart) -> const MotorJacobianType& {
  const int c = index(chart);
  if (!has(cached_absolute_jacobian[c])) {
    const auto& J_mr = relative_motor_jacobian();
    const Motor<T>& M2 = arm_with_jacobian<2>();
    M_a_[c] = detail::absolute_motor_jacobian(M_r_, J_mr, M2, arm_jacobian<2>(), chart, J_ma_q_[c]);
    mark(cached_absolute_value[c] | cached_absolute_jacobian[c]);
  }
  return J_ma_q_[c];
}

template <class T, int N1, int N2>
auto DualArmWorkspace<T, N1, N2>::absolute_translator(Chart chart) -> const Translator<T>& {
  const int c = index(chart);
  if (!has(cached_translator_value[c])) {
    T_a_[c] = translator_part(absolute_motor(chart));
    mark(cached_translator_value[c]);
  }
  return T_a_[c];
}

template <class T, int N1, int N2>
auto DualArmWorkspace<T, N1, N2>::absolute_translator_jacobian(Chart chart)
    -> const TranslatorJacobianType& {
  const int c = index(chart);
  if (!has(cached_translator_jacobian[c])) {
    const auto& J_ma = absolute_motor_jacobian(chart);
    T_a_[c] = translator_part(M_a_[c], J_ma, &J_ta_q_[c]);
    mark(cached_translator_value[c] | cached_translator_jacobian[c]);
  }
  return J_ta_q_[c];
}

template <class T, int N1, int N2>
auto DualArmWorkspace<T, N1, N2>::motor(Motion motion, Chart chart) -> const Motor<T>& {
  switch (motion) {
    case Motion::arm1:
      return motor1();
    case Motion::arm2:
      return motor2();
    case Motion::relative:
      return relative_motor();
    case Motion::absolute:
      break;
  }
  return absolute_motor(chart);
}

template <class T, int N1, int N2>
auto DualArmWorkspace<T, N1, N2>::motor_jacobian(Motion motion, Chart chart)
    -> const MotorJacobianType& {
  switch (motion) {
    case Motion::arm1:
      (void)arm_with_jacobian<1>();
      return J_mk_q_[0];
    case Motion::arm2:
      (void)arm_with_jacobian<2>();
      return J_mk_q_[1];
    case Motion::relative:
      return relative_motor_jacobian();
    case Motion::absolute:
      break;
  }
  return absolute_motor_jacobian(chart);
}

template <class T, int N1, int N2>
auto DualArmWorkspace<T, N1, N2>::relative_twist_jacobian(JacobianFrame frame)
    -> TwistJacobianType {
  const auto& J = relative_motor_jacobian();
  return geometric_from_motor_jacobian(M_r_, J, frame);
}

template <class T, int N1, int N2>
auto DualArmWorkspace<T, N1, N2>::absolute_twist_jacobian(Chart chart, JacobianFrame frame)
    -> TwistJacobianType {
  const auto& J = absolute_motor_jacobian(chart);
  return geometric_from_motor_jacobian(M_a_[index(chart)], J, frame);
}

template <class T, int N1, int N2>
auto DualArmWorkspace<T, N1, N2>::point1() -> const Point<T>& {
  return point_value<1>();
}

template <class T, int N1, int N2>
auto DualArmWorkspace<T, N1, N2>::point2() -> const Point<T>& {
  return point_value<2>();
}

template <class T, int N1, int N2>
auto DualArmWorkspace<T, N1, N2>::point1_jacobian()
    -> const MultivectorJacobian<T, masks::point, N1>& {
  point_with_jacobian<1>();
  return J_x1_q1_;
}

template <class T, int N1, int N2>
auto DualArmWorkspace<T, N1, N2>::point2_jacobian()
    -> const MultivectorJacobian<T, masks::point, N2>& {
  point_with_jacobian<2>();
  return J_x2_q2_;
}

template <class T, int N1, int N2>
auto DualArmWorkspace<T, N1, N2>::cooperative_pointpair() -> const PointPair<T>& {
  if (!has(cached_pointpair_value)) {
    P_ = point1() ^ point2();
    mark(cached_pointpair_value);
  }
  return P_;
}

template <class T, int N1, int N2>
auto DualArmWorkspace<T, N1, N2>::cooperative_pointpair_jacobian() -> const PointPairJacobianType& {
  if (!has(cached_pointpair_jacobian)) {
    const auto& J1 = point1_jacobian();
    const auto& J2 = point2_jacobian();
    P_ = cdts::cooperative_pointpair(X1_, J1, X2_, J2, &J_p_q_);
    mark(cached_pointpair_value | cached_pointpair_jacobian);
  }
  return J_p_q_;
}

template <class T, int N1, int N2>
auto DualArmWorkspace<T, N1, N2>::evaluate_all(bool both_charts) -> void {
  (void)cooperative_pointpair_jacobian();
  (void)absolute_translator_jacobian(Chart::decoupled);
  if (both_charts) (void)absolute_translator_jacobian(Chart::screw);
}

#if defined(CONGA_PRECOMPILED)
// The workspaces of the Panda rig (7 + 7) and of 6 + 6 and 7 + 6 arms, compiled once in
// conga::precompiled (src/precompiled/dual_arm.cpp): about a third of a dual-arm program's
// compile time (docs/benchmarks.md, compile time).
extern template class DualArmWorkspace<double, 7, 7>;
extern template class DualArmWorkspace<double, 6, 6>;
extern template class DualArmWorkspace<double, 7, 6>;
#endif

}  // namespace conga::cdts
