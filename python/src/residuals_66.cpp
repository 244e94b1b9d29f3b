// The CDTS residuals on a 6 + 6 joint workspace (see residuals.hpp).
#include "residuals.hpp"

namespace conga::python {

PyResidual make_residual_66(const std::shared_ptr<Workspace66>& ws, const ResidualRequest& r) {
  return residual_binding::make<6, 6>(ws, r);
}

}  // namespace conga::python
