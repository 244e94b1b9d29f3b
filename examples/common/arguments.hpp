#pragma once
// Command-line options shared by the example programs:
//   --json PATH      write the results as JSON
//   --png PATH       draw the figure (when conga was built with the renderer)
//   --solver NAME    lm (ours, default) or ceres
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace conga::examples {

struct Arguments {
  std::string json_path;
  std::string png_path;
  std::string solver = "lm";
};

/// Parses argv; prints usage and throws std::invalid_argument on an unknown or incomplete option.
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
    if (opt == "--json") {
      a.json_path = next();
    } else if (opt == "--png") {
      a.png_path = next();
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
  return a;
}

}  // namespace conga::examples
