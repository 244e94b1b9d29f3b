#pragma once
// Command-line options shared by the example programs:
//   --json PATH      write the results as JSON
//   --png PATH       draw the figure (when conga was built with the renderer)
//   --solver NAME    lm (ours, default) or ceres
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace conga::examples {

struct Arguments {
  std::string json_path;
  std::string png_path;
  std::string solver = "lm";
};

/// True when the two paths name the same file (lexically, after making them absolute; or the same
/// existing file through links).
inline bool same_file(const std::string& a, const std::string& b) {
  namespace fs = std::filesystem;
  std::error_code error;
  if (fs::equivalent(a, b, error)) return true;
  return fs::absolute(a).lexically_normal() == fs::absolute(b).lexically_normal();
}

/// Parses argv; prints usage and throws std::invalid_argument on an unknown or incomplete option,
/// an empty path, or --json and --png naming the same file (one would overwrite the other).
inline Arguments parse_arguments(int argc, char** argv, const char* program) {
  Arguments a;
  auto usage = [&] {
    std::fprintf(stderr, "usage: %s [--json PATH] [--png PATH] [--solver lm|ceres]\n", program);
  };
  for (int i = 1; i < argc; ++i) {
    const std::string opt = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        usage();
        throw std::invalid_argument(opt + " needs a value");
      }
      return argv[++i];
    };
    auto path = [&]() -> std::string {
      std::string p = next();
      if (p.empty()) {
        usage();
        throw std::invalid_argument(opt + " needs a non-empty path");
      }
      return p;
    };
    if (opt == "--json") {
      a.json_path = path();
    } else if (opt == "--png") {
      a.png_path = path();
    } else if (opt == "--solver") {
      a.solver = next();
      if (a.solver != "lm" && a.solver != "ceres") {
        usage();
        throw std::invalid_argument("unknown solver '" + a.solver + "'");
      }
    } else if (opt == "--help" || opt == "-h") {
      usage();
      std::exit(0);
    } else {
      usage();
      throw std::invalid_argument("unknown option '" + opt + "'");
    }
  }
  if (!a.json_path.empty() && !a.png_path.empty() && same_file(a.json_path, a.png_path)) {
    usage();
    throw std::invalid_argument("--json and --png name the same file '" + a.json_path + "'");
  }
  return a;
}

}  // namespace conga::examples
