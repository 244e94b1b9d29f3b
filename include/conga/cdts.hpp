#pragma once
/// conga's cooperative dual-task space (CDTS, paper section III): relative and absolute motors,
/// the cooperative pointpair, their analytic Jacobians, a lazily evaluated dual-arm workspace, the
/// residuals of the paper's tasks (eq. 15–21, 24, 25), and the k-chain cooperative task space.
/// Conventions and derivations: docs/math/cdts.md.
#include "conga/algebra.hpp"
#include "conga/algebra/eigen.hpp"
#include "conga/cdts/absolute_line_residual.hpp"
#include "conga/cdts/absolute_motor.hpp"
#include "conga/cdts/containment_residual.hpp"
#include "conga/cdts/cooperative_pointpair.hpp"
#include "conga/cdts/cooperative_reaching_residual.hpp"
#include "conga/cdts/cooperative_task_space.hpp"
#include "conga/cdts/distance_residual.hpp"
#include "conga/cdts/dual_arm.hpp"
#include "conga/cdts/half_motor.hpp"
#include "conga/cdts/jacobian_products.hpp"
#include "conga/cdts/line_alignment_residual.hpp"
#include "conga/cdts/motor_target_residual.hpp"
#include "conga/cdts/primitive_reaching_residual.hpp"
#include "conga/cdts/relative_motor.hpp"
#include "conga/cdts/residual.hpp"
#include "conga/cdts/types.hpp"
