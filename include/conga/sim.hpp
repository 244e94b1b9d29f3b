#pragma once
/// conga::sim — the simulated dual-Franka torque loop (docs/sim.md): the plant interface and our
/// own plant (two Pandas and a plate in 6-D grasps, docs/math/plant.md), the experiment-D
/// controller (MPC on eq. 26 at 100 Hz, inverse dynamics at 1 kHz), the closed-loop run with its
/// metrics, the 1 ms CSV log, the JSON writer and atomic file writes. Header-only; uses dynamics,
/// cdts and optim. Not part of <conga/conga.hpp>: the controller's non-template members
/// instantiate the CDTS residuals, the OCP and the solver in every translation unit that includes
/// it (≈ 35 s of g++ 12 at -O2 against 2.7 s for conga.hpp; measured 2026-12-17). Include the
/// headers you use.
#include "conga/sim/atomic_file.hpp"
#include "conga/sim/json_writer.hpp"
#include "conga/sim/log.hpp"
#include "conga/sim/plant.hpp"
#include "conga/sim/plate_balance_controller.hpp"
#include "conga/sim/plate_balance_run.hpp"
#include "conga/sim/plate_grasp_configuration.hpp"
#include "conga/sim/rigid_plate_plant.hpp"
