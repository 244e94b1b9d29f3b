// The example tests' own helper (example_runner.hpp): the scratch directory a test writes its
// files into is removed with them when the test ends, also when an ASSERT ends it early
// (issue 15: /tmp/conga_examples_* directories used to stay behind after every run).
#include "examples/example_runner.hpp"

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace {

namespace fs = std::filesystem;
using conga::test::scratch_directory;

TEST(ScratchDirectory, IsFreshAndIsRemovedWithItsFilesAtTheEndOfItsScope) {
  fs::path where;
  {
    const auto dir = scratch_directory("runner_scope");
    where = dir.path();
    EXPECT_TRUE(fs::is_directory(where));
    EXPECT_TRUE(fs::is_empty(where));
    fs::create_directories(dir / "a" / "b");
    std::ofstream(dir / "a" / "b" / "file.txt") << "x";
  }
  EXPECT_FALSE(fs::exists(where));
  // A directory left by a crashed run with the same name is emptied, not reused as it was.
  fs::create_directories(where / "stale");
  {
    const auto dir = scratch_directory("runner_scope");
    EXPECT_TRUE(fs::is_empty(dir.path()));
  }
  EXPECT_FALSE(fs::exists(where));
}

fs::path fatal_directory;  // EXPECT_FATAL_FAILURE's statement may use no local variable

TEST(ScratchDirectory, IsRemovedWhenAnAssertionEndsTheTestEarly) {
  EXPECT_FATAL_FAILURE(
      {
        const auto dir = scratch_directory("runner_fatal");
        fatal_directory = dir.path();
        std::ofstream(dir / "partial.json") << "{";
        ASSERT_TRUE(false) << "stopped early";
      },
      "stopped early");
  ASSERT_FALSE(fatal_directory.empty());
  EXPECT_FALSE(fs::exists(fatal_directory));
}

}  // namespace
