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

/// out += scale · τ_f(q̇). No allocation.
template <class T, int N>
inline void add_friction_torque(const JointFriction<T, N>& friction,
                                const std::type_identity_t<JointVector<T, N>>& qd,
                                const T& scale,
                                JointVector<T, N>& out) {
  using std::exp;
  const Eigen::Index n = qd.size();
  const auto need = [&](const JointVector<T, N>& c, const char* name) {
    if (c.size() != n)
      throw std::invalid_argument(std::string("conga::dynamics::friction: coefficient ") + name +
                                  " has " + std::to_string(c.size()) + " entries, q̇ has " +
                                  std::to_string(n));
  };
  if (out.size() != n) throw std::invalid_argument("conga::dynamics::friction: output size");
  switch (friction.model) {
    case FrictionModel::none:
      return;
    case FrictionModel::sigmoid:
      need(friction.phi1, "phi1");
      need(friction.phi2, "phi2");
      need(friction.phi3, "phi3");
      for (Eigen::Index j = 0; j < n; ++j) {
        const T& p1 = friction.phi1[j];
        const T& p2 = friction.phi2[j];
        const T& p3 = friction.phi3[j];
        out[j] += scale * (p1 / (T(1) + exp(-p2 * (qd[j] + p3))) - p1 / (T(1) + exp(-p2 * p3)));
      }
      return;
    case FrictionModel::linear:
      need(friction.viscous, "viscous");
      need(friction.coulomb, "coulomb");
      need(friction.offset, "offset");
      for (Eigen::Index j = 0; j < n; ++j) {
        const T sign = qd[j] > T(0) ? T(1) : (qd[j] < T(0) ? T(-1) : T(0));
        out[j] +=
            scale * (friction.viscous[j] * qd[j] + friction.coulomb[j] * sign + friction.offset[j]);
      }
      return;
  }
}

/// τ_f(q̇) as a new vector (allocates only for a run-time sized chain).
template <class T, int N>
inline JointVector<T, N> friction_torque(const JointFriction<T, N>& friction,
                                         const std::type_identity_t<JointVector<T, N>>& qd) {
  JointVector<T, N> out = JointVector<T, N>::Zero(qd.size());
  add_friction_torque(friction, qd, T(1), out);
  return out;
}

}  // namespace conga::dynamics
