// Explicit instantiations of the iLQR solver and its optimal-control model (eq. 26) for the sizes
// of CONGA_OPTIM_PRECOMPILED_ILQR_SIZES, which include/conga/optim/ilqr.hpp declares `extern`
// when CONGA_PRECOMPILED is defined.
#include "conga/optim/ilqr.hpp"

namespace conga::optim {

#define CONGA_OPTIM_INSTANTIATE_ILQR(NQ, NX, NU) \
  template class OcpModel<NQ, NX, NU>;           \
  template class IlqrSolver<NQ, NX, NU>;
CONGA_OPTIM_PRECOMPILED_ILQR_SIZES(CONGA_OPTIM_INSTANTIATE_ILQR)
#undef CONGA_OPTIM_INSTANTIATE_ILQR

}  // namespace conga::optim
