// conga's own dual-Panda + plate plant (include/conga/sim/rigid_plate_plant.hpp; the model and
// the integrator are derived in docs/math/plant.md). Compiled once here: the step instantiates the
// Panda's kinematics and dynamics, which a program using the plant no longer compiles itself.
#include "conga/sim/rigid_plate_plant.hpp"

#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "conga/algebra/eigen.hpp"
#include "conga/dynamics/cholesky.hpp"
#include "conga/dynamics/crba.hpp"
#include "conga/dynamics/data.hpp"
#include "conga/dynamics/energy.hpp"
#include "conga/dynamics/forward_dynamics.hpp"
#include "conga/dynamics/franka_panda_friction.hpp"
#include "conga/dynamics/from_chain.hpp"
#include "conga/dynamics/model.hpp"
#include "conga/dynamics/rnea.hpp"
#include "conga/kinematics/chain.hpp"
#include "conga/robots/dual_panda_rig.hpp"

namespace conga::sim {

namespace {

/// Rotation vector θ (axis · angle, angle in [0, π]) of a unit quaternion.
Eigen::Vector3d rotation_vector(const Eigen::Quaterniond& q) {
  const double sign = q.w() < 0.0 ? -1.0 : 1.0;
  const Eigen::Vector3d v = sign * q.vec();
  const double s = v.norm();
  const double w = sign * q.w();
  if (s < 1e-12) return 2.0 * v;  // angle/sin(angle/2) → 2
  return (2.0 * std::atan2(s, w) / s) * v;
}

/// The unit quaternion exp(θ/2): rotation by |θ| about θ/|θ|.
Eigen::Quaterniond quaternion_exp(const Eigen::Vector3d& theta) {
  const double angle = theta.norm();
  if (angle < 1e-12) {
    Eigen::Quaterniond q(1.0, 0.5 * theta.x(), 0.5 * theta.y(), 0.5 * theta.z());
    return q.normalized();
  }
  const double s = std::sin(0.5 * angle) / angle;
  return Eigen::Quaterniond(std::cos(0.5 * angle), s * theta.x(), s * theta.y(), s * theta.z());
}

Eigen::Matrix3d skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d S;
  S << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return S;
}

/// d τ_f / d q̇ of the sigmoid friction model (the linear model's viscous term otherwise).
Vector7d friction_slope(const dynamics::JointFriction<double, 7>& f, const Vector7d& qd) {
  Vector7d slope = Vector7d::Zero();
  if (f.model == dynamics::FrictionModel::sigmoid) {
    for (int j = 0; j < 7; ++j) {
      const double e = std::exp(-f.phi2[j] * (qd[j] + f.phi3[j]));
      slope[j] = f.phi1[j] * f.phi2[j] * e / ((1.0 + e) * (1.0 + e));
    }
  } else if (f.model == dynamics::FrictionModel::linear) {
    slope = f.viscous.cwiseMax(0.0);
  }
  return slope;
}

/// A standard normal deviate by the Box–Muller transform on std::mt19937_64 (whose sequence the
/// standard fixes), so a seed gives the same numbers with every standard library.
class GaussianSource {
 public:
  void seed(std::uint64_t s) {
    engine_.seed(s);
    has_spare_ = false;
  }
  double next() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    // u1 in (0, 1] (so log(u1) is finite), u2 in [0, 1), both with 53 random bits.
    const double u1 = (static_cast<double>(engine_() >> 11) + 1.0) * 0x1.0p-53;
    const double u2 = static_cast<double>(engine_() >> 11) * 0x1.0p-53;
    const double r = std::sqrt(-2.0 * std::log(u1));
    const double a = 2.0 * 3.141592653589793 * u2;
    spare_ = r * std::sin(a);
    has_spare_ = true;
    return r * std::cos(a);
  }

