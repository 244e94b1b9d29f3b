#pragma once
/// \file
/// Umbrella header of the rendering component (link conga::render): off-screen pictures of robots
/// and geometric primitives, PNG output and golden-image comparison.

#include "conga/render/camera.hpp"
#include "conga/render/chain_robot.hpp"
#include "conga/render/color.hpp"
#include "conga/render/compare.hpp"
#include "conga/render/context.hpp"
#include "conga/render/error.hpp"
#include "conga/render/image.hpp"
#include "conga/render/panda_geometry.hpp"
#include "conga/render/renderer.hpp"
#include "conga/render/rig.hpp"
#include "conga/render/robot.hpp"
#include "conga/render/scene.hpp"
