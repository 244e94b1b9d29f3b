// Explicit instantiations of the Levenberg–Marquardt / augmented-Lagrangian solver for the sizes
// of CONGA_OPTIM_PRECOMPILED_SIZES, which include/conga/optim/solver.hpp declares `extern` when
// CONGA_PRECOMPILED is defined.
#include "conga/optim/solver.hpp"

namespace conga::optim {

CONGA_OPTIM_PRECOMPILED_SIZES(CONGA_OPTIM_SOLVER_DEFINITION)

}  // namespace conga::optim