 private:
  std::mt19937_64 engine_{1};
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace

std::array<Vector6d, 2> plate_load_wrenches(const Eigen::Vector3d& plate_center,
                                            double plate_mass,
                                            const Eigen::Vector3d& gravity,
                                            const std::array<Eigen::Vector3d, 2>& hand_positions,
                                            const GraspParameters& grasp,
                                            std::array<bool, 2> active) {
  Eigen::Matrix<double, 6, 6> K = Eigen::Matrix<double, 6, 6>::Zero();
  K.diagonal() << grasp.translational_stiffness, grasp.translational_stiffness,
      grasp.translational_stiffness, grasp.rotational_stiffness, grasp.rotational_stiffness,
      grasp.rotational_stiffness;
  std::array<Eigen::Matrix<double, 6, 6>, 2> A;
  Eigen::Matrix<double, 6, 6> S = Eigen::Matrix<double, 6, 6>::Zero();
  for (int i = 0; i < 2; ++i) {
    A[i].setIdentity();
    A[i].topRightCorner<3, 3>() = -skew(hand_positions[i] - plate_center);
    if (active[i]) S += A[i].transpose().lazyProduct(K.lazyProduct(A[i]));
  }
  std::array<Vector6d, 2> out{Vector6d::Zero(), Vector6d::Zero()};
  if (!active[0] && !active[1]) return out;
  Vector6d weight = Vector6d::Zero();
  weight.head<3>() = plate_mass * gravity;
  // Plate displaced by δ with the hands held: grasp i's spring reads s_i = −A_i δ and pulls the
  // hand with w_i = K A_i δ; the plate is in equilibrium when Σ A_iᵀ w_i = its weight.
  Eigen::Matrix<double, 6, 6> L;
  Vector6d inverse_diagonal;
  if (!dynamics::cholesky_factor(S, L, inverse_diagonal)) return out;  // zero stiffness
  Vector6d delta = weight;
  dynamics::cholesky_solve_in_place(L, inverse_diagonal, delta);
  for (int i = 0; i < 2; ++i)
    if (active[i]) out[i] = K.lazyProduct(A[i].lazyProduct(delta));
  return out;
}

struct RigidPlatePlant::State {
 public:
  State(const RigidPlatePlantOptions& options, const Rig& rig)
      : options_(options),
        arms_{rig.arm1, rig.arm2},
        models_{dynamics::model_from_chain(rig.arm1), dynamics::model_from_chain(rig.arm2)},
        data_{dynamics::Data<double, 7>(models_[0]), dynamics::Data<double, 7>(models_[1])} {
    if (const std::string p = options_.problem(); !p.empty())
      throw std::invalid_argument("conga::sim::RigidPlatePlant: " + p);
    for (int i = 0; i < 2; ++i) {
      models_[i].set_gravity(options_.gravity);
      lower_.segment<7>(7 * i) = arms_[i].lower_limits();
      upper_.segment<7>(7 * i) = arms_[i].upper_limits();
      velocity_limit_.segment<7>(7 * i) = arms_[i].velocity_limits();
      effort_limit_.segment<7>(7 * i) = arms_[i].effort_limits();
    }
    friction_ = dynamics::franka_panda_friction<double>(options_.friction);
    plate_inertia_body_ = options_.plate.inertia();
    stiffness_ << Eigen::Vector3d::Constant(options_.grasp.translational_stiffness),
        Eigen::Vector3d::Constant(options_.grasp.rotational_stiffness);
    damping_ << Eigen::Vector3d::Constant(options_.grasp.translational_damping),
        Eigen::Vector3d::Constant(options_.grasp.rotational_damping);
    disturbances_.reserve(16);
    q_.setZero();
    qd_.setZero();
    measured_q_.setZero();
    measured_qd_.setZero();
    tau_.setZero();
  }

  // ---- Plant ---------------------------------------------------------------------------------
  PlantStatus reset(const DualVector& q, const DualVector& qd) {
    if (!q.allFinite() || !qd.allFinite()) return status_ = PlantStatus::non_finite_state;
    if ((q.array() < lower_.array()).any() || (q.array() > upper_.array()).any() ||
        (qd.array().abs() > velocity_limit_.array()).any())
      return status_ = PlantStatus::out_of_limits;
    q_ = q;
    qd_ = qd;
    tau_.setZero();
    step_count_ = 0;
    counters_ = {};
    grasp_active_ = {options_.with_plate, options_.with_plate};
    update_kinematics();
    place_plate();
    noise_.seed(options_.noise_seed);
    measure();
    was_reset_ = true;
    return status_ = PlantStatus::ok;
  }

