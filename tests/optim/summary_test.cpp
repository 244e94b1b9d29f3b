// conga/optim/summary.hpp: status names, the one-line report, reset keeping storage.
#include "conga/optim/summary.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

namespace conga::optim {
namespace {

TEST(Summary, EveryStatusHasItsName) {
  EXPECT_EQ(to_string(Status::converged), "converged");
  EXPECT_EQ(to_string(Status::max_iterations), "max_iterations");
  EXPECT_EQ(to_string(Status::stalled), "stalled");
  EXPECT_EQ(to_string(Status::infeasible), "infeasible");
  EXPECT_EQ(to_string(Status::bad_input), "bad_input");
  EXPECT_EQ(to_string(Status::numerical_failure), "numerical_failure");
}

TEST(Summary, BriefReportIsOneLineWithTheFacts) {
  Summary s;
  s.status = Status::converged;
  s.message = "gradient";
  s.iterations = 12;
  s.accepted_steps = 11;
  s.initial_cost = 0.031;
  s.final_cost = 1.2e-5;
  s.constraint_violation = 4e-12;
  s.gradient_norm = 8.1e-13;
  s.active_bounds = 2;
  const std::string line = s.brief_report();
  EXPECT_EQ(line.find('\n'), std::string::npos);
  EXPECT_EQ(line,
            "converged (gradient) after 12 iterations (11 accepted): cost 3.100e-02 -> 1.200e-05, "
            "|c| 4.00e-12, |g| 8.10e-13, 2 bounds active");
  EXPECT_TRUE(s.success());
}

TEST(Summary, HistoriesStopAtTheirLimit) {
  Summary s;
  s.reserve_history(std::numeric_limits<int>::max(), true);
  EXPECT_EQ(s.cost_history.capacity(), static_cast<std::size_t>(Summary::kMaxHistory));
  for (int i = 0; i < Summary::kMaxHistory + 10; ++i) s.record(1.0 * i, true, 2.0 * i);
  EXPECT_EQ(s.cost_history.size(), static_cast<std::size_t>(Summary::kMaxHistory));
  EXPECT_EQ(s.constraint_history.size(), static_cast<std::size_t>(Summary::kMaxHistory));
  EXPECT_EQ(s.cost_history.back(), Summary::kMaxHistory - 1.0);
}

TEST(Summary, DetailFollowsTheBriefReport) {
  Summary s;
  s.detail = "ceres: some reason";
  const std::string report = s.brief_report();
  EXPECT_EQ(report.substr(report.size() - 20), ": ceres: some reason");
  s.reset();
  EXPECT_TRUE(s.detail.empty());
}

TEST(Summary, BriefReportNamesTheDominantTerm) {
  Summary s;
  s.status = Status::infeasible;
  s.dominant_term = "reach";
  s.dominant_value = 0.25;
  const std::string report = s.brief_report();
  EXPECT_NE(report.find("; dominated by 'reach' (2.50e-01)"), std::string::npos) << report;
  s.reset();
  EXPECT_TRUE(s.dominant_term.empty());
  EXPECT_EQ(s.dominant_value, 0.0);
  EXPECT_EQ(s.brief_report().find("dominated"), std::string::npos);
}

TEST(Summary, ResetKeepsTheHistoryStorage) {
  Summary s;
  s.cost_history.reserve(64);
  s.cost_history.assign(10, 1.0);
  s.constraint_history.reserve(64);
  s.constraint_history.assign(10, 1.0);
  s.status = Status::converged;
  s.iterations = 9;
  s.reset();
  EXPECT_TRUE(s.cost_history.empty());
  EXPECT_TRUE(s.constraint_history.empty());
  EXPECT_GE(s.cost_history.capacity(), 64u);
  EXPECT_GE(s.constraint_history.capacity(), 64u);
  EXPECT_EQ(s.status, Status::bad_input);
  EXPECT_EQ(s.iterations, 0);
  EXPECT_TRUE(std::isnan(s.final_cost));
  EXPECT_FALSE(s.success());
  EXPECT_EQ(s.message, "not solved");
}

}  // namespace
}  // namespace conga::optim
