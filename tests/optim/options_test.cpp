// conga/optim/options.hpp: the defaults are valid, every out-of-range field is caught, and the
// solver answers invalid options with bad_input.
#include "conga/optim/options.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "conga/optim/solver.hpp"
#include "optim/small_solvers.hpp"

namespace conga::optim {
namespace options_test {  // named: compiled with the module's other tests

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(Options, DefaultsAreValid) {
  EXPECT_TRUE(Options{}.is_valid());
}

TEST(Options, EveryOutOfRangeFieldIsInvalid) {
  struct Case {
    std::string what;
    std::function<void(Options&)> spoil;
  };
  const std::vector<Case> cases = {
      {"max_iterations < 0", [](Options& o) { o.max_iterations = -1; }},
      {"function_tolerance < 0", [](Options& o) { o.function_tolerance = -1e-3; }},
      {"function_tolerance NaN", [](Options& o) { o.function_tolerance = kNaN; }},
      {"gradient_tolerance < 0", [](Options& o) { o.gradient_tolerance = -1.0; }},
      {"parameter_tolerance inf", [](Options& o) { o.parameter_tolerance = kInf; }},
      {"constraint_tolerance NaN", [](Options& o) { o.constraint_tolerance = kNaN; }},
      {"initial_damping 0", [](Options& o) { o.initial_damping = 0.0; }},
      {"initial_damping above max", [](Options& o) { o.initial_damping = 1e20; }},
      {"initial_damping below min", [](Options& o) { o.initial_damping = 1e-20; }},
      {"damping_increase_factor 1", [](Options& o) { o.damping_increase_factor = 1.0; }},
      {"damping_decrease_factor 1", [](Options& o) { o.damping_decrease_factor = 1.0; }},
      {"damping_decrease_factor 0", [](Options& o) { o.damping_decrease_factor = 0.0; }},
      {"min_damping NaN", [](Options& o) { o.min_damping = kNaN; }},
      {"max_damping 0", [](Options& o) { o.max_damping = 0.0; }},
      {"min_diagonal > max_diagonal", [](Options& o) { o.min_diagonal = 1e40; }},
      {"max_diagonal NaN", [](Options& o) { o.max_diagonal = kNaN; }},
      {"min_relative_diagonal < 0", [](Options& o) { o.min_relative_diagonal = -0.1; }},
      {"min_relative_diagonal > 1", [](Options& o) { o.min_relative_diagonal = 1.5; }},
      {"min_relative_decrease 0", [](Options& o) { o.min_relative_decrease = 0.0; }},
      {"min_relative_decrease 1", [](Options& o) { o.min_relative_decrease = 1.0; }},
      {"max_invalid_steps 0", [](Options& o) { o.max_invalid_steps = 0; }},
      {"initial_penalty < 0", [](Options& o) { o.initial_penalty = -1.0; }},
      {"initial_penalty above max", [](Options& o) { o.initial_penalty = 1e20; }},
      {"penalty_increase_factor 1", [](Options& o) { o.penalty_increase_factor = 1.0; }},
      {"max_penalty inf", [](Options& o) { o.max_penalty = kInf; }},
      {"feasibility_decrease 1", [](Options& o) { o.feasibility_decrease = 1.0; }},
      {"infeasibility_tolerance 0", [](Options& o) { o.infeasibility_tolerance = 0.0; }},
      {"infeasibility_tolerance 1", [](Options& o) { o.infeasibility_tolerance = 1.0; }},
  };
  for (const Case& c : cases) {
    Options o;
    c.spoil(o);
    EXPECT_FALSE(o.is_valid()) << c.what;
  }
}

TEST(Options, SolverRejectsInvalidOptions) {
  Problem<1> problem;
  problem.add_residual(1, [](const Vector<1>& q, ValueRef r, JacobianRef<1>* J) {
    r = q;
    if (J != nullptr) J->setOnes();
  });
  Options o;
  o.gradient_tolerance = kNaN;
  Vector<1> q(3.0);
  const Summary s = solve(problem, q, o);
  EXPECT_EQ(s.status, Status::bad_input);
  EXPECT_EQ(s.message, "invalid options");
  EXPECT_EQ(q[0], 3.0);
}

TEST(Options, ZeroIterationsEvaluatesOnlyTheStart) {
  Problem<1> problem;
  problem.add_residual(1, [](const Vector<1>& q, ValueRef r, JacobianRef<1>* J) {
    r = q;
    if (J != nullptr) J->setOnes();
  });
  Options o;
  o.max_iterations = 0;
  Vector<1> q(3.0);
  const Summary s = solve(problem, q, o);
  EXPECT_EQ(s.status, Status::max_iterations);
  EXPECT_EQ(s.iterations, 0);
  EXPECT_EQ(s.evaluations, 1);
  EXPECT_EQ(q[0], 3.0);
  EXPECT_DOUBLE_EQ(s.final_cost, 4.5);
}

}  // namespace options_test
}  // namespace conga::optim