  PlantStatus step(const DualVector& tau_commanded) {
    if (!was_reset_) return status_ = PlantStatus::not_reset;
    if (status_ == PlantStatus::diverged || status_ == PlantStatus::non_finite_state)
      return status_;
    if (!tau_commanded.allFinite()) return status_ = PlantStatus::non_finite_input;
    tau_ = tau_commanded;
    if (options_.enforce_joint_limits) {
      tau_ = tau_.cwiseMin(effort_limit_).cwiseMax(-effort_limit_);
      if (tau_ != tau_commanded) ++counters_.saturated_steps;
    }
    collect_disturbances();
    const double h = options_.time_step / options_.substeps;
    bool hit_position = false, hit_velocity = false;
    for (int s = 0; s < options_.substeps; ++s) {
      bool ok = true;
      try {
        ok = options_.integrator == Integrator::linearly_implicit_euler ? implicit_velocities(h)
                                                                        : explicit_velocities(h);
      } catch (...) {  // the dynamics only throw for non-finite input, which is checked above
        ok = false;
      }
      if (!ok) return status_ = PlantStatus::non_finite_state;
      advance_positions(h, hit_position, hit_velocity);
      update_kinematics();
    }
    ++step_count_;
    ++counters_.steps;
    if (hit_position) ++counters_.position_limit_steps;
    if (hit_velocity) ++counters_.velocity_limit_steps;
    measure();
    return status_ = classify_state();
  }

  [[nodiscard]] PlantStatus status() const { return status_; }
  [[nodiscard]] double time_step() const { return options_.time_step; }
  [[nodiscard]] double time() const {
    return static_cast<double>(step_count_) * options_.time_step;
  }
  [[nodiscard]] const DualVector& q() const { return q_; }
  [[nodiscard]] const DualVector& qd() const { return qd_; }
  [[nodiscard]] const DualVector& measured_q() const { return measured_q_; }
  [[nodiscard]] const DualVector& measured_qd() const { return measured_qd_; }
  [[nodiscard]] const DualVector& applied_torque() const { return tau_; }

  [[nodiscard]] Pose plate_pose() const { return {plate_position_, plate_orientation_}; }
  [[nodiscard]] Pose hand_pose(int i) const {
    const auto k = index(i);
    return {hand_position_[k], hand_orientation_[k]};
  }
  [[nodiscard]] GraspError grasp_error(int i) const {
    const auto k = index(i);
    if (!options_.with_plate) return {};
    return {grasp_translation_[k].norm(), grasp_rotation_[k].norm()};
  }

  void add_disturbance(const Disturbance& d) {
    if (!d.force.allFinite() || !d.moment.allFinite() || !std::isfinite(d.start) ||
        !std::isfinite(d.duration) || d.duration < 0.0)
      throw std::invalid_argument(
          "conga::sim::RigidPlatePlant::add_disturbance: non-finite wrench or window, or negative "
          "duration");
    Scheduled s;
    s.target = d.target;
    s.first_step = std::llround(d.start / options_.time_step);
    s.end_step = std::llround((d.start + d.duration) / options_.time_step);
    s.wrench << d.force, d.moment;
    disturbances_.push_back(s);
  }
  void clear_disturbances() { disturbances_.clear(); }

  [[nodiscard]] const PlantCounters& counters() const { return counters_; }

  // ---- beyond the interface --------------------------------------------------------------------
  [[nodiscard]] const RigidPlatePlantOptions& options() const noexcept { return options_; }
  [[nodiscard]] const Chain<double, 7>& arm(int i) const { return arms_[index(i)]; }
  [[nodiscard]] const dynamics::Model<double, 7>& model(int i) const { return models_[index(i)]; }
  /// Is grasp i still holding the plate?
  [[nodiscard]] bool grasp_active(int i) const { return grasp_active_[index(i)]; }
  /// Plate velocity of the centre of mass and angular velocity, world axes.
  [[nodiscard]] const Eigen::Vector3d& plate_velocity() const noexcept { return plate_velocity_; }
  [[nodiscard]] const Eigen::Vector3d& plate_angular_velocity() const noexcept {
    return plate_angular_velocity_;
  }
  /// Grasp i's spring deflection s_i = [e_i; θ_i] (world axes) [m, rad].
  [[nodiscard]] Vector6d grasp_deflection(int i) const {
    const auto k = index(i);
    Vector6d s;
    s << grasp_translation_[k], grasp_rotation_[k];
    return s;
  }
  /// Hand i's frame in the plate frame (its grasp frame), fixed at reset.
  [[nodiscard]] Pose grasp_offset(int i) const {
    const auto k = index(i);
    return {grasp_offset_position_[k], grasp_offset_orientation_[k]};
  }
  /// The wrench the plate exerts on hand i now through the grasp, −K s_i − D ξ_i (world-aligned,
  /// at the hand's origin; zero once the grasp is lost).
  [[nodiscard]] Vector6d grasp_wrench(int i) const {
    const auto k = index(i);
    if (!grasp_active_[k]) return Vector6d::Zero();
    return -(stiffness_.cwiseProduct(grasp_deflection(i)) +
             damping_.cwiseProduct(relative_twist(k)));
  }
  /// plate_load_wrenches() for the current plate and hand positions.
  [[nodiscard]] std::array<Vector6d, 2> load_wrenches() const {
    return plate_load_wrenches(plate_position_, options_.plate.mass, options_.gravity,
                               hand_position_, options_.grasp, grasp_active_);
  }
  /// The angle between the plate's normal (its z axis) and world z [rad].
  [[nodiscard]] double plate_tilt() const {
    const Eigen::Vector3d n = plate_orientation_ * Eigen::Vector3d::UnitZ();
    return std::atan2(n.head<2>().norm(), n.z());
  }
  /// Total energy of the current state (uses the dynamics workspaces as scratch).
  [[nodiscard]] PlantEnergy energy() {
    PlantEnergy E;
    for (std::size_t i = 0; i < 2; ++i) {
      const Vector7d qi = q_.segment<7>(7 * static_cast<Eigen::Index>(i));
      const Vector7d qdi = qd_.segment<7>(7 * static_cast<Eigen::Index>(i));
      E.arms_kinetic += dynamics::kinetic_energy(models_[i], data_[i], qi, qdi);
      E.arms_potential += dynamics::potential_energy(models_[i], data_[i], qi);
    }
    if (options_.with_plate) {
      const Eigen::Matrix3d R = plate_orientation_.toRotationMatrix();
      E.plate_kinetic = 0.5 * options_.plate.mass * plate_velocity_.squaredNorm() +
                        0.5 * plate_angular_velocity_.dot(R * plate_inertia_body_ * R.transpose() *
                                                          plate_angular_velocity_);
      E.plate_potential = -options_.plate.mass * options_.gravity.dot(plate_position_);
      for (std::size_t i = 0; i < 2; ++i)
        if (grasp_active_[i]) {
          const Vector6d s = grasp_deflection(static_cast<int>(i));
          E.grasp_potential += 0.5 * s.dot(stiffness_.cwiseProduct(s));
        }
    }
    return E;
  }

