#pragma once
// Shared set-up of the sim tests: the home pose of both arms and a holding controller.
#include <Eigen/Core>

#include "conga/dynamics/data.hpp"
#include "conga/dynamics/external_wrench.hpp"
#include "conga/dynamics/rnea.hpp"
#include "conga/robots/franka_panda.hpp"
#include "conga/sim/rigid_plate_plant.hpp"

namespace conga::sim::test {

/// Both arms at the Panda's home ("ready") pose: both hands point down, 1 m apart.
inline DualVector home() {
  DualVector q;
  q << robots::franka_panda_home(), robots::franka_panda_home();
  return q;
}

/// τ = rnea(q, 0, 0, w_load) + Kp (q_ref − q) − Kd q̇: gravity of the arms and their share of the
/// plate's weight (RigidPlatePlant::load_wrenches) as feed-forward, plus a joint PD. Reads the
/// plant's measured joints. Its own dynamics workspaces, so it does not disturb the plant's.
class HoldController {
 public:
  HoldController(const RigidPlatePlant& plant, double kp, double kd)
      : data_{dynamics::Data<double, 7>(plant.model(0)), dynamics::Data<double, 7>(plant.model(1))},
        kp_(kp),
        kd_(kd) {}

  DualVector torque(const RigidPlatePlant& plant, const DualVector& q_ref) {
    const std::array<Vector6d, 2> load = plant.load_wrenches();
    const DualVector& q = plant.measured_q();
    const DualVector& qd = plant.measured_qd();
    DualVector tau;
    for (int i = 0; i < 2; ++i) {
      const dynamics::ExternalWrench<double> w{load[static_cast<std::size_t>(i)],
                                               dynamics::WrenchFrame::world_aligned};
      const Vector7d qi = q.segment<7>(7 * i);
      tau.segment<7>(7 * i) = dynamics::rnea(plant.model(i), data_[static_cast<std::size_t>(i)],
                                             qi, Vector7d::Zero(), Vector7d::Zero(), &w);
    }
    tau += kp_ * (q_ref - q) - kd_ * qd;
    return tau;
  }

 private:
  std::array<dynamics::Data<double, 7>, 2> data_;
  double kp_, kd_;
};

}  // namespace conga::sim::test
