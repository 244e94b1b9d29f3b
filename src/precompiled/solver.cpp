// Explicit instantiations of the Levenberg–Marquardt / augmented-Lagrangian solver for the sizes
// that include/conga/optim/solver.hpp declares `extern` when CONGA_PRECOMPILED is defined.
#include "conga/optim/solver.hpp"

namespace conga::optim {

#define CONGA_OPTIM_SOLVER_INSTANCE(N) \
  template class Solver<N>;            \
  template Summary solve<N>(const Problem<N>&, Vector<N>&, const Options&);
CONGA_OPTIM_SOLVER_INSTANCE(6)
CONGA_OPTIM_SOLVER_INSTANCE(7)
CONGA_OPTIM_SOLVER_INSTANCE(12)
CONGA_OPTIM_SOLVER_INSTANCE(13)
CONGA_OPTIM_SOLVER_INSTANCE(14)
CONGA_OPTIM_SOLVER_INSTANCE(Eigen::Dynamic)
#undef CONGA_OPTIM_SOLVER_INSTANCE

}  // namespace conga::optim