 private:
  struct Scheduled {
    DisturbanceTarget target = DisturbanceTarget::plate;
    long long first_step = 0;
    long long end_step = 0;
    Vector6d wrench = Vector6d::Zero();
  };
  using Matrix20 = Eigen::Matrix<double, 20, 20>;
  using Vector20 = Eigen::Matrix<double, 20, 1>;

  static std::size_t index(int i) {
    if (i != 0 && i != 1)
      throw std::out_of_range("conga::sim::RigidPlatePlant: hand index must be 0 or 1");
    return static_cast<std::size_t>(i);
  }

  /// Hand frames and geometric Jacobians at q_, then the grasp deflections.
  void update_kinematics() {
    const KinematicsRequest request{false, false, true, JacobianFrame::world_aligned};
    for (std::size_t i = 0; i < 2; ++i) {
      arms_[i].evaluate(q_.segment<7>(7 * static_cast<Eigen::Index>(i)), kinematics_[i], request);
      const Motor<double>& M = kinematics_[i].end_effector;
      hand_position_[i] = translation_vector(M);
      hand_orientation_[i] = to_quaternion(M).normalized();
    }
    update_grasp_deflections();
  }

  void update_grasp_deflections() {
    const Eigen::Matrix3d R = plate_orientation_.toRotationMatrix();
    for (std::size_t i = 0; i < 2; ++i) {
      grasp_position_[i] = plate_position_ + R * grasp_offset_position_[i];
      grasp_translation_[i] = hand_position_[i] - grasp_position_[i];
      const Eigen::Quaterniond grasp = plate_orientation_ * grasp_offset_orientation_[i];
      grasp_rotation_[i] = rotation_vector(hand_orientation_[i] * grasp.conjugate());
      // G_i's plate block: the twist of the plate point under the hand, [v − r × ω; ω].
      plate_to_point_[i].setIdentity();
      plate_to_point_[i].topRightCorner<3, 3>() = -skew(hand_position_[i] - plate_position_);
    }
  }

  /// The plate at rest, level, centred between the hands, x from hand 1 to hand 2 (horizontal
  /// part); grasp frames = the hands' frames now, so both grasps are unstrained.
  void place_plate() {
    plate_position_ = 0.5 * (hand_position_[0] + hand_position_[1]);
    Eigen::Vector3d x = hand_position_[1] - hand_position_[0];
    x.z() = 0.0;
    if (x.norm() < 1e-9) x = Eigen::Vector3d::UnitX();
    x.normalize();
    const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
    Eigen::Matrix3d R;
    R << x, z.cross(x), z;
    plate_orientation_ = Eigen::Quaterniond(R).normalized();
    plate_velocity_.setZero();
    plate_angular_velocity_.setZero();
    for (std::size_t i = 0; i < 2; ++i) {
      grasp_offset_position_[i] = R.transpose() * (hand_position_[i] - plate_position_);
      grasp_offset_orientation_[i] =
          (plate_orientation_.conjugate() * hand_orientation_[i]).normalized();
    }
    update_grasp_deflections();
  }

