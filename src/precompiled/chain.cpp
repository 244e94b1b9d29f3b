// The instantiations include/conga/kinematics/chain.hpp declares `extern template` when
// CONGA_PRECOMPILED is defined: a double chain of 7, 6 or a run-time number of joints evaluated
// at its Configuration type (forward kinematics, both Jacobians, evaluate; not link_motors, see
// chain.hpp).
#include "conga/kinematics/chain.hpp"

namespace conga {

CONGA_CHAIN_EVALUATION_INSTANTIATION(template, 7)
CONGA_CHAIN_EVALUATION_INSTANTIATION(template, 6)
CONGA_CHAIN_EVALUATION_INSTANTIATION(template, Eigen::Dynamic)

}  // namespace conga
