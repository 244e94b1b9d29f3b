#pragma once
// Internal: the back-end factories behind create_context(). Each returns a current context or
// throws ContextError whose message says why this back-end failed (no "tried" prefix).

#include <memory>

#include "conga/render/context.hpp"

namespace conga::render::detail {

std::unique_ptr<Context> create_osmesa_context();
std::unique_ptr<Context> create_egl_context();

}  // namespace conga::render::detail