  /// The disturbance wrenches active during the coming step.
  void collect_disturbances() {
    for (auto& w : disturbance_) w.setZero();
    const auto k = static_cast<long long>(step_count_);
    for (const Scheduled& d : disturbances_)
      if (k >= d.first_step && k < d.end_step)
        disturbance_[static_cast<std::size_t>(d.target)] += d.wrench;
  }

  /// Relative twist ξ_i = J_i q̇_i − A_i V_P of grasp i at the current state.
  [[nodiscard]] Vector6d relative_twist(std::size_t i) const {
    Vector6d V;
    V << plate_velocity_, plate_angular_velocity_;
    return kinematics_[i].J_twist_q * qd_.segment<7>(7 * static_cast<Eigen::Index>(i)) -
           plate_to_point_[i] * V;
  }

  /// Plate bias: gravity and the gyroscopic moment −ω × (I ω), world axes; I in world axes.
  void plate_terms(Eigen::Matrix3d& inertia_world, Vector6d& force) const {
    const Eigen::Matrix3d R = plate_orientation_.toRotationMatrix();
    inertia_world = R.lazyProduct(plate_inertia_body_.diagonal().asDiagonal() * R.transpose());
    force.head<3>() = options_.plate.mass * options_.gravity;
    force.tail<3>() = -plate_angular_velocity_.cross(inertia_world * plate_angular_velocity_);
    force += disturbance_[2];
  }

  /// v⁺ from (M + h D̄ + h² K̄) v⁺ = M v + h (f − G̃ᵀ K s) — see docs/math/plant.md §3.
  bool implicit_velocities(double h) {
    // Written as index loops over A_ and b_: the same arithmetic as the block expressions, at a
    // fraction of their compile time (every distinct Eigen block shape is a new instantiation).
    A_.setZero();
    b_.setZero();
    for (std::size_t i = 0; i < 2; ++i) {
      const int o = 7 * static_cast<int>(i);
      const Vector7d qi = q_.segment<7>(o);
      const Vector7d qdi = qd_.segment<7>(o);
      const Eigen::Matrix<double, 7, 7>& M = dynamics::mass_matrix(models_[i], data_[i], qi);
      for (int r = 0; r < 7; ++r)
        for (int c = 0; c < 7; ++c) A_(o + r, o + c) = M(r, c);
      Vector7d force =
          tau_.segment<7>(o) - dynamics::nonlinear_effects(models_[i], data_[i], qi, qdi);
      const Eigen::Matrix<double, 6, 7>& J = kinematics_[i].J_twist_q;
      for (int r = 0; r < 7; ++r)
        for (int k = 0; k < 6; ++k) force[r] += J(k, r) * disturbance_[i][k];
      if (friction_.model != dynamics::FrictionModel::none) {
        // τ_f(q̇⁺) ≈ τ_f(q̇) + τ_f'(q̇)(q̇⁺ − q̇): the slope goes to the left-hand side.
        const Vector7d slope = friction_slope(friction_, qdi);
        dynamics::add_friction_torque(friction_, qdi, -1.0, force);
        for (int r = 0; r < 7; ++r) {
          force[r] += slope[r] * qdi[r];
          A_(o + r, o + r) += h * slope[r];
        }
      }
      for (int r = 0; r < 7; ++r) {
        double momentum = 0.0;
        for (int c = 0; c < 7; ++c) momentum += A_(o + r, o + c) * qdi[c];
        b_[o + r] = momentum + h * force[r];
      }
    }
    if (options_.with_plate) {
      Eigen::Matrix3d inertia_world;
      Vector6d force;
      plate_terms(inertia_world, force);
      const double m = options_.plate.mass;
      for (int r = 0; r < 3; ++r) {
        A_(14 + r, 14 + r) = m;
        b_[14 + r] = m * plate_velocity_[r] + h * force[r];
        double momentum = 0.0;
        for (int c = 0; c < 3; ++c) {
          A_(17 + r, 17 + c) = inertia_world(r, c);
          momentum += inertia_world(r, c) * plate_angular_velocity_[c];
        }
        b_[17 + r] = momentum + h * force[3 + r];
      }
      const Vector6d c = h * h * stiffness_ + h * damping_;  // h (h K + D), diagonal
      for (std::size_t i = 0; i < 2; ++i) {
        if (!grasp_active_[i]) continue;
        const int o = 7 * static_cast<int>(i);
        // G_i = [J_i at arm i, −P_i at the plate] (P_i = plate_to_point_); A += Gᵀ C G and
        // b −= h Gᵀ K s.
        const Eigen::Matrix<double, 6, 7>& J = kinematics_[i].J_twist_q;
        const Eigen::Matrix<double, 6, 6>& P = plate_to_point_[i];
        const Vector6d ks = h * stiffness_.cwiseProduct(grasp_deflection(static_cast<int>(i)));
        for (int r = 0; r < 7; ++r) {
          for (int col = 0; col < 7; ++col) {
            double x = 0.0;
            for (int k = 0; k < 6; ++k) x += J(k, r) * c[k] * J(k, col);
            A_(o + r, o + col) += x;
          }
          for (int col = 0; col < 6; ++col) {
            double x = 0.0;
            for (int k = 0; k < 6; ++k) x -= J(k, r) * c[k] * P(k, col);
            A_(o + r, 14 + col) += x;
            A_(14 + col, o + r) += x;
          }
          double y = 0.0;
          for (int k = 0; k < 6; ++k) y += J(k, r) * ks[k];
          b_[o + r] -= y;
        }
        for (int r = 0; r < 6; ++r) {
          for (int col = 0; col < 6; ++col) {
            double x = 0.0;
            for (int k = 0; k < 6; ++k) x += P(k, r) * c[k] * P(k, col);
            A_(14 + r, 14 + col) += x;
          }
          double y = 0.0;
          for (int k = 0; k < 6; ++k) y += P(k, r) * ks[k];
          b_[14 + r] += y;
        }
      }
    } else {
      for (int r = 14; r < 20; ++r) A_(r, r) = 1.0;  // no plate: its velocity stays 0
    }
    if (!dynamics::cholesky_factor(A_, factor_, factor_inverse_diagonal_)) return false;
    dynamics::cholesky_solve_in_place(factor_, factor_inverse_diagonal_, b_);
    if (!b_.allFinite()) return false;
    qd_ = b_.head<14>();
    plate_velocity_ = b_.segment<3>(14);
    plate_angular_velocity_ = b_.segment<3>(17);
    return true;
  }

