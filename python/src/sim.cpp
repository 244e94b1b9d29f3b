// conga::sim in Python: the plant interface and conga's own plant (two Pandas and a plate), the
// MuJoCo plant when the component is built, the experiment-D controller (MPC at 100 Hz and
// inverse dynamics at 1 kHz), the grasp configuration, and the closed-loop run with its metrics.
// Everything here calls the compiled conga::sim library: no template work in this unit.
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include "common.hpp"
#include "conga/robots/dual_panda_rig.hpp"
#include "conga/sim/plate_balance_run.hpp"
#include "conga/sim/plate_grasp_configuration.hpp"
#include "conga/sim/rigid_plate_plant.hpp"
#if defined(CONGA_PYTHON_MUJOCO)
#include "conga/mujoco/mujoco_plant.hpp"
#endif

namespace conga::python {

namespace {

using sim::DualVector;
using Rig77 = robots::DualArmRig<double, 7, 7>;

/// The C++ rig of a Python rig of two 7-joint arms (the only rig conga::sim drives).
Rig77 rig_of(const PyRig& r, const char* who) {
  const auto* a1 = std::get_if<Chain<double, 7>>(&r.arm1.chain);
  const auto* a2 = std::get_if<Chain<double, 7>>(&r.arm2.chain);
  if (a1 == nullptr || a2 == nullptr)
    throw std::invalid_argument(std::string(who) + ": the rig's arms must have 7 joints each");
  Rig77 rig{r.name, *a1, *a2, {}};
  rig.table.center = r.table_center;
  rig.table.size = r.table_size;
  return rig;
}

DualVector dual(const VectorArg& v, const char* what, bool finite = false) {
  check_size(v, sim::dual_arm_dof, what);
  if (finite && !v.allFinite())
    throw std::invalid_argument(std::string(what) + ": the values must be finite");
  return v;
}

Eigen::Vector3d vector3(const VectorArg& v, const char* what) {
  check_size(v, 3, what);
  if (!v.allFinite()) throw std::invalid_argument(std::string(what) + ": not finite");
  return v;
}

void check_hand(int i, const char* who) {
  if (i != 0 && i != 1)
    throw nb::index_error((std::string(who) + ": the hand index is 0 or 1").c_str());
}

Eigen::Vector4d quaternion_wxyz(const Eigen::Quaterniond& q) {
  return Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
}

/// What run_plate_balance returns to Python: the C++ result and, with record=True, the samples.
struct PyRun {
  sim::PlateBalanceRun run;
  std::string message;
  nb::object t = nb::none(), q = nb::none(), qd = nb::none(), tau = nb::none();
  nb::object plate_position = nb::none(), plate_orientation = nb::none();
  nb::object tilt_deg = nb::none(), grasp_error = nb::none();
  nb::object tick_time = nb::none(), tick_solve_ms = nb::none();
};

PyRun run_loop(sim::Plant& plant,
               sim::PlateBalanceController& controller,
               const VectorArg& q_start,
               const sim::PlateBalanceSettings& settings,
               bool record) {
  const DualVector q0 = dual(q_start, "run_plate_balance: q_start", true);
  if (!(settings.duration > 0.0) || !std::isfinite(settings.duration) || settings.duration > 3600.0)
    throw std::invalid_argument("run_plate_balance: settings.duration must be in (0, 3600] s");
  PyRun out;
  const std::size_t steps =
      static_cast<std::size_t>(std::lround(settings.duration / plant.time_step()));
  const std::size_t ticks = steps / 10 + 2;
  std::vector<double> tick_t, tick_ms;
  tick_t.reserve(ticks);
  tick_ms.reserve(ticks);
  struct Buffers {
    double *t, *q, *qd, *tau, *pos, *quat, *tilt, *grasp;
  } b{};
  if (record) {
    OutBuffer t = new_array({steps}), q = new_array({steps, 14}), qd = new_array({steps, 14}),
              tau = new_array({steps, 14}), pos = new_array({steps, 3}),
              quat = new_array({steps, 4}), tilt = new_array({steps}),
              grasp = new_array({steps, 2, 2});
    b = {t.data, q.data, qd.data, tau.data, pos.data, quat.data, tilt.data, grasp.data};
    out.t = t.array.object;
    out.q = q.array.object;
    out.qd = qd.array.object;
    out.tau = tau.array.object;
    out.plate_position = pos.array.object;
    out.plate_orientation = quat.array.object;
    out.tilt_deg = tilt.array.object;
    out.grasp_error = grasp.array.object;
  }
  std::size_t n = 0;
  const auto on_sample = [&](const sim::PlateBalanceSample& s) {
    if (n >= steps) return;
    b.t[n] = s.t;
    Eigen::Map<DualVector>(b.q + 14 * n) = *s.q;
    Eigen::Map<DualVector>(b.qd + 14 * n) = *s.qd;
    Eigen::Map<DualVector>(b.tau + 14 * n) = *s.tau;
    Eigen::Map<Eigen::Vector3d>(b.pos + 3 * n) = s.plate.position;
    Eigen::Map<Eigen::Vector4d>(b.quat + 4 * n) = quaternion_wxyz(s.plate.orientation);
    b.tilt[n] = s.tilt_deg;
    for (int i = 0; i < 2; ++i) {
      b.grasp[4 * n + 2 * i] = s.grasp[i].translation;
      b.grasp[4 * n + 2 * i + 1] = s.grasp[i].rotation;
    }
    ++n;
  };
  const auto on_tick = [&](double t, double ms) {
    tick_t.push_back(t);
    tick_ms.push_back(ms);
  };
  {
    nb::gil_scoped_release release;
    if (record)
      out.run = sim::run_plate_balance(plant, controller, q0, settings, on_sample, on_tick);
    else
      out.run = sim::run_plate_balance(plant, controller, q0, settings, {}, on_tick);
  }
  out.message = out.run.message;
  if (record && n < steps) {
    // An aborted run: only the first n samples are valid.
    const nb::slice head(Py_ssize_t(0), static_cast<Py_ssize_t>(n), Py_ssize_t(1));
    for (nb::object* a : {&out.t, &out.q, &out.qd, &out.tau, &out.plate_position,
                          &out.plate_orientation, &out.tilt_deg, &out.grasp_error})
      *a = a->attr("__getitem__")(head);
  }
  Eigen::VectorXd tt = Eigen::Map<Eigen::VectorXd>(tick_t.data(), tick_t.size());
  Eigen::VectorXd tm = Eigen::Map<Eigen::VectorXd>(tick_ms.data(), tick_ms.size());
  out.tick_time = nb::cast(tt);
  out.tick_solve_ms = nb::cast(tm);
  return out;
}

}  // namespace

void bind_sim(nb::module_& m) {
  nb::enum_<sim::PlantStatus>(m, "PlantStatus", "What a plant step or reset reports.")
      .value("ok", sim::PlantStatus::ok)
      .value("not_reset", sim::PlantStatus::not_reset)
      .value("non_finite_input", sim::PlantStatus::non_finite_input)
      .value("non_finite_state", sim::PlantStatus::non_finite_state)
      .value("out_of_limits", sim::PlantStatus::out_of_limits)
      .value("grasp_lost", sim::PlantStatus::grasp_lost)
      .value("diverged", sim::PlantStatus::diverged);
  nb::enum_<sim::DisturbanceTarget>(m, "DisturbanceTarget")
      .value("hand1", sim::DisturbanceTarget::hand1)
      .value("hand2", sim::DisturbanceTarget::hand2)
      .value("plate", sim::DisturbanceTarget::plate);
  nb::enum_<sim::Integrator>(m, "Integrator")
      .value("linearly_implicit_euler", sim::Integrator::linearly_implicit_euler)
      .value("semi_implicit_euler", sim::Integrator::semi_implicit_euler);
  nb::enum_<dynamics::FrictionModel>(m, "FrictionModel")
      .value("none", dynamics::FrictionModel::none)
      .value("sigmoid", dynamics::FrictionModel::sigmoid)
      .value("linear", dynamics::FrictionModel::linear);

  nb::class_<sim::Pose>(m, "Pose", "A rigid pose in the world: position and unit quaternion.")
      .def_prop_ro("position", [](const sim::Pose& p) { return p.position; })
      .def_prop_ro(
          "orientation", [](const sim::Pose& p) { return quaternion_wxyz(p.orientation); },
          "(w, x, y, z), body -> world.")
      .def_prop_ro("rotation_matrix",
                   [](const sim::Pose& p) { return Eigen::Matrix3d(p.orientation); })
      .def("__repr__", [](const sim::Pose& p) {
        char text[200];
        std::snprintf(text, sizeof text, "conga.Pose(position=(%g, %g, %g), w=%g)", p.position.x(),
                      p.position.y(), p.position.z(), p.orientation.w());
        return std::string(text);
      });
  m.def("tilt_degrees", &sim::tilt_degrees, nb::arg("pose"),
        "Angle between the pose's z axis and world z [deg].");

  nb::class_<sim::GraspError>(m, "GraspError")
      .def_ro("translation", &sim::GraspError::translation)
      .def_ro("rotation", &sim::GraspError::rotation);

  nb::class_<sim::Disturbance>(m, "Disturbance",
                               "An external wrench on a hand or the plate over [start, start + "
                               "duration) s (world axes; force in N, moment in N m).")
      .def(
          "__init__",
          [](sim::Disturbance* d, sim::DisturbanceTarget target, double start, double duration,
             const VectorArg& force, const VectorArg& moment) {
            if (!std::isfinite(start) || !std::isfinite(duration) || duration < 0.0)
              throw std::invalid_argument(
                  "Disturbance: start and duration must be finite, duration >= 0");
            new (d) sim::Disturbance{target, start, duration, vector3(force, "Disturbance: force"),
                                     vector3(moment, "Disturbance: moment")};
          },
          nb::arg("target"), nb::arg("start"), nb::arg("duration"), nb::arg("force"),
          nb::arg("moment") = Eigen::Vector3d::Zero().eval())
      .def_rw("target", &sim::Disturbance::target)
      .def_rw("start", &sim::Disturbance::start)
      .def_rw("duration", &sim::Disturbance::duration)
      .def_prop_rw(
          "force", [](const sim::Disturbance& d) { return d.force; },
          [](sim::Disturbance& d, const VectorArg& f) {
            d.force = vector3(f, "Disturbance.force");
          })
      .def_prop_rw(
          "moment", [](const sim::Disturbance& d) { return d.moment; },
          [](sim::Disturbance& d, const VectorArg& f) {
            d.moment = vector3(f, "Disturbance.moment");
          });

  nb::class_<sim::PlantCounters>(m, "PlantCounters")
      .def_ro("steps", &sim::PlantCounters::steps)
      .def_ro("saturated_steps", &sim::PlantCounters::saturated_steps)
      .def_ro("position_limit_steps", &sim::PlantCounters::position_limit_steps)
      .def_ro("velocity_limit_steps", &sim::PlantCounters::velocity_limit_steps);

  using PP = sim::PlateParameters;
  nb::class_<PP>(m, "PlateParameters", "The plate: a homogeneous box [m, kg].")
      .def(nb::init<>())
      .def_rw("length", &PP::length)
      .def_rw("width", &PP::width)
      .def_rw("thickness", &PP::thickness)
      .def_rw("mass", &PP::mass)
      .def("inertia", &PP::inertia);
  using GP = sim::GraspParameters;
  nb::class_<GP>(m, "GraspParameters", "One 6-D grasp coupling (spring-damper) and its break.")
      .def(nb::init<>())
      .def_rw("translational_stiffness", &GP::translational_stiffness)
      .def_rw("translational_damping", &GP::translational_damping)
      .def_rw("rotational_stiffness", &GP::rotational_stiffness)
      .def_rw("rotational_damping", &GP::rotational_damping)
      .def_rw("break_translation", &GP::break_translation)
      .def_rw("break_rotation", &GP::break_rotation);
  using DL = sim::DivergenceLimits;
  nb::class_<DL>(m, "DivergenceLimits")
      .def(nb::init<>())
      .def_rw("max_plate_speed", &DL::max_plate_speed)
      .def_rw("max_plate_angular_speed", &DL::max_plate_angular_speed)
      .def_rw("max_plate_distance", &DL::max_plate_distance)
      .def_rw("max_joint_speed", &DL::max_joint_speed);
  using RO = sim::RigidPlatePlantOptions;
  nb::class_<RO>(m, "RigidPlatePlantOptions")
      .def(nb::init<>())
      .def_rw("time_step", &RO::time_step)
      .def_rw("substeps", &RO::substeps)
      .def_rw("integrator", &RO::integrator)
      .def_rw("with_plate", &RO::with_plate)
      .def_rw("plate", &RO::plate)
      .def_rw("grasp", &RO::grasp)
      .def_rw("enforce_joint_limits", &RO::enforce_joint_limits)
      .def_rw("friction", &RO::friction)
      .def_rw("position_noise_std", &RO::position_noise_std)
      .def_rw("velocity_noise_std", &RO::velocity_noise_std)
      .def_rw("noise_seed", &RO::noise_seed)
      .def_prop_rw(
          "gravity", [](const RO& o) { return o.gravity; },
          [](RO& o, const VectorArg& g) { o.gravity = vector3(g, "gravity"); })
      .def_rw("divergence", &RO::divergence)
      .def("problem", &RO::problem, "'' when the options are usable, else what is wrong.")
      .def("is_valid", &RO::is_valid);

  nb::class_<sim::Plant> plant(
      m, "Plant",
      "The dual-arm plant interface: q = [q1; q2] (14), torques in N m, poses in the world, "
      "time advancing by time_step per step(). step() and reset() never raise: they report a "
      "PlantStatus.");
  plant
      .def(
          "reset",
          [](sim::Plant& p, const VectorArg& q, const VectorArg& qd) {
            return p.reset(dual(q, "Plant.reset: q"), dual(qd, "Plant.reset: qd"));
          },
          nb::arg("q"), nb::arg("qd"),
          "Arms at (q, qd), the plate at rest between the hands, time 0. Returns ok, or "
          "non_finite_state / out_of_limits (refused).")
      .def(
          "step",
          [](sim::Plant& p, const VectorArg& tau) { return p.step(dual(tau, "Plant.step: tau")); },
          nb::arg("tau"),
          "Applies the torques (saturated at the effort limits) for one time step; a non-finite "
          "torque is refused (non_finite_input).")
      .def_prop_ro("status", &sim::Plant::status)
      .def_prop_ro("time_step", &sim::Plant::time_step)
      .def_prop_ro("time", &sim::Plant::time)
      .def_prop_ro("q", [](const sim::Plant& p) { return p.q(); })
      .def_prop_ro("qd", [](const sim::Plant& p) { return p.qd(); })
      .def_prop_ro("measured_q", [](const sim::Plant& p) { return p.measured_q(); })
      .def_prop_ro("measured_qd", [](const sim::Plant& p) { return p.measured_qd(); })
      .def_prop_ro("applied_torque", [](const sim::Plant& p) { return p.applied_torque(); })
      .def("plate_pose", &sim::Plant::plate_pose)
      .def(
          "hand_pose",
          [](const sim::Plant& p, int i) {
            check_hand(i, "Plant.hand_pose");
            return p.hand_pose(i);
          },
          nb::arg("i"))
      .def(
          "grasp_error",
          [](const sim::Plant& p, int i) {
            check_hand(i, "Plant.grasp_error");
            return p.grasp_error(i);
          },
          nb::arg("i"))
      .def("add_disturbance", &sim::Plant::add_disturbance, nb::arg("disturbance"))
      .def("clear_disturbances", &sim::Plant::clear_disturbances)
      .def_prop_ro("counters", [](const sim::Plant& p) { return p.counters(); });

  nb::class_<sim::RigidPlatePlant, sim::Plant>(
      m, "RigidPlatePlant",
      "conga's own plant: two Pandas and a rigid plate held by stiff, damped 6-D grasp "
      "couplings, at 1 kHz (docs/math/plant.md).")
      .def(
          "__init__",
          [](sim::RigidPlatePlant* p, const RO& options, const PyRig* rig) {
            if (rig != nullptr)
              new (p) sim::RigidPlatePlant(options, rig_of(*rig, "RigidPlatePlant"));
            else
              new (p) sim::RigidPlatePlant(options);
          },
          nb::arg("options") = RO{}, nb::arg("rig").none() = nb::none(),
          "ValueError for invalid options; the default rig is dual_panda_rig().")
      .def_prop_ro("options", &sim::RigidPlatePlant::options)
      .def(
          "grasp_active",
          [](const sim::RigidPlatePlant& p, int i) {
            check_hand(i, "RigidPlatePlant.grasp_active");
            return p.grasp_active(i);
          },
          nb::arg("i"))
      .def(
          "grasp_wrench",
          [](const sim::RigidPlatePlant& p, int i) {
            check_hand(i, "RigidPlatePlant.grasp_wrench");
            return p.grasp_wrench(i);
          },
          nb::arg("i"), "The wrench the plate exerts on hand i [force; moment], world-aligned.")
      .def_prop_ro("plate_velocity",
                   [](const sim::RigidPlatePlant& p) { return p.plate_velocity(); })
      .def_prop_ro("plate_angular_velocity",
                   [](const sim::RigidPlatePlant& p) { return p.plate_angular_velocity(); })
      .def("plate_tilt", &sim::RigidPlatePlant::plate_tilt, "[rad]")
      .def(
          "energy", [](sim::RigidPlatePlant& p) { return p.energy().total(); },
          "Total energy [J] (kinetic, gravitational, grasp springs).");

#if defined(CONGA_PYTHON_MUJOCO)
  nb::exception<mujoco::CompileError>(m, "MujocoCompileError", PyExc_ValueError);
  using MO = mujoco::MujocoPlantOptions;
  nb::class_<MO>(m, "MujocoPlantOptions")
      .def(nb::init<>())
      .def_prop_rw(
          "time_step", [](const MO& o) { return o.scene.time_step; },
          [](MO& o, double dt) { o.scene.time_step = dt; })
      .def_prop_rw(
          "plate", [](const MO& o) { return o.scene.plate; },
          [](MO& o, const PP& p) { o.scene.plate = p; })
      .def_rw("settle_time", &MO::settle_time)
      .def_rw("break_translation", &MO::break_translation)
      .def_rw("break_rotation", &MO::break_rotation)
      .def_rw("position_noise_std", &MO::position_noise_std)
      .def_rw("velocity_noise_std", &MO::velocity_noise_std)
      .def_rw("noise_seed", &MO::noise_seed)
      .def_prop_rw(
          "grasp_configuration", [](const MO& o) { return o.scene.grasp_configuration; },
          [](MO& o, const VectorArg& q) {
            o.scene.grasp_configuration = dual(q, "MujocoPlantOptions.grasp_configuration", true);
          });
  nb::class_<mujoco::MujocoPlant, sim::Plant>(
      m, "MujocoPlant",
      "MuJoCo as the plant: the dual-Panda scene generated from conga's robot description, the "
      "plate held by the fingers' friction (docs/mujoco.md).")
      .def(
          "__init__",
          [](mujoco::MujocoPlant* p, const MO& options, const PyRig* rig) {
            if (rig != nullptr)
              new (p) mujoco::MujocoPlant(options, rig_of(*rig, "MujocoPlant"));
            else
              new (p) mujoco::MujocoPlant(options);
          },
          nb::arg("options") = MO{}, nb::arg("rig").none() = nb::none())
      .def_prop_ro("contacts", &mujoco::MujocoPlant::contacts)
      .def_prop_ro("finger_plate_contacts", &mujoco::MujocoPlant::finger_plate_contacts)
      .def_prop_ro("mjcf", &mujoco::MujocoPlant::mjcf);
  m.attr("has_mujoco") = true;
#else
  m.attr("has_mujoco") = false;
#endif

  m.def(
      "dual_panda_ready", [] { return sim::dual_panda_ready(); },
      "The Panda's 'ready' configuration for both arms (14).");
  m.def(
      "plate_grasp_configuration",
      [](const PyRig& rig, const VectorArg& center, double half_span) {
        return sim::plate_grasp_configuration(rig_of(rig, "plate_grasp_configuration"),
                                              vector3(center, "plate_grasp_configuration: center"),
                                              half_span);
      },
      nb::arg("rig"), nb::arg("center") = Eigen::Vector3d(0.45, 0.0, 1.15),
      nb::arg("half_span") = 0.3,
      "Joint values (14) holding the plate: TCPs at center -+ (0, half_span, 0), hands down. "
      "RuntimeError when unreachable.");

  using BP = sim::PlateBalanceParameters;
  nb::class_<BP>(m, "PlateBalanceParameters",
                 "The experiment-D controller's settings (docs/sim.md gives the weights).")
      .def(nb::init<>())
      .def_rw("horizon", &BP::horizon)
      .def_rw("dt", &BP::dt)
      .def_rw("iterations_per_tick", &BP::iterations_per_tick)
      .def_rw("weight_grasp_line", &BP::weight_grasp_line)
      .def_rw("weight_level", &BP::weight_level)
      .def_rw("weight_relative", &BP::weight_relative)
      .def_rw("weight_position", &BP::weight_position)
      .def_rw("weight_stay_close", &BP::weight_stay_close)
      .def_rw("weight_posture", &BP::weight_posture)
      .def_rw("weight_velocity", &BP::weight_velocity)
      .def_rw("weight_terminal_velocity", &BP::weight_terminal_velocity)
      .def_rw("control_weight", &BP::control_weight)
      .def_rw("lift_height", &BP::lift_height)
      .def_rw("lift_start", &BP::lift_start)
      .def_rw("lift_duration", &BP::lift_duration)
      .def_rw("position_gain", &BP::position_gain)
      .def_rw("velocity_gain", &BP::velocity_gain)
      .def_rw("plate_mass", &BP::plate_mass)
      .def_rw("gravity", &BP::gravity);

  using PC = sim::PlateBalanceController;
  nb::class_<PC>(m, "PlateBalanceController",
                 "Experiment D's controller: MPC (iLQR on eq. 26) at 100 Hz feeding inverse "
                 "dynamics at 1 kHz. Not thread-safe.")
      .def(
          "__init__",
          [](PC* c, const PyRig& rig, const VectorArg& q_start, const BP& parameters) {
            new (c) PC(rig_of(rig, "PlateBalanceController"),
                       dual(q_start, "PlateBalanceController: q_start"), parameters);
          },
          nb::arg("rig"), nb::arg("q_start"), nb::arg("parameters") = BP{},
          "The MPC problem for the grasp at q_start. ValueError for a non-finite q_start or a "
          "non-positive horizon, dt or iterations.")
      .def(
          "torque",
          [](PC& c, double t, const VectorArg& q, const VectorArg& qd) {
            return DualVector(c.torque(t, dual(q, "PlateBalanceController.torque: q"),
                                       dual(qd, "PlateBalanceController.torque: qd")));
          },
          nb::arg("t"), nb::arg("q"), nb::arg("qd"),
          "The 1 kHz call: torques (14) for the measured state at time t (the MPC runs when t "
          "reaches its next tick). A non-finite state gives zero torques and last_input_ok "
          "False.")
      .def("lift_height", &PC::lift_height, nb::arg("t"))
      .def("absolute_position", &PC::absolute_position)
      .def_prop_ro("last_summary", [](const PC& c) { return c.last_summary(); })
      .def_prop_ro("last_solve_ms", &PC::last_solve_ms)
      .def_prop_ro("ticks", &PC::ticks)
      .def_prop_ro("failed_ticks", &PC::failed_ticks)
      .def_prop_ro("last_input_ok", &PC::last_input_ok)
      .def_prop_ro("parameters", [](const PC& c) { return c.parameters(); })
      .def_prop_ro("start_position", [](const PC& c) { return c.start_position(); })
      .def_prop_ro("planned_acceleration",
                   [](const PC& c) { return DualVector(c.planned_acceleration()); });

  using ST = sim::PlateBalanceSettings;
  nb::class_<ST>(m, "PlateBalanceSettings")
      .def(nb::init<>())
      .def_rw("duration", &ST::duration)
      .def_prop_rw(
          "push", [](const ST& s) { return s.push; },
          [](ST& s, std::optional<sim::Disturbance> d) { s.push = d; }, nb::arg("push").none(),
          "A Disturbance or None (an undisturbed run).")
      .def_rw("other_disturbances", &ST::other_disturbances)
      .def_rw("settle", &ST::settle)
      .def_rw("recovery", &ST::recovery)
      .def_rw("abort_tilt_deg", &ST::abort_tilt_deg);

  using PM = sim::PlateBalanceMetrics;
  nb::class_<PM>(m, "PlateBalanceMetrics")
      .def_ro("hold_max_tilt_deg", &PM::hold_max_tilt_deg)
      .def_ro("push_max_tilt_deg", &PM::push_max_tilt_deg)
      .def_ro("tilt_1s_after_push_deg", &PM::tilt_1s_after_push_deg)
      .def_ro("hold_max_grasp_error_m", &PM::hold_max_grasp_error_m)
      .def_ro("hold_max_grasp_error_rad", &PM::hold_max_grasp_error_rad)
      .def_ro("lift_height_m", &PM::lift_height_m)
      .def_ro("final_height_m", &PM::final_height_m)
      .def_ro("hold_drift_m", &PM::hold_drift_m)
      .def_ro("other_arm_motion_rad", &PM::other_arm_motion_rad)
      .def_ro("torque_limit_violations", &PM::torque_limit_violations)
      .def_ro("mpc_ticks", &PM::mpc_ticks)
      .def_ro("mpc_failed_ticks", &PM::mpc_failed_ticks);
  using PT = sim::PlateBalanceTiming;
  nb::class_<PT>(m, "PlateBalanceTiming")
      .def_ro("wall_seconds", &PT::wall_seconds)
      .def_ro("realtime_factor", &PT::realtime_factor)
      .def_ro("mpc_max_solve_ms", &PT::mpc_max_solve_ms)
      .def_ro("mpc_mean_solve_ms", &PT::mpc_mean_solve_ms);

  nb::class_<PyRun>(m, "PlateBalanceRun",
                    "The closed loop's outcome; with record=True also every 1 ms sample.")
      .def_prop_ro("status", [](const PyRun& r) { return r.run.status; })
      .def_prop_ro("aborted", [](const PyRun& r) { return r.run.aborted; })
      .def_ro("message", &PyRun::message)
      .def_prop_ro("simulated_seconds", [](const PyRun& r) { return r.run.simulated_seconds; })
      .def_prop_ro("metrics", [](const PyRun& r) { return r.run.metrics; })
      .def_prop_ro("timing", [](const PyRun& r) { return r.run.timing; })
      .def_ro("t", &PyRun::t, "(n,) sample times [s] (None without record)")
      .def_ro("q", &PyRun::q, "(n, 14)")
      .def_ro("qd", &PyRun::qd, "(n, 14)")
      .def_ro("tau", &PyRun::tau, "(n, 14) applied torques")
      .def_ro("plate_position", &PyRun::plate_position, "(n, 3)")
      .def_ro("plate_orientation", &PyRun::plate_orientation, "(n, 4) quaternions (w, x, y, z)")
      .def_ro("tilt_deg", &PyRun::tilt_deg, "(n,)")
      .def_ro("grasp_error", &PyRun::grasp_error, "(n, 2, 2): [hand][translation m, rotation rad]")
      .def_ro("tick_time", &PyRun::tick_time, "time of every MPC tick [s]")
      .def_ro("tick_solve_ms", &PyRun::tick_solve_ms, "wall time of every MPC solve [ms]");

  m.def("run_plate_balance", &run_loop, nb::arg("plant"), nb::arg("controller"), nb::arg("q_start"),
        nb::arg("settings") = ST{}, nb::arg("record") = false,
        "Experiment D's closed loop: the plant stepped at its rate by the controller, with the "
        "settings' push, and the metrics its claims are judged by. Runs in C++ without the GIL; "
        "record=True also returns every sample as arrays.");
}

}  // namespace conga::python
