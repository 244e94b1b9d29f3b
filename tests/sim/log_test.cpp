// conga/sim/log.hpp: the sample log and its CSV.
#include "conga/sim/log.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include "conga/sim/rigid_plate_plant.hpp"
#include "sim/plant_fixtures.hpp"

namespace conga::sim {
namespace {

std::string expected_header() {
  std::string h = "t";
  for (const char* g : {"q", "qd", "tau"})
    for (const char* arm : {"1", "2"})
      for (const char* j : {"1", "2", "3", "4", "5", "6", "7"})
        h += std::string(",") + g + arm + "_" + j;
  return h +
         ",plate_x,plate_y,plate_z,plate_qw,plate_qx,plate_qy,plate_qz,tilt_deg,"
         "grasp1_err_m,grasp1_err_rad,grasp2_err_m,grasp2_err_rad,mpc_solve_ms,status";
}

/// A short closed-loop run (hold controller) recorded every step.
SampleLog run(int steps, std::size_t capacity) {
  RigidPlatePlant plant;
  EXPECT_EQ(plant.reset(test::home(), DualVector::Zero()), PlantStatus::ok);
  test::HoldController ctl(plant, 100.0, 10.0);
  SampleLog log(capacity);
  log.record(plant);
  for (int k = 0; k < steps; ++k) {
    DualVector tau = ctl.torque(plant, test::home());
    tau[0] = 200.0;  // saturates: the log shows the applied 87 N·m
    (void)plant.step(tau);
    log.record(plant, 0.5 * k);
  }
  return log;
}

TEST(SampleLog, TheHeaderHasExactlyTheDocumentedColumns) {
  const SampleLog log = run(0, 1);
  const std::string csv = log.csv();
  EXPECT_EQ(csv.substr(0, csv.find('\n')), expected_header());
  EXPECT_EQ(sample_log_columns().size(), SampleLog::numeric_columns + 1);
  EXPECT_EQ(sample_log_columns()[1], "q1_1");
  EXPECT_EQ(sample_log_columns()[29], "tau1_1");
  EXPECT_EQ(sample_log_columns()[43], "plate_x");
}

TEST(SampleLog, RowsHoldTheSampledValuesAndParseBackExactly) {
  const SampleLog log = run(20, 100);
  ASSERT_EQ(log.size(), 21u);
  EXPECT_EQ(log.value(0, 0), 0.0);
  EXPECT_EQ(log.value(20, 0), 20 * 0.001);
  EXPECT_EQ(log.value(20, 29), 87.0);                                     // tau1_1 after saturation
  EXPECT_TRUE(std::isnan(log.value(0, SampleLog::numeric_columns - 1)));  // no solve at t = 0
  EXPECT_EQ(log.value(3, SampleLog::numeric_columns - 1), 1.0);
  EXPECT_EQ(log.status(20), PlantStatus::ok);
  // Every line has one field per column; the numbers are the stored doubles, bit for bit.
  std::istringstream lines(log.csv());
  std::string line;
  std::getline(lines, line);
  for (std::size_t r = 0; std::getline(lines, line); ++r) {
    std::istringstream fields(line);
    std::string field;
    std::size_t c = 0;
    for (; std::getline(fields, field, ','); ++c) {
      if (c < SampleLog::numeric_columns) {
        const double parsed = std::strtod(field.c_str(), nullptr);
        if (std::isnan(log.value(r, c)))
          EXPECT_EQ(field, "nan");
        else
          EXPECT_EQ(parsed, log.value(r, c)) << r << "," << c;
      } else {
        EXPECT_EQ(field, "ok");
      }
    }
    EXPECT_EQ(c, SampleLog::numeric_columns + 1);
  }
}

TEST(SampleLog, TheSameRunGivesTheSameBytes) {
  EXPECT_EQ(run(50, 60).csv(), run(50, 60).csv());
  EXPECT_NE(run(50, 60).csv(), run(49, 60).csv());
}

TEST(SampleLog, AFullLogDropsAndCountsInsteadOfGrowing) {
  const SampleLog log = run(9, 5);
  EXPECT_EQ(log.size(), 5u);
  EXPECT_EQ(log.capacity(), 5u);
  EXPECT_EQ(log.dropped(), 5u);
  EXPECT_THROW((void)log.value(5, 0), std::out_of_range);
  const SampleLog sized(10.0, 0.001);
  EXPECT_EQ(sized.capacity(), 10001u);
}

TEST(SampleLog, TiltIsTheAngleOfTheNormalFromVertical) {
  EXPECT_EQ(tilt_degrees(Eigen::Quaterniond::Identity()), 0.0);
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 0).normalized()));
  EXPECT_NEAR(tilt_degrees(q), 0.3 * 180.0 / std::numbers::pi, 1e-12);
  const Eigen::Quaterniond yaw(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitZ()));
  EXPECT_NEAR(tilt_degrees(yaw), 0.0, 1e-12);
}

TEST(SampleLog, WriteCsvIsAtomic) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("conga_log_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const SampleLog log = run(3, 10);
  log.write_csv((dir / "run.csv").string());
  std::ifstream f(dir / "run.csv");
  std::stringstream s;
  s << f.rdbuf();
  EXPECT_EQ(s.str(), log.csv());
  EXPECT_THROW(log.write_csv((dir / "missing" / "run.csv").string()), FileWriteError);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace conga::sim