  /// Symplectic Euler with explicit grasp wrenches, passed to dynamics::forward_dynamics as the
  /// arms' external wrenches.
  bool explicit_velocities(double h) {
    std::array<Vector6d, 2> on_hand{Vector6d::Zero(), Vector6d::Zero()};
    for (std::size_t i = 0; i < 2; ++i)
      if (options_.with_plate) on_hand[i] = grasp_wrench(static_cast<int>(i));
    Vector6d plate_force = Vector6d::Zero();
    Eigen::Matrix3d inertia_world = Eigen::Matrix3d::Identity();
    if (options_.with_plate) {
      plate_terms(inertia_world, plate_force);
      for (std::size_t i = 0; i < 2; ++i)
        plate_force -= plate_to_point_[i].transpose() * on_hand[i];
    }
    for (std::size_t i = 0; i < 2; ++i) {
      const auto o = static_cast<Eigen::Index>(7 * i);
      const Vector7d qi = q_.segment<7>(o);
      const Vector7d qdi = qd_.segment<7>(o);
      const Vector7d taui = tau_.segment<7>(o);
      const dynamics::ExternalWrench<double> wrench{on_hand[i] + disturbance_[i],
                                                    dynamics::WrenchFrame::world_aligned};
      const Vector7d qdd =
          friction_.model == dynamics::FrictionModel::none
              ? dynamics::forward_dynamics(models_[i], data_[i], qi, qdi, taui, &wrench)
              : dynamics::forward_dynamics(models_[i], data_[i], qi, qdi, taui, friction_, &wrench);
      qd_.segment<7>(o) += h * qdd;
    }
    if (options_.with_plate) {
      plate_velocity_ += (h / options_.plate.mass) * plate_force.head<3>();
      // I_world⁻¹ = R I_body⁻¹ Rᵀ with I_body diagonal.
      const Eigen::Matrix3d R = plate_orientation_.toRotationMatrix();
      plate_angular_velocity_ +=
          h * (R * plate_inertia_body_.diagonal().cwiseInverse().asDiagonal() *
               (R.transpose() * plate_force.tail<3>()));
    }
    return qd_.allFinite() && plate_velocity_.allFinite() && plate_angular_velocity_.allFinite();
  }

