// The CDTS residuals on a 7 + 7 joint workspace (see residuals.hpp).
#include "residuals.hpp"

namespace conga::python {

PyResidual make_residual_77(const std::shared_ptr<Workspace77>& ws, const ResidualRequest& r) {
  return residual_binding::make<7, 7>(ws, r);
}

}  // namespace conga::python
