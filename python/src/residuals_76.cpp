// The CDTS residuals on a 7 + 6 joint workspace (see residuals.hpp).
#include "residuals.hpp"

namespace conga::python {

PyResidual make_residual_76(const std::shared_ptr<Workspace76>& ws, const ResidualRequest& r) {
  return residual_binding::make<7, 6>(ws, r);
}

}  // namespace conga::python