  /// q⁺ = q + h q̇⁺ with the velocity clamp and the inelastic position stops; plate pose by the
  /// exact exponential of its angular velocity.
  void advance_positions(double h, bool& hit_position, bool& hit_velocity) {
    if (options_.enforce_joint_limits) {
      for (int j = 0; j < dual_arm_dof; ++j) {
        if (qd_[j] > velocity_limit_[j]) {
          qd_[j] = velocity_limit_[j];
          hit_velocity = true;
        } else if (qd_[j] < -velocity_limit_[j]) {
          qd_[j] = -velocity_limit_[j];
          hit_velocity = true;
        }
      }
    }
    q_ += h * qd_;
    if (options_.enforce_joint_limits) {
      for (int j = 0; j < dual_arm_dof; ++j) {
        if (q_[j] > upper_[j]) {
          q_[j] = upper_[j];
          if (qd_[j] > 0.0) qd_[j] = 0.0;
          hit_position = true;
        } else if (q_[j] < lower_[j]) {
          q_[j] = lower_[j];
          if (qd_[j] < 0.0) qd_[j] = 0.0;
          hit_position = true;
        }
      }
    }
    if (options_.with_plate) {
      plate_position_ += h * plate_velocity_;
      plate_orientation_ =
          (quaternion_exp(h * plate_angular_velocity_) * plate_orientation_).normalized();
    }
  }

  void measure() {
    measured_q_ = q_;
    measured_qd_ = qd_;
    if (options_.position_noise_std > 0.0)
      for (int j = 0; j < dual_arm_dof; ++j)
        measured_q_[j] += options_.position_noise_std * noise_.next();
    if (options_.velocity_noise_std > 0.0)
      for (int j = 0; j < dual_arm_dof; ++j)
        measured_qd_[j] += options_.velocity_noise_std * noise_.next();
  }

  /// After a step: non-finite → non_finite_state, outside the sane range → diverged, a grasp
  /// beyond its break threshold is released → grasp_lost.
  PlantStatus classify_state() {
    const bool finite = q_.allFinite() && qd_.allFinite() && plate_position_.allFinite() &&
                        plate_velocity_.allFinite() && plate_angular_velocity_.allFinite() &&
                        plate_orientation_.coeffs().allFinite();
    if (!finite) return PlantStatus::non_finite_state;
    const DivergenceLimits& d = options_.divergence;
    if (qd_.cwiseAbs().maxCoeff() > d.max_joint_speed) return PlantStatus::diverged;
    if (options_.with_plate && (plate_velocity_.norm() > d.max_plate_speed ||
                                plate_angular_velocity_.norm() > d.max_plate_angular_speed ||
                                plate_position_.norm() > d.max_plate_distance))
      return PlantStatus::diverged;
    bool lost = false;
    for (std::size_t i = 0; i < 2; ++i) {
      if (grasp_active_[i] && (grasp_translation_[i].norm() > options_.grasp.break_translation ||
                               grasp_rotation_[i].norm() > options_.grasp.break_rotation))
        grasp_active_[i] = false;
      lost = lost || (options_.with_plate && !grasp_active_[i]);
    }
    return lost ? PlantStatus::grasp_lost : PlantStatus::ok;
  }

  RigidPlatePlantOptions options_;
  std::array<Chain<double, 7>, 2> arms_;
  std::array<dynamics::Model<double, 7>, 2> models_;
  std::array<dynamics::Data<double, 7>, 2> data_;
  std::array<Chain<double, 7>::Workspace, 2> kinematics_{};
  dynamics::JointFriction<double, 7> friction_;
  DualVector lower_, upper_, velocity_limit_, effort_limit_;
  Eigen::Matrix3d plate_inertia_body_;
  Vector6d stiffness_, damping_;

  // state
  DualVector q_, qd_, measured_q_, measured_qd_, tau_;
  Eigen::Vector3d plate_position_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond plate_orientation_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d plate_velocity_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d plate_angular_velocity_ = Eigen::Vector3d::Zero();
  std::array<Eigen::Vector3d, 2> grasp_offset_position_{Eigen::Vector3d::Zero(),
                                                        Eigen::Vector3d::Zero()};
  std::array<Eigen::Quaterniond, 2> grasp_offset_orientation_{Eigen::Quaterniond::Identity(),
                                                              Eigen::Quaterniond::Identity()};
  std::array<bool, 2> grasp_active_{false, false};
  unsigned long long step_count_ = 0;
  bool was_reset_ = false;
  PlantStatus status_ = PlantStatus::not_reset;
  PlantCounters counters_;
  GaussianSource noise_;

