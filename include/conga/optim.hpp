#pragma once
/// conga::optim — residual problems over a joint vector with box limits and equality
/// constraints, and the Levenberg–Marquardt / augmented-Lagrangian solver (docs/math/solvers.md).
/// Depends on Eigen only. The Ceres back-end is separate: `#include <conga/optim/ceres.hpp>` and
/// link conga::ceres.
#include "conga/optim/options.hpp"
#include "conga/optim/problem.hpp"
#include "conga/optim/solver.hpp"
#include "conga/optim/summary.hpp"
