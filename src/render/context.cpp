#include "conga/render/context.hpp"

#include <GL/glcorearb.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "conga/render/error.hpp"
#include "context_backends.hpp"

namespace conga::render {

std::string_view to_string(Backend backend) noexcept {
  switch (backend) {
    case Backend::automatic:
      return "automatic";
    case Backend::osmesa:
      return "osmesa";
    case Backend::egl:
      return "egl";
  }
  return "unknown";
}

bool backend_compiled_in(Backend backend) noexcept {
  switch (backend) {
    case Backend::automatic:
    case Backend::osmesa:
      return true;
    case Backend::egl:
      return CONGA_RENDER_HAVE_EGL != 0;
  }
  return false;
}

namespace {

// A context is only useful to us if it really is GL ≥ 3.3 core; some drivers hand out a lower
// version when asked for 3.3 instead of failing.
void require_gl_33(const Context& context) {
  const auto get_string = reinterpret_cast<PFNGLGETSTRINGPROC>(context.proc_address("glGetString"));
  if (get_string == nullptr) throw ContextError("glGetString not found");
  const auto* version = reinterpret_cast<const char*>(get_string(GL_VERSION));
  if (version == nullptr) throw ContextError("glGetString(GL_VERSION) returned NULL");
  int major = 0;
  int minor = 0;
  if (std::sscanf(version, "%d.%d", &major, &minor) != 2 || major * 10 + minor < 33) {
    throw ContextError(std::string("context has GL_VERSION '") + version + "', need 3.3 core");
  }
}

std::unique_ptr<Context> create_one(Backend backend) {
  std::unique_ptr<Context> context;
  if (backend == Backend::osmesa) {
    context = detail::create_osmesa_context();
  } else {
    context = detail::create_egl_context();
  }
  require_gl_33(*context);
  return context;
}

}  // namespace

std::unique_ptr<Context> create_context(Backend backend) {
  std::vector<Backend> order;
  if (backend == Backend::automatic) {
    const char* env = std::getenv("CONGA_RENDER_BACKEND");
    const std::string choice = env != nullptr ? env : "";
    if (choice == "osmesa") {
      order = {Backend::osmesa};
    } else if (choice == "egl") {
      order = {Backend::egl};
    } else if (choice.empty()) {
      order = {Backend::osmesa, Backend::egl};
    } else {
      throw ContextError("conga::render: CONGA_RENDER_BACKEND='" + choice +
                         "' is neither 'osmesa' nor 'egl'");
    }
  } else {
    order = {backend};
  }
  std::string failures;
  for (Backend candidate : order) {
    try {
      return create_one(candidate);
    } catch (const ContextError& error) {
      failures += "\n  " + std::string(to_string(candidate)) + ": " + error.what();
    }
  }
  throw ContextError("conga::render: no OpenGL 3.3 core context could be created; tried:" +
                     failures);
}

}  // namespace conga::render
