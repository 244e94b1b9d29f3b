// The explicit instantiation that include/conga/robots/franka_panda.hpp declares `extern` when
// CONGA_PRECOMPILED is defined: the built-in Panda (its chain construction and merged inertials).
#include "conga/robots/franka_panda.hpp"

namespace conga::robots::detail {

template Chain<double, 7> make_panda<>(PandaEndEffector, PandaVariant);

}  // namespace conga::robots::detail
