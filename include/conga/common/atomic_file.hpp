#pragma once
/// Whole-file writes that either complete or leave the old file alone, for every module that
/// writes files (sim's CSV and JSON, render's PNGs, the examples): the lowest layer, so that
/// render, which may not include sim, shares it.
///
/// The bytes go to a fresh temporary file in the target's directory (same file system), are
/// flushed to disk, and only then renamed over the target — rename(2) replaces a file atomically
/// on POSIX systems, so a reader sees the old file or the new one, never half of one. On any
/// failure the temporary is removed, the target is untouched and `FileWriteError` names the path.
/// A target that exists and is not a regular file (a device node, a FIFO, a directory) is
/// refused before anything is written: renaming over it would replace the node itself. A
/// symbolic link is followed, so the file it names is replaced and the link kept.
/// Off any control path (it allocates and may block on the disk).
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace conga {

/// Writing a file failed. what() reads "conga: cannot write '<path>': <reason>".
class FileWriteError : public std::runtime_error {
 public:
  FileWriteError(std::string path, const std::string& reason)
      : std::runtime_error("conga: cannot write '" + path + "': " + reason),
        path_(std::move(path)) {}
  /// The file that was to be written.
  [[nodiscard]] const std::string& path() const noexcept { return path_; }

 private:
  std::string path_;
};

namespace detail {

/// The file a write to `path` replaces: `path` itself, or what a symbolic link there resolves to.
/// Throws when something other than a regular file is in the way.
inline std::string write_target(const std::string& path) {
  struct stat status {};
  if (::stat(path.c_str(), &status) != 0) {
    if (errno == ENOENT) {
      // A dangling symbolic link would be replaced by the file; refuse it like other oddities.
      if (::lstat(path.c_str(), &status) == 0)
        throw FileWriteError(path, "a symbolic link to a missing file is in the way");
      return path;
    }
    throw FileWriteError(path, std::strerror(errno));
  }
  if (!S_ISREG(status.st_mode))
    throw FileWriteError(
        path, S_ISDIR(status.st_mode) ? "is a directory" : "exists and is not a regular file");
  if (::lstat(path.c_str(), &status) == 0 && S_ISLNK(status.st_mode)) {
    char resolved[PATH_MAX];
    if (::realpath(path.c_str(), resolved) == nullptr)
      throw FileWriteError(path, std::strerror(errno));
    return resolved;
  }
  return path;
}

}  // namespace detail

/// Replaces (or creates) the file at `path` with `contents`, atomically; mode 0644.
/// Throws FileWriteError when the path is empty, the directory is missing or not writable, the
/// disk is full, a non-regular file is in the way, etc.
inline void write_file_atomically(const std::string& path, std::string_view contents) {
  if (path.empty()) throw FileWriteError(path, "empty path");
  const std::string target = detail::write_target(path);
  std::string temporary = target + ".tmp.XXXXXX";
  const int fd = ::mkstemp(temporary.data());
  if (fd < 0) throw FileWriteError(path, std::strerror(errno));
  const auto fail = [&](int error) {
    ::close(fd);
    ::unlink(temporary.c_str());
    throw FileWriteError(path, std::strerror(error));
  };
  const char* data = contents.data();
  std::size_t left = contents.size();
  while (left > 0) {
    const ::ssize_t n = ::write(fd, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail(errno);
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fchmod(fd, 0644) != 0) fail(errno);
  if (::fsync(fd) != 0) fail(errno);
  if (::close(fd) != 0) {
    const int error = errno;
    ::unlink(temporary.c_str());
    throw FileWriteError(path, std::strerror(error));
  }
  if (std::rename(temporary.c_str(), target.c_str()) != 0) {
    const int error = errno;
    ::unlink(temporary.c_str());
    throw FileWriteError(path, std::strerror(error));
  }
}

}  // namespace conga
