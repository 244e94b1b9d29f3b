#pragma once
/// conga dynamics: rigid-body inertia, inverse dynamics (RNEA), the mass matrix (CRBA), forward
/// dynamics (CRBA + Cholesky, and ABA), gravity and nonlinear effects, joint friction and energy,
/// for serial chains with a compile-time or run-time joint count. See docs/math/dynamics.md.
#include "conga/dynamics/aba.hpp"
#include "conga/dynamics/crba.hpp"
#include "conga/dynamics/data.hpp"
#include "conga/dynamics/energy.hpp"
#include "conga/dynamics/external_wrench.hpp"
#include "conga/dynamics/forward_dynamics.hpp"
#include "conga/dynamics/franka_panda_friction.hpp"
#include "conga/dynamics/friction.hpp"
#include "conga/dynamics/from_chain.hpp"
#include "conga/dynamics/joint_transform.hpp"
#include "conga/dynamics/model.hpp"
#include "conga/dynamics/rnea.hpp"
#include "conga/dynamics/spatial_inertia.hpp"
#include "conga/dynamics/twist_bivector.hpp"
#include "conga/dynamics/types.hpp"
