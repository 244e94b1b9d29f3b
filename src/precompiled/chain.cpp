// Explicit instantiations that include/conga/kinematics/chain.hpp and
// include/conga/robots/franka_panda.hpp declare `extern` when CONGA_PRECOMPILED is defined: the
// non-template members of the 7-joint, 6-joint and run-time-sized chains, and the built-in Panda.
#include "conga/kinematics/chain.hpp"
#include "conga/robots/franka_panda.hpp"

namespace conga {

template class Chain<double, 7>;
template class Chain<double, 6>;
template class Chain<double, Eigen::Dynamic>;

namespace robots::detail {
template Chain<double, 7> make_panda<>(PandaEndEffector, PandaVariant);
}  // namespace robots::detail

}  // namespace conga
