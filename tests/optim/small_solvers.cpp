// The explicit instantiations declared in small_solvers.hpp (kept out of the unity batches).
#include "optim/small_solvers.hpp"

namespace conga::optim {
CONGA_TEST_SMALL_SOLVER_SIZES(CONGA_OPTIM_SOLVER_DEFINITION)
}  // namespace conga::optim
