#pragma once
/// conga::optim — residual problems over a joint vector with box limits and equality
/// constraints and their Levenberg–Marquardt / augmented-Lagrangian solver (docs/math/solvers.md);
/// optimal control problems (paper eq. 26) and their iLQR solver (docs/math/ilqr.md).
/// Depends on Eigen only. The Ceres back-end is separate: `#include <conga/optim/ceres.hpp>` and
/// link conga::ceres.
#include "conga/optim/box_qp.hpp"
#include "conga/optim/ilqr.hpp"
#include "conga/optim/ilqr_options.hpp"
#include "conga/optim/ilqr_summary.hpp"
#include "conga/optim/joint_change_residual.hpp"
#include "conga/optim/ocp_model.hpp"
#include "conga/optim/options.hpp"
#include "conga/optim/problem.hpp"
#include "conga/optim/solver.hpp"
#include "conga/optim/summary.hpp"
