#pragma once
/// Everything header-only in conga, in the order of its layers (a module uses only those before
/// it): algebra → kinematics (with our robots) → dynamics → cdts → optim. The components that
/// link a library stay separate: `conga/urdf.hpp` (conga::urdf), `conga/render.hpp`
/// (conga::render) and `conga/optim/ceres.hpp` (conga::ceres).
///
/// One header is convenient; a translation unit that needs only the algebra compiles faster with
/// `conga/algebra.hpp` (docs/benchmarks.md, compile time).
// The layers in their order, not the alphabet's:
// clang-format off
#include "conga/algebra.hpp"
#include "conga/algebra/eigen.hpp"
#include "conga/algebra/product_matrix.hpp"
#include "conga/kinematics.hpp"
#include "conga/robots.hpp"
#include "conga/dynamics.hpp"
#include "conga/cdts.hpp"
#include "conga/optim.hpp"
// clang-format on
