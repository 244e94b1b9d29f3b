// The instantiations the dynamics headers declare `extern template` when CONGA_PRECOMPILED is
// defined, for double and 7, 6 or a run-time number of joints: the model of a chain
// (from_chain.hpp) and the sweep of gravity_torque (rnea.hpp).
#include "conga/dynamics/from_chain.hpp"
#include "conga/dynamics/rnea.hpp"

namespace conga::dynamics {

template Model<double, 7> model_from_chain<double, 7>(const Chain<double, 7>&);
template Model<double, 6> model_from_chain<double, 6>(const Chain<double, 6>&);
template Model<double, Eigen::Dynamic> model_from_chain<double, Eigen::Dynamic>(
    const Chain<double, Eigen::Dynamic>&);

CONGA_DYNAMICS_GRAVITY_INSTANTIATION(template, 7)
CONGA_DYNAMICS_GRAVITY_INSTANTIATION(template, 6)
CONGA_DYNAMICS_GRAVITY_INSTANTIATION(template, Eigen::Dynamic)

}  // namespace conga::dynamics
