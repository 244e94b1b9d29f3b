#pragma once
/// Built-in robot models (no file needed at run time): the Franka Emika Panda and the dual-Panda
/// rig of the paper's experiments.
#include "conga/robots/dual_panda_rig.hpp"
#include "conga/robots/franka_panda.hpp"
