#pragma once
/// conga::sim — the simulated dual-Franka torque loop (docs/sim.md): the plant interface and our
/// own plant (two Pandas and a plate in 6-D grasps, docs/math/plant.md), the experiment-D
/// controller (MPC on eq. 26 at 100 Hz, inverse dynamics at 1 kHz), the closed-loop run with its
/// metrics, the 1 ms CSV log, the JSON writer and atomic file writes. The plant, the controller
/// and the grasp configuration are compiled once in the conga::sim library (CMake target
/// conga::sim, find_package(conga COMPONENTS sim)); their headers declare concrete classes and
/// cost a user's translation unit a few seconds, not the ≈ 35 s they cost as inline code.
#include "conga/sim/atomic_file.hpp"
#include "conga/sim/json_writer.hpp"
#include "conga/sim/log.hpp"
#include "conga/sim/plant.hpp"
#include "conga/sim/plate_balance_controller.hpp"
#include "conga/sim/plate_balance_run.hpp"
#include "conga/sim/plate_grasp_configuration.hpp"
#include "conga/sim/rigid_plate_plant.hpp"
