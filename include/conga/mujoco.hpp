#pragma once
/// conga::mujoco — MuJoCo as a second plant (docs/mujoco.md): the dual-Panda scene generated as
/// MJCF from conga's robot description, the compiled-model wrapper, and MujocoPlant. A compiled
/// component: link conga::mujoco (find_package(conga COMPONENTS mujoco)).
#include "conga/mujoco/mjcf.hpp"
#include "conga/mujoco/model.hpp"
#include "conga/mujoco/mujoco_plant.hpp"
