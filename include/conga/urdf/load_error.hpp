#pragma once
/// The one exception type of the URDF loader.
#include <stdexcept>
#include <string>

namespace conga::urdf {

/// Thrown by every loader function of `conga::urdf` when the input cannot become a chain.
///
/// `what()` reads `<source>: <element>: <detail>`, where
/// - `source()` is the file path as given, or `"<string>"` (or the name passed by the caller) for
///   text loaded from memory;
/// - `element()` names the offending thing: `"file"`, `"XML"`, `"<robot>"`, `"link 'name'"`,
///   `"joint 'name'"` (with `(line N)` when the loader knows the line), or an option such as
///   `"option tip_link"`;
/// - `detail()` says what is wrong with it, and for errors found by urdfdom carries urdfdom's own
///   messages (which otherwise go to the console; the loader captures them).
class LoadError : public std::runtime_error {
 public:
  LoadError(std::string source, std::string element, std::string detail);

  [[nodiscard]] const std::string& source() const noexcept { return source_; }
  [[nodiscard]] const std::string& element() const noexcept { return element_; }
  [[nodiscard]] const std::string& detail() const noexcept { return detail_; }

 private:
  std::string source_;
  std::string element_;
  std::string detail_;
};

}  // namespace conga::urdf
