// The CDTS residuals' call operators that the residual headers declare `extern template` when
// CONGA_PRECOMPILED is defined (residual.hpp, CONGA_CDTS_RESIDUAL_CALL_INSTANTIATION): the
// residuals with no primitive to choose or a default one, for the 7 + 7, 6 + 6 and 7 + 6 rigs, at
// the argument types of an optim::Problem term.
#include "conga/cdts/absolute_line_residual.hpp"
#include "conga/cdts/cooperative_reaching_residual.hpp"
#include "conga/cdts/distance_residual.hpp"
#include "conga/cdts/line_alignment_residual.hpp"
#include "conga/cdts/motor_target_residual.hpp"

namespace conga::cdts {

CONGA_CDTS_RESIDUAL_CALL_INSTANTIATIONS(template, MotorTargetResidual)
CONGA_CDTS_RESIDUAL_CALL_INSTANTIATIONS(template, EndEffectorDistanceResidual)
CONGA_CDTS_RESIDUAL_CALL_INSTANTIATIONS(template, AbsoluteLineResidual)
CONGA_CDTS_RESIDUAL_CALL_INSTANTIATIONS(template, CooperativeReachingResidual)
CONGA_CDTS_RESIDUAL_CALL_INSTANTIATIONS(template, LineAlignmentResidual)

}  // namespace conga::cdts