  // derived from the state (update_kinematics)
  std::array<Eigen::Vector3d, 2> hand_position_{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  std::array<Eigen::Quaterniond, 2> hand_orientation_{Eigen::Quaterniond::Identity(),
                                                      Eigen::Quaterniond::Identity()};
  std::array<Eigen::Vector3d, 2> grasp_position_{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  std::array<Eigen::Vector3d, 2> grasp_translation_{Eigen::Vector3d::Zero(),
                                                    Eigen::Vector3d::Zero()};
  std::array<Eigen::Vector3d, 2> grasp_rotation_{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  std::array<Eigen::Matrix<double, 6, 6>, 2> plate_to_point_{
      Eigen::Matrix<double, 6, 6>::Identity(), Eigen::Matrix<double, 6, 6>::Identity()};

  // disturbances and step scratch
  std::vector<Scheduled> disturbances_;
  std::array<Vector6d, 3> disturbance_{Vector6d::Zero(), Vector6d::Zero(), Vector6d::Zero()};
  Matrix20 A_;
  Vector20 b_;
  Matrix20 factor_;
  Vector20 factor_inverse_diagonal_;
};

RigidPlatePlant::RigidPlatePlant(const RigidPlatePlantOptions& options)
    : RigidPlatePlant(options, robots::dual_panda_rig<double>()) {}
RigidPlatePlant::RigidPlatePlant(const RigidPlatePlantOptions& options, const Rig& rig)
    : state_(std::make_unique<State>(options, rig)) {}
RigidPlatePlant::~RigidPlatePlant() = default;

PlantStatus RigidPlatePlant::reset(const DualVector& q, const DualVector& qd) {
  return state_->reset(q, qd);
}
PlantStatus RigidPlatePlant::step(const DualVector& tau) {
  return state_->step(tau);
}
PlantStatus RigidPlatePlant::status() const {
  return state_->status();
}
double RigidPlatePlant::time_step() const {
  return state_->time_step();
}
double RigidPlatePlant::time() const {
  return state_->time();
}
const DualVector& RigidPlatePlant::q() const {
  return state_->q();
}
const DualVector& RigidPlatePlant::qd() const {
  return state_->qd();
}
const DualVector& RigidPlatePlant::measured_q() const {
  return state_->measured_q();
}
const DualVector& RigidPlatePlant::measured_qd() const {
  return state_->measured_qd();
}
const DualVector& RigidPlatePlant::applied_torque() const {
  return state_->applied_torque();
}
Pose RigidPlatePlant::plate_pose() const {
  return state_->plate_pose();
}
Pose RigidPlatePlant::hand_pose(int i) const {
  return state_->hand_pose(i);
}
GraspError RigidPlatePlant::grasp_error(int i) const {
  return state_->grasp_error(i);
}
void RigidPlatePlant::add_disturbance(const Disturbance& d) {
  state_->add_disturbance(d);
}
void RigidPlatePlant::clear_disturbances() {
  state_->clear_disturbances();
}
const PlantCounters& RigidPlatePlant::counters() const {
  return state_->counters();
}
const RigidPlatePlantOptions& RigidPlatePlant::options() const noexcept {
  return state_->options();
}
const Chain<double, 7>& RigidPlatePlant::arm(int i) const {
  return state_->arm(i);
}
const dynamics::Model<double, 7>& RigidPlatePlant::model(int i) const {
  return state_->model(i);
}
bool RigidPlatePlant::grasp_active(int i) const {
  return state_->grasp_active(i);
}
const Eigen::Vector3d& RigidPlatePlant::plate_velocity() const noexcept {
  return state_->plate_velocity();
}
const Eigen::Vector3d& RigidPlatePlant::plate_angular_velocity() const noexcept {
  return state_->plate_angular_velocity();
}
Vector6d RigidPlatePlant::grasp_deflection(int i) const {
  return state_->grasp_deflection(i);
}
Pose RigidPlatePlant::grasp_offset(int i) const {
  return state_->grasp_offset(i);
}
Vector6d RigidPlatePlant::grasp_wrench(int i) const {
  return state_->grasp_wrench(i);
}
std::array<Vector6d, 2> RigidPlatePlant::load_wrenches() const {
  return state_->load_wrenches();
}
double RigidPlatePlant::plate_tilt() const {
  return state_->plate_tilt();
}
PlantEnergy RigidPlatePlant::energy() {
  return state_->energy();
}

}  // namespace conga::sim
