#pragma once
/// Whole-file writes that either complete or leave the old file alone.
///
/// The text goes to a fresh temporary file in the target's directory (same file system), is
/// flushed to disk, and only then renamed over the target — rename(2) replaces a file atomically on
/// POSIX systems, so a reader sees the old file or the new one, never half of one. On any failure
/// the temporary is removed, the target is untouched and `FileWriteError` names the path.
/// Off the control path (it allocates and may block on the disk).
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace conga::sim {

/// Writing a file failed. what() reads "conga::sim: cannot write '<path>': <reason>".
class FileWriteError : public std::runtime_error {
 public:
  FileWriteError(std::string path, const std::string& reason)
      : std::runtime_error("conga::sim: cannot write '" + path + "': " + reason),
        path_(std::move(path)) {}
  /// The file that was to be written.
  [[nodiscard]] const std::string& path() const noexcept { return path_; }

 private:
  std::string path_;
};

/// Replaces (or creates) the file at `path` with `contents`, atomically; mode 0644.
/// Throws FileWriteError when the directory is missing or not writable, the disk is full, etc.
inline void write_file_atomically(const std::string& path, std::string_view contents) {
  if (path.empty()) throw FileWriteError(path, "empty path");
  std::string temporary = path + ".tmp.XXXXXX";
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
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const int error = errno;
    ::unlink(temporary.c_str());
    throw FileWriteError(path, std::strerror(error));
  }
}

}  // namespace conga::sim
