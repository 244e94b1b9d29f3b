#pragma once
// Private to conga_urdf. urdfdom reports every problem through console_bridge, which prints to
// stderr by default. While a ConsoleCapture lives, console_bridge's output goes into a list
// instead, so that the loader can put urdfdom's messages into its LoadError and keep the console
// quiet.
#include <mutex>
#include <string>
#include <vector>

namespace conga::urdf::detail {

class ConsoleCapture {
 public:
  /// Takes the process-wide load mutex, installs the capturing handler and makes sure errors and
  /// warnings reach it.
  ConsoleCapture();
  /// Puts back the handler and log level found at construction.
  ~ConsoleCapture();
  ConsoleCapture(const ConsoleCapture&) = delete;
  ConsoleCapture& operator=(const ConsoleCapture&) = delete;

  /// The error messages logged since construction (warnings and below are dropped), oldest first.
  [[nodiscard]] std::vector<std::string> errors() const;

 private:
  std::unique_lock<std::mutex> lock_;
  void* previous_handler_;  // console_bridge::OutputHandler*, kept opaque to spare the include
  int previous_level_;
};

}  // namespace conga::urdf::detail
