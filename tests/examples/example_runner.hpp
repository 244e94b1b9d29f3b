#pragma once
// Helpers for the tests of the example programs: run a program, read its JSON, and recompute the
// geometry a claim is about from the joint vectors and the rig the JSON carries, with conga's
// kinematics of a Panda (independently of the example's own code).
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>
#include <Eigen/Geometry>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <system_error>

#include <conga/algebra/eigen.hpp>
#include <conga/robots.hpp>

namespace conga::test {

using nlohmann::json;
using Joints = Eigen::Matrix<double, 7, 1>;

/// What a program printed and how it ended.
struct ProgramRun {
  int exit_code = -1;
  std::string output;  ///< stdout and stderr
};

/// Runs `command` through the shell with stderr folded into stdout.
/// Mesa's software rasteriser with 2 threads (the renderer's documented test setting) unless the
/// caller chose otherwise.
inline ProgramRun run_program(const std::string& command) {
  setenv("GALLIUM_DRIVER", "llvmpipe", 0);
  setenv("LP_NUM_THREADS", "2", 0);
  ProgramRun run;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return run;
  std::array<char, 512> buffer{};
  while (std::fgets(buffer.data(), static_cast<int>(buffer.size()), pipe) != nullptr)
    run.output += buffer.data();
  const int status = pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

/// A fresh, empty directory for one test's files, removed with everything in it when the object
/// goes out of scope: at the end of the test, and also when an ASSERT ends it early or it throws
/// (only a crash of the test program leaves it behind). Hold it in a local (`const auto dir =
/// scratch_directory(…)`), not in a copied std::filesystem::path, which would outlive it.
class ScratchDirectory {
 public:
  explicit ScratchDirectory(const std::string& name)
      : path_(std::filesystem::temp_directory_path() /
              ("conga_examples_" + name + "_" + std::to_string(getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDirectory() {
    std::error_code ignored;  // a destructor must not throw; a leftover is only untidy
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;

  [[nodiscard]] const std::filesystem::path& path() const noexcept { return path_; }
  operator const std::filesystem::path&() const& noexcept { return path_; }  // NOLINT: a path
  // `std::filesystem::path dir = scratch_directory(…)` would remove the directory at once.
  operator const std::filesystem::path&() const&& = delete;
  [[nodiscard]] std::filesystem::path operator/(const std::filesystem::path& p) const {
    return path_ / p;
  }
  [[nodiscard]] std::string string() const { return path_.string(); }

 private:
  std::filesystem::path path_;
};

inline ScratchDirectory scratch_directory(const std::string& name) {
  return ScratchDirectory(name);
}

inline json read_json(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  return json::parse(in);
}

/// Runs `program --solver <solver> --json <dir>/<name>.json` and returns the JSON; fails the test
/// (and returns null) when the program does not write it.
inline json run_example(const std::string& program,
                        const std::string& solver,
                        const std::filesystem::path& dir,
                        ProgramRun* run_out = nullptr) {
  const std::filesystem::path json_path = dir / (solver + ".json");
  const ProgramRun run =
      run_program("'" + program + "' --solver " + solver + " --json '" + json_path.string() + "'");
  if (run_out != nullptr) *run_out = run;
  if (!std::filesystem::exists(json_path)) {
    ADD_FAILURE() << program << " --solver " << solver << " wrote no JSON; exit " << run.exit_code
                  << ", output:\n"
                  << run.output;
    return json();
  }
  return read_json(json_path);
}

inline Joints joints(const json& j) {
  Joints q;
  for (int i = 0; i < 7; ++i) q[i] = j.at(static_cast<std::size_t>(i)).get<double>();
  return q;
}

inline Eigen::Vector3d vector3(const json& j) {
  return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()};
}

inline Eigen::Matrix4d matrix4(const json& j) {
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      m(r, c) = j.at(static_cast<std::size_t>(r)).at(static_cast<std::size_t>(c)).get<double>();
  return m;
}

/// The two arms as the JSON's `rig` describes them: a Panda up to its flange, placed at base1 /
/// base2, with flange_to_ee as tool.
struct JsonRig {
  Chain<double, 7> arm1, arm2;

  explicit JsonRig(const json& rig)
      : arm1(robots::franka_panda<double>(robots::PandaEndEffector::flange)), arm2(arm1) {
    const Motor<double> flange_to_ee = motor_from_matrix(matrix4(rig.at("flange_to_ee")));
    arm1.set_base(motor_from_matrix(matrix4(rig.at("base1"))));
    arm2.set_base(motor_from_matrix(matrix4(rig.at("base2"))));
    arm1.set_tool(arm1.tool() * flange_to_ee);
    arm2.set_tool(arm2.tool() * flange_to_ee);
  }

  /// End-effector pose of arm k (1 or 2) at joint vector q.
  [[nodiscard]] Eigen::Isometry3d pose(int k, const Joints& q) const {
    return to_isometry(k == 1 ? arm1.end_effector(q) : arm2.end_effector(q));
  }
  [[nodiscard]] Eigen::Vector3d position(int k, const Joints& q) const {
    return pose(k, q).translation();
  }
};

/// Every number of a solution is finite and the joints are within the Panda's limits.
inline void expect_valid_solution(const json& run, const JsonRig& rig, const std::string& what) {
  for (const char* key : {"q1", "q2", "q1_initial", "q2_initial"}) {
    ASSERT_TRUE(run.contains(key)) << what << ": no " << key;
    for (const json& v : run.at(key))
      ASSERT_TRUE(v.is_number()) << what << ": " << key << " has " << v;
  }
  EXPECT_TRUE(rig.arm1.within(joints(run.at("q1")), 1e-12)) << what << ": q1 outside the limits";
  EXPECT_TRUE(rig.arm2.within(joints(run.at("q2")), 1e-12)) << what << ": q2 outside the limits";
  ASSERT_TRUE(run.at("final_cost").is_number())
      << what << ": final_cost is " << run.at("final_cost");
  EXPECT_TRUE(run.at("iterations").is_number_integer()) << what;
  EXPECT_TRUE(run.at("status").is_string()) << what;
}

/// Width and height from a PNG file's IHDR chunk (no libpng needed); {0, 0} if not a PNG.
inline std::array<int, 2> png_size(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::array<unsigned char, 24> head{};
  if (!in.read(reinterpret_cast<char*>(head.data()), head.size())) return {0, 0};
  const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  for (int i = 0; i < 8; ++i)
    if (head[static_cast<std::size_t>(i)] != signature[i]) return {0, 0};
  const auto be32 = [&](int at) {
    int v = 0;
    for (int i = 0; i < 4; ++i) v = (v << 8) | head[static_cast<std::size_t>(at + i)];
    return v;
  };
  return {be32(16), be32(20)};
}

}  // namespace conga::test
