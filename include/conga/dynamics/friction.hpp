#pragma once
/// Joint friction, kept apart from the rigid-body terms and off by default.
///
/// Sign convention: τ_f(q̇) is the torque the motor spends on friction, so the torque a motor must
/// command is τ_motor = rnea(q, q̇, q̈) + τ_f(q̇) and friction opposes motion (τ_f has the sign of
/// q̇). Two models, both from Gaz et al., RA-L 2019 (coefficients in franka_panda_friction.hpp):
///  - sigmoid (their Table I):  τ_f,j = φ1/(1 + e^(−φ2 (q̇_j + φ3))) − φ1/(1 + e^(−φ2 φ3)),
///    smooth and exactly 0 at q̇ = 0 — the one to simulate with;
///  - linear (their Table III): τ_f,j = f_v q̇_j + f_c sign(q̇_j) + f_o, with sign(0) = 0; the
///    offset f_o acts even at rest (it is a fitted constant torque, not friction proper) and the
///    sign() step makes it unsuitable for fixed-step integration near q̇ = 0.
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "conga/dynamics/types.hpp"

namespace conga::dynamics {

enum class FrictionModel : std::uint8_t { none, sigmoid, linear };

/// Coefficients of one friction model for all N joints. Only the vectors of the selected model
/// are read; they must have one entry per joint.
template <class T, int N = Eigen::Dynamic>
struct JointFriction {
  FrictionModel model = FrictionModel::none;
  JointVector<T, N> phi1;     ///< sigmoid amplitude φ1 [N·m]
  JointVector<T, N> phi2;     ///< sigmoid steepness φ2 [s/rad]
  JointVector<T, N> phi3;     ///< sigmoid velocity shift φ3 [rad/s]
  JointVector<T, N> viscous;  ///< f_v [N·m·s/rad]
  JointVector<T, N> coulomb;  ///< f_c [N·m]
  JointVector<T, N> offset;   ///< f_o [N·m]
};

namespace detail {

/// The selected model's coefficient vectors have n entries each (none are read for `none`).
template <class T, int N>
[[nodiscard]] inline const char* friction_size_mismatch(const JointFriction<T, N>& f,
                                                        Eigen::Index n) noexcept {
  const auto bad = [n](const JointVector<T, N>& c) { return c.size() != n; };
  switch (f.model) {
    case FrictionModel::none:
      return nullptr;
    case FrictionModel::sigmoid:
      return bad(f.phi1) ? "phi1" : bad(f.phi2) ? "phi2" : bad(f.phi3) ? "phi3" : nullptr;
    case FrictionModel::linear:
      return bad(f.viscous)   ? "viscous"
             : bad(f.coulomb) ? "coulomb"
             : bad(f.offset)  ? "offset"
                              : nullptr;
  }
  return nullptr;
}

/// out += scale · τ_f(q̇) with every size already checked. out may be q̇ itself (entry-wise).
template <class T, int N, class Qd, class Out>
inline void add_friction_unchecked(const JointFriction<T, N>& friction,
                                   const Qd& qd,
                                   const T& scale,
                                   Out& out) {
  using std::exp;
  const Eigen::Index n = qd.size();
  switch (friction.model) {
    case FrictionModel::none:
      return;
    case FrictionModel::sigmoid:
      for (Eigen::Index j = 0; j < n; ++j) {
        const T& p1 = friction.phi1[j];
        const T& p2 = friction.phi2[j];
        const T& p3 = friction.phi3[j];
        const T v = qd[j];
        out[j] += scale * (p1 / (T(1) + exp(-p2 * (v + p3))) - p1 / (T(1) + exp(-p2 * p3)));
      }
      return;
    case FrictionModel::linear:
      for (Eigen::Index j = 0; j < n; ++j) {
        const T v = qd[j];
        const T sign = v > T(0) ? T(1) : (v < T(0) ? T(-1) : T(0));
        out[j] +=
            scale * (friction.viscous[j] * v + friction.coulomb[j] * sign + friction.offset[j]);
      }
      return;
  }
}

template <class T, int N, class Dqd>
inline void check_friction(const JointFriction<T, N>& friction, const Eigen::MatrixBase<Dqd>& qd) {
  static_assert(std::is_same_v<typename Dqd::Scalar, T>,
                "conga::dynamics::friction: q̇'s scalar type differs from the coefficients'");
  if ((N != Eigen::Dynamic && qd.size() != N) || qd.cols() != 1)
    throw std::invalid_argument("conga::dynamics::friction: q̇ has " + std::to_string(qd.size()) +
                                " entries, the coefficients are for " + std::to_string(N) +
                                " joints");
  if (const char* name = friction_size_mismatch(friction, qd.size()))
    throw std::invalid_argument(std::string("conga::dynamics::friction: coefficient ") + name +
                                " does not have one entry per entry of q̇ (" +
                                std::to_string(qd.size()) + ")");
}

}  // namespace detail

/// out += scale · τ_f(q̇). No allocation. Sizes are checked before anything is read
/// (std::invalid_argument).
template <class T, int N, class Dqd>
inline void add_friction_torque(const JointFriction<T, N>& friction,
                                const Eigen::MatrixBase<Dqd>& qd,
                                const T& scale,
                                JointVector<T, N>& out) {
  detail::check_friction(friction, qd);
  if (out.size() != qd.size())
    throw std::invalid_argument("conga::dynamics::friction: the output has " +
                                std::to_string(out.size()) + " entries, q̇ has " +
                                std::to_string(qd.size()));
  detail::add_friction_unchecked(friction, qd.derived(), scale, out);
}

/// τ_f(q̇) as a new vector (allocates only for a run-time sized chain).
template <class T, int N, class Dqd>
inline JointVector<T, N> friction_torque(const JointFriction<T, N>& friction,
                                         const Eigen::MatrixBase<Dqd>& qd) {
  detail::check_friction(friction, qd);
  JointVector<T, N> out = JointVector<T, N>::Zero(qd.size());
  detail::add_friction_unchecked(friction, qd.derived(), T(1), out);
  return out;
}

}  // namespace conga::dynamics
