// examples/balance_plate (experiment D, the main demo): its claims from its own JSON and CSV, a
// bit-reproducible log, the outputs (plots, video), and bad input of every kind.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "examples/example_runner.hpp"

namespace {

using conga::test::json;
using conga::test::run_program;
using conga::test::scratch_directory;

const std::string program = CONGA_BALANCE_PLATE_PROGRAM;

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(BalancePlateProgram, DefaultRunHoldsEveryClaimAndWritesItsFigures) {
  const auto dir = scratch_directory("balance_plate_default");
  const auto run =
      run_program("'" + program + "' --duration 4.6 --json '" + (dir / "run.json").string() +
                  "' --csv '" + (dir / "run.csv").string() + "'");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("claims: hold"), std::string::npos) << run.output;
  const json j = conga::test::read_json(dir / "run.json");
  for (const char* key :
       {"hold_max_tilt_deg", "push_max_tilt_deg", "tilt_1s_after_push_deg",
        "hold_max_grasp_error_m", "hold_max_grasp_error_rad", "lift_height_m",
        "torque_limit_violations", "realtime_factor", "mpc_max_solve_ms", "push", "rig"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_LE(j["hold_max_tilt_deg"].get<double>(), 1.0);
  EXPECT_LE(j["push_max_tilt_deg"].get<double>(), 5.0);
  EXPECT_LE(j["tilt_1s_after_push_deg"].get<double>(), 1.0);
  EXPECT_LE(j["hold_max_grasp_error_m"].get<double>(), 2e-3);
  EXPECT_LE(j["hold_max_grasp_error_rad"].get<double>(), 0.01);
  EXPECT_NEAR(j["lift_height_m"].get<double>(), 0.2, 0.005);
  EXPECT_EQ(j["torque_limit_violations"].get<long>(), 0);
  EXPECT_EQ(j["push"]["hand"], "hand1");
  EXPECT_DOUBLE_EQ(j["push"]["start"].get<double>(), 3.0);
  EXPECT_EQ(j["rig"]["base1"].size(), 8u);
  // The CSV: the header names the columns others re-check the run with; 4600 samples.
  std::ifstream csv(dir / "run.csv");
  std::string header;
  std::getline(csv, header);
  for (const char* column : {"t,", "q1_1,", "q2_7,", "tau1_1,", "tau2_7,", "plate_x,", "plate_qw,",
                             "plate_qz,", "tilt_deg,"})
    EXPECT_NE(header.find(column), std::string::npos) << column;
  long rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_EQ(rows, 4600);
}

TEST(BalancePlateProgram, TheSameSeedGivesTheSameLogBitForBit) {
  const auto dir = scratch_directory("balance_plate_seed");
  const auto base = "'" + program + "' --duration 0.8 --no-push --noise 1e-4 ";
  ASSERT_EQ(run_program(base + "--seed 7 --csv '" + (dir / "a.csv").string() + "'").exit_code, 0);
  ASSERT_EQ(run_program(base + "--seed 7 --csv '" + (dir / "b.csv").string() + "'").exit_code, 0);
  ASSERT_EQ(run_program(base + "--seed 8 --csv '" + (dir / "c.csv").string() + "'").exit_code, 0);
  const std::string a = read_text(dir / "a.csv");
  EXPECT_GT(a.size(), 1000u);
  EXPECT_EQ(a, read_text(dir / "b.csv"));
  EXPECT_NE(a, read_text(dir / "c.csv"));
}

TEST(BalancePlateProgram, WritesPlotsAndAVideo) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) GTEST_SKIP() << "no gnuplot";
  const auto dir = scratch_directory("balance_plate_outputs");
  std::string command =
      "'" + program + "' --duration 0.5 --no-push --plots '" + (dir / "plots").string() + "'";
  if (CONGA_TEST_HAVE_RENDER) command += " --video '" + (dir / "run.mp4").string() + "'";
  const auto run = run_program(command);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  for (const char* png :
       {"tilt.png", "grasp_error.png", "height.png", "torques.png", "mpc_solve_time.png"}) {
    const auto p = dir / "plots" / png;
    ASSERT_TRUE(std::filesystem::exists(p)) << p;
    EXPECT_EQ(read_text(p).substr(1, 3), "PNG");
  }
  if (CONGA_TEST_HAVE_RENDER) {
    const bool mp4 = std::filesystem::exists(dir / "run.mp4");
    const bool frames = std::filesystem::exists(dir / "run.mp4.frames" / "frame_00000.png");
    EXPECT_TRUE(mp4 || frames) << run.output;
  }
}

TEST(BalancePlateProgram, BadArgumentsAreRejectedWithStatus2) {
  for (const char* args :
       {"--json ''", "--csv x.csv --json x.csv", "--duration nan", "--duration -1",
        "--push 3 1 0 0 1 1", "--push 1 1 0", "--bogus", "--plate-mass 0"}) {
    const auto run = run_program("'" + program + "' " + args);
    EXPECT_EQ(run.exit_code, 2) << args << "\n" << run.output;
    EXPECT_NE(run.output.find("usage"), std::string::npos) << args;
  }
}

TEST(BalancePlateProgram, AnUnwritableOutputIsReportedAndLeavesNoPartialFile) {
  const auto dir = scratch_directory("balance_plate_unwritable");
  { std::ofstream(dir / "not_a_dir") << "x"; }
  const auto bad = dir / "not_a_dir" / "run.csv";
  const auto run =
      run_program("'" + program + "' --duration 0.2 --no-push --csv '" + bad.string() + "'");
  EXPECT_EQ(run.exit_code, 3) << run.output;
  EXPECT_NE(run.output.find("not_a_dir"), std::string::npos) << run.output;
  EXPECT_EQ(read_text(dir / "not_a_dir"), "x");
}

TEST(BalancePlateProgram, AnAbsurdPushOrPlateEndsWithAStatusNotACrash) {
  for (const char* args :
       {"--push 1 1e6 0 0 0.5 0.2 --duration 1.5", "--plate-mass 300 --duration 2"}) {
    const auto run = run_program("'" + program + "' " + args);
    EXPECT_EQ(run.exit_code, 1) << args << "\n" << run.output;
    EXPECT_NE(run.output.find("claims: FAIL"), std::string::npos) << args << "\n" << run.output;
    EXPECT_EQ(run.output.find("nan"), std::string::npos) << args << "\n" << run.output;
  }
}

}  // namespace
