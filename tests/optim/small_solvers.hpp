// The solver sizes the optim tests use besides conga::precompiled's (problems of 1, 2, 3 and 8
// variables). small_solvers.cpp instantiates them once; every test file that solves such a
// problem includes this header, so that no unity batch compiles them again (each size costs
// about 5 s of g++ at -O2, and four of the batches used them).
#pragma once

#include "conga/optim/solver.hpp"

#define CONGA_TEST_SMALL_SOLVER_SIZES(X) X(1) X(2) X(3) X(8)

namespace conga::optim {
CONGA_TEST_SMALL_SOLVER_SIZES(CONGA_OPTIM_SOLVER_DECLARATION)
}  // namespace conga::optim
