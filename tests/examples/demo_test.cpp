// The demo (examples/demo/demo.cpp): runs the four experiments, says that every claim holds,
// and writes the four pictures into the folder it names (default ./conga-demo-output).
#include <gtest/gtest.h>

#include <fstream>

#include "examples/example_runner.hpp"

namespace {

using namespace conga::test;
namespace fs = std::filesystem;

void expect_pictures(const fs::path& folder, const std::string& output) {
  if (!CONGA_TEST_HAVE_RENDER) {
    EXPECT_NE(output.find("no renderer"), std::string::npos) << output;
    return;
  }
  EXPECT_NE(output.find(fs::absolute(folder).string()), std::string::npos) << output;
  const std::pair<const char*, std::array<int, 2>> pictures[] = {{"reach_point.png", {960, 480}},
                                                                 {"reach_circle.png", {640, 480}},
                                                                 {"align_axes.png", {960, 480}},
                                                                 {"reach_plane.png", {640, 480}}};
  for (const auto& [name, size] : pictures) {
    EXPECT_EQ(png_size(folder / name), size) << name;
    EXPECT_LT(fs::file_size(folder / name), 200u * 1024u) << name;
  }
}

TEST(Demo, PrintsEveryClaimAndWritesThePicturesWhereItSays) {
  const auto dir = scratch_directory("demo");
  const fs::path folder = dir / "pictures";
  const ProgramRun run =
      run_program("'" + std::string(CONGA_DEMO_PROGRAM) + "' '" + folder.string() + "'");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  for (const char* heading : {"A. Reaching a point", "B. Reaching a circle", "C. Aligning axes",
                              "D. Reaching a plane", "All four claims hold."})
    EXPECT_NE(run.output.find(heading), std::string::npos) << heading << "\n" << run.output;
  expect_pictures(folder, run.output);
}

TEST(Demo, DefaultFolderIsUnderTheCurrentDirectory) {
  const auto dir = scratch_directory("demo_default");
  const ProgramRun run =
      run_program("cd '" + dir.string() + "' && '" + std::string(CONGA_DEMO_PROGRAM) + "'");
  EXPECT_NE(run.exit_code, 1) << run.output;
  if (CONGA_TEST_HAVE_RENDER) expect_pictures(dir / "conga-demo-output", run.output);
}

TEST(Demo, PicturesThatCannotBeWrittenGiveExitStatusThree) {
  // Regression (issue 17): the demo exited 0 when it could not write its pictures.
  if (!CONGA_TEST_HAVE_RENDER) GTEST_SKIP() << "conga was built without the renderer";
  const auto dir = scratch_directory("demo_unwritable");
  const fs::path in_the_way = dir / "pictures";
  std::ofstream(in_the_way) << "a file where the folder should be\n";
  const ProgramRun run =
      run_program("'" + std::string(CONGA_DEMO_PROGRAM) + "' '" + in_the_way.string() + "'");
  EXPECT_EQ(run.exit_code, 3) << run.output;
  EXPECT_NE(run.output.find("not written"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("All four claims hold."), std::string::npos) << run.output;
}

}  // namespace
