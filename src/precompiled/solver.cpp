// Explicit instantiations of the Levenberg–Marquardt / augmented-Lagrangian solver for the sizes
// of CONGA_OPTIM_PRECOMPILED_SIZES, which include/conga/optim/solver.hpp declares `extern` when
// CONGA_PRECOMPILED is defined.
#include "conga/optim/solver.hpp"

namespace conga::optim {

#define CONGA_OPTIM_INSTANTIATE_SOLVER(N) \
  template class Solver<N>;               \
  template Summary solve<N>(const Problem<N>&, Vector<N>&, const Options&);
CONGA_OPTIM_PRECOMPILED_SIZES(CONGA_OPTIM_INSTANTIATE_SOLVER)
#undef CONGA_OPTIM_INSTANTIATE_SOLVER

}  // namespace conga::optim
