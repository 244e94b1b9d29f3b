// Explicit instantiations of the CDTS workspace for the rigs that include/conga/cdts/dual_arm.hpp
// declares `extern` when CONGA_PRECOMPILED is defined: two Pandas (7 + 7), two 6-joint arms and
// a 7 + 6 pair.
#include "conga/cdts/dual_arm.hpp"

namespace conga::cdts {

template class DualArmWorkspace<double, 7, 7>;
template class DualArmWorkspace<double, 6, 6>;
template class DualArmWorkspace<double, 7, 6>;

}  // namespace conga::cdts
