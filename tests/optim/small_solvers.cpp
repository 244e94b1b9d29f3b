// The explicit instantiations declared in small_solvers.hpp (kept out of the unity batches).
#include "optim/small_solvers.hpp"

#define CONGA_TEST_INSTANTIATE_SOLVER(N)                 \
  template class conga::optim::Solver<N>;                \
  template conga::optim::Summary conga::optim::solve<N>( \
      const conga::optim::Problem<N>&, conga::optim::Vector<N>&, const conga::optim::Options&);
CONGA_TEST_SMALL_SOLVER_SIZES(CONGA_TEST_INSTANTIATE_SOLVER)
#undef CONGA_TEST_INSTANTIATE_SOLVER
