#include <conga/urdf/load_error.hpp>

#include <utility>

namespace conga::urdf {

LoadError::LoadError(std::string source, std::string element, std::string detail)
    : std::runtime_error(source + ": " + element + ": " + detail),
      source_(std::move(source)),
      element_(std::move(element)),
      detail_(std::move(detail)) {}

}  // namespace conga::urdf
