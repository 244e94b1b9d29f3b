// The instantiations include/conga/dynamics/from_chain.hpp declares `extern template` when
// CONGA_PRECOMPILED is defined: the dynamics model of a double chain of 7, 6 or a run-time number
// of joints.
#include "conga/dynamics/from_chain.hpp"

namespace conga::dynamics {

template Model<double, 7> model_from_chain<double, 7>(const Chain<double, 7>&);
template Model<double, 6> model_from_chain<double, 6>(const Chain<double, 6>&);
template Model<double, Eigen::Dynamic> model_from_chain<double, Eigen::Dynamic>(
    const Chain<double, Eigen::Dynamic>&);

}  // namespace conga::dynamics
