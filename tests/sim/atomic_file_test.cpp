// conga/sim/atomic_file.hpp: a file is replaced completely or not at all.
#include "conga/sim/atomic_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <csignal>

#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

namespace conga::sim {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

/// A fresh directory under the system's temporary directory, removed afterwards.
struct ScratchDirectory {
  fs::path path;
  ScratchDirectory() {
    path = fs::temp_directory_path() /
           ("conga_atomic_file_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~ScratchDirectory() {
    std::error_code ec;
    fs::permissions(path, fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(path, ec);
  }
  /// Number of entries in the directory (temporaries left behind would show here).
  [[nodiscard]] long entries() const {
    return std::distance(fs::directory_iterator(path), fs::directory_iterator());
  }
};

TEST(AtomicFile, WritesAndReplacesAFileLeavingNoTemporary) {
  ScratchDirectory dir;
  const fs::path file = dir.path / "log.csv";
  write_file_atomically(file.string(), "first\n");
  EXPECT_EQ(read(file), "first\n");
  write_file_atomically(file.string(), std::string(100000, 'x'));
  EXPECT_EQ(read(file), std::string(100000, 'x'));
  write_file_atomically(file.string(), "");
  EXPECT_EQ(read(file), "");
  EXPECT_EQ(dir.entries(), 1);
  EXPECT_EQ(fs::status(file).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read |
                fs::perms::others_read);
}

TEST(AtomicFile, AMissingDirectoryThrowsNamingThePath) {
  ScratchDirectory dir;
  const std::string file = (dir.path / "no_such_dir" / "summary.json").string();
  try {
    write_file_atomically(file, "{}");
    FAIL() << "no exception";
  } catch (const FileWriteError& e) {
    EXPECT_EQ(e.path(), file);
    EXPECT_NE(std::string(e.what()).find("'" + file + "'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("No such file"), std::string::npos) << e.what();
  }
  EXPECT_THROW(write_file_atomically("", "x"), FileWriteError);
}

TEST(AtomicFile, AFailedWriteLeavesTheOldFileIntact) {
  if (::geteuid() == 0) GTEST_SKIP() << "root ignores directory permissions";
  ScratchDirectory dir;
  const fs::path file = dir.path / "summary.json";
  write_file_atomically(file.string(), "old contents\n");
  fs::permissions(dir.path, fs::perms::owner_read | fs::perms::owner_exec);  // read-only dir
  EXPECT_THROW(write_file_atomically(file.string(), "new contents\n"), FileWriteError);
  fs::permissions(dir.path, fs::perms::owner_all);
  EXPECT_EQ(read(file), "old contents\n");
  EXPECT_EQ(dir.entries(), 1);
}

TEST(AtomicFile, AWriteThatFailsHalfwayLeavesTheOldFileIntact) {
  // A file-size limit makes write(2) fail with EFBIG part way through (root included).
  ScratchDirectory dir;
  const fs::path file = dir.path / "run.csv";
  write_file_atomically(file.string(), "old contents\n");
  rlimit saved{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
  rlimit small = saved;
  small.rlim_cur = 4096;
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  bool threw = false;
  try {
    write_file_atomically(file.string(), std::string(100000, 'y'));
  } catch (const FileWriteError& e) {
    threw = true;
    EXPECT_NE(std::string(e.what()).find("too large"), std::string::npos) << e.what();
  }
  ::setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_TRUE(threw);
  EXPECT_EQ(read(file), "old contents\n");
  EXPECT_EQ(dir.entries(), 1);  // the temporary is gone
}

TEST(AtomicFile, ADirectoryInTheWayIsNotReplaced) {
  // rename() refuses to put a file over a directory: the write fails after the temporary was
  // written, and the temporary must not be left behind.
  ScratchDirectory dir;
  fs::create_directories(dir.path / "target");
  EXPECT_THROW(write_file_atomically((dir.path / "target").string(), "x"), FileWriteError);
  EXPECT_TRUE(fs::is_directory(dir.path / "target"));
  EXPECT_EQ(dir.entries(), 1);
}

TEST(AtomicFile, ANonRegularFileInTheWayIsRefused) {
  // Regression (issue 17): renaming over a device node would replace the node itself (and
  // libpng's writer unlinked it on failure when run as root).
  try {
    write_file_atomically("/dev/null", "x");
    ADD_FAILURE() << "no exception";
  } catch (const FileWriteError& e) {
    EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
    EXPECT_EQ(e.path(), "/dev/null");
  }
  struct stat status {};
  ASSERT_EQ(::stat("/dev/null", &status), 0);
  EXPECT_TRUE(S_ISCHR(status.st_mode));
}

TEST(AtomicFile, ASymbolicLinkIsFollowedAndKept) {
  ScratchDirectory dir;
  const fs::path file = dir.path / "real.json";
  const fs::path link = dir.path / "link.json";
  write_file_atomically(file.string(), "old\n");
  fs::create_symlink(file, link);
  write_file_atomically(link.string(), "new\n");
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(read(file), "new\n");
  EXPECT_EQ(dir.entries(), 2);
  fs::remove(file);  // now dangling: refused rather than replaced by a file
  EXPECT_THROW(write_file_atomically(link.string(), "x"), FileWriteError);
  EXPECT_TRUE(fs::is_symlink(link));
}

}  // namespace
}  // namespace conga::sim
