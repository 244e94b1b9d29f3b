#include "gl_api.hpp"

#include <cstdio>
#include <string>

#include "conga/render/error.hpp"

namespace conga::render::detail {

void GlApi::load(const Context& context) {
#define CONGA_GL_LOAD(type, member, symbol)                                                    \
  member = reinterpret_cast<type>(context.proc_address(symbol));                               \
  if (member == nullptr) {                                                                     \
    throw RenderError(std::string("conga::render: GL entry point ") + symbol +                 \
                      " not available from the " + std::string(to_string(context.backend())) + \
                      " context");                                                             \
  }
  CONGA_GL_FUNCTIONS(CONGA_GL_LOAD)
#undef CONGA_GL_LOAD
}

void check_gl(const GlApi& gl, const char* where) {
  const GLenum error = gl.GetError();
  if (error == GL_NO_ERROR) return;
  const char* name = "unknown";
  switch (error) {
    case GL_INVALID_ENUM:
      name = "GL_INVALID_ENUM";
      break;
    case GL_INVALID_VALUE:
      name = "GL_INVALID_VALUE";
      break;
    case GL_INVALID_OPERATION:
      name = "GL_INVALID_OPERATION";
      break;
    case GL_INVALID_FRAMEBUFFER_OPERATION:
      name = "GL_INVALID_FRAMEBUFFER_OPERATION";
      break;
    case GL_OUT_OF_MEMORY:
      name = "GL_OUT_OF_MEMORY";
      break;
    default:
      break;
  }
  char code[16];
  std::snprintf(code, sizeof code, "0x%04x", error);
  throw RenderError(std::string("conga::render: ") + where + ": GL error " + name + " (" + code +
                    ")");
}

}  // namespace conga::render::detail
