#include "console_capture.hpp"

#include <console_bridge/console.h>

namespace conga::urdf::detail {
namespace {

std::mutex& load_mutex() {
  static std::mutex mutex;
  return mutex;
}

// One handler for the whole process, never destroyed: console_bridge keeps a raw pointer to the
// "previous" handler, so a handler that died with a ConsoleCapture could be reinstated later by
// someone calling console_bridge::restorePreviousOutputHandler(). While no capture is active the
// handler behaves like console_bridge's default one (stderr/stdout).
class CapturingHandler final : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text,
           console_bridge::LogLevel level,
           const char* filename,
           int line) override {
    std::lock_guard<std::mutex> guard(mutex_);
    if (!active_) {
      fallback_.log(text, level, filename, line);
      return;
    }
    // A flood of messages (a fuzzed file with thousands of bad elements) must not grow without
    // bound: the first few say what is wrong.
    constexpr std::size_t kMaxMessages = 64;
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && errors_.size() < kMaxMessages) {
      errors_.push_back(text);
    }
  }

  void start() {
    std::lock_guard<std::mutex> guard(mutex_);
    errors_.clear();
    active_ = true;
  }
  void stop() {
    std::lock_guard<std::mutex> guard(mutex_);
    active_ = false;
  }
  std::vector<std::string> errors() const {
    std::lock_guard<std::mutex> guard(mutex_);
    return errors_;
  }

 private:
  mutable std::mutex mutex_;
  bool active_ = false;
  std::vector<std::string> errors_;
  console_bridge::OutputHandlerSTD fallback_;
};

CapturingHandler& capturing_handler() {
  static CapturingHandler* handler = new CapturingHandler();  // intentionally immortal
  return *handler;
}

}  // namespace

ConsoleCapture::ConsoleCapture()
    : lock_(load_mutex()),
      previous_handler_(console_bridge::getOutputHandler()),
      previous_level_(static_cast<int>(console_bridge::getLogLevel())) {
  capturing_handler().start();
  console_bridge::useOutputHandler(&capturing_handler());
  // Errors must reach the handler even if the application silenced console_bridge.
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_WARN);
}

ConsoleCapture::~ConsoleCapture() {
  console_bridge::setLogLevel(static_cast<console_bridge::LogLevel>(previous_level_));
  auto* previous = static_cast<console_bridge::OutputHandler*>(previous_handler_);
  if (previous != nullptr) {
    console_bridge::useOutputHandler(previous);
  } else {
    console_bridge::noOutputHandler();
  }
  capturing_handler().stop();
}

std::vector<std::string> ConsoleCapture::errors() const {
  return capturing_handler().errors();
}

}  // namespace conga::urdf::detail
