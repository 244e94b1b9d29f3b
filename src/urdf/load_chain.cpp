// The instantiations include/conga/urdf/load_chain.hpp declares `extern template`: loading a
// chain of double with 6, 7 or a run-time number of joints.
#include "conga/urdf/load_chain.hpp"

namespace conga::urdf {

CONGA_URDF_LOAD_CHAIN_INSTANTIATION(template, Eigen::Dynamic)
CONGA_URDF_LOAD_CHAIN_INSTANTIATION(template, 6)
CONGA_URDF_LOAD_CHAIN_INSTANTIATION(template, 7)

}  // namespace conga::urdf
