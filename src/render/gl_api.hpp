#pragma once
// Internal: our own tiny GL loader. Exactly the entry points the renderer uses, fetched from the
// context's get-proc-address (OSMesaGetProcAddress / eglGetProcAddress), one table per context —
// two back-ends in one process hand out different function addresses.
#include <GL/glcorearb.h>

#include "conga/render/context.hpp"

namespace conga::render::detail {

// (pointer type, member name, GL symbol)
#define CONGA_GL_FUNCTIONS(X)                                                               \
  X(PFNGLGETSTRINGPROC, GetString, "glGetString")                                           \
  X(PFNGLGETERRORPROC, GetError, "glGetError")                                              \
  X(PFNGLGETINTEGERVPROC, GetIntegerv, "glGetIntegerv")                                     \
  X(PFNGLVIEWPORTPROC, Viewport, "glViewport")                                              \
  X(PFNGLCLEARCOLORPROC, ClearColor, "glClearColor")                                        \
  X(PFNGLCLEARDEPTHPROC, ClearDepth, "glClearDepth")                                        \
  X(PFNGLCLEARPROC, Clear, "glClear")                                                       \
  X(PFNGLENABLEPROC, Enable, "glEnable")                                                    \
  X(PFNGLDISABLEPROC, Disable, "glDisable")                                                 \
  X(PFNGLDEPTHFUNCPROC, DepthFunc, "glDepthFunc")                                           \
  X(PFNGLDEPTHMASKPROC, DepthMask, "glDepthMask")                                           \
  X(PFNGLCOLORMASKPROC, ColorMask, "glColorMask")                                           \
  X(PFNGLSTENCILFUNCPROC, StencilFunc, "glStencilFunc")                                     \
  X(PFNGLSTENCILOPPROC, StencilOp, "glStencilOp")                                           \
  X(PFNGLSTENCILMASKPROC, StencilMask, "glStencilMask")                                     \
  X(PFNGLCLEARSTENCILPROC, ClearStencil, "glClearStencil")                                  \
  X(PFNGLBLENDFUNCSEPARATEPROC, BlendFuncSeparate, "glBlendFuncSeparate")                   \
  X(PFNGLPIXELSTOREIPROC, PixelStorei, "glPixelStorei")                                     \
  X(PFNGLREADPIXELSPROC, ReadPixels, "glReadPixels")                                        \
  X(PFNGLFINISHPROC, Finish, "glFinish")                                                    \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers, "glGenFramebuffers")                         \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers, "glDeleteFramebuffers")                \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer, "glBindFramebuffer")                         \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus, "glCheckFramebufferStatus")    \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer, "glFramebufferRenderbuffer") \
  X(PFNGLBLITFRAMEBUFFERPROC, BlitFramebuffer, "glBlitFramebuffer")                         \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers, "glGenRenderbuffers")                      \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers, "glDeleteRenderbuffers")             \
  X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer, "glBindRenderbuffer")                      \
  X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, RenderbufferStorageMultisample,                \
    "glRenderbufferStorageMultisample")                                                     \
  X(PFNGLCREATESHADERPROC, CreateShader, "glCreateShader")                                  \
  X(PFNGLSHADERSOURCEPROC, ShaderSource, "glShaderSource")                                  \
  X(PFNGLCOMPILESHADERPROC, CompileShader, "glCompileShader")                               \
  X(PFNGLGETSHADERIVPROC, GetShaderiv, "glGetShaderiv")                                     \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog, "glGetShaderInfoLog")                      \
  X(PFNGLDELETESHADERPROC, DeleteShader, "glDeleteShader")                                  \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram, "glCreateProgram")                               \
  X(PFNGLATTACHSHADERPROC, AttachShader, "glAttachShader")                                  \
  X(PFNGLBINDATTRIBLOCATIONPROC, BindAttribLocation, "glBindAttribLocation")                \
  X(PFNGLLINKPROGRAMPROC, LinkProgram, "glLinkProgram")                                     \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv, "glGetProgramiv")                                  \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog, "glGetProgramInfoLog")                   \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram, "glDeleteProgram")                               \
  X(PFNGLUSEPROGRAMPROC, UseProgram, "glUseProgram")                                        \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation, "glGetUniformLocation")                \
  X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv, "glUniformMatrix4fv")                      \
  X(PFNGLUNIFORMMATRIX3FVPROC, UniformMatrix3fv, "glUniformMatrix3fv")                      \
  X(PFNGLUNIFORM4FVPROC, Uniform4fv, "glUniform4fv")                                        \
  X(PFNGLUNIFORM3FVPROC, Uniform3fv, "glUniform3fv")                                        \
  X(PFNGLUNIFORM1FPROC, Uniform1f, "glUniform1f")                                           \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays, "glGenVertexArrays")                         \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays, "glDeleteVertexArrays")                \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray, "glBindVertexArray")                         \
  X(PFNGLGENBUFFERSPROC, GenBuffers, "glGenBuffers")                                        \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers, "glDeleteBuffers")                               \
  X(PFNGLBINDBUFFERPROC, BindBuffer, "glBindBuffer")                                        \
  X(PFNGLBUFFERDATAPROC, BufferData, "glBufferData")                                        \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer, "glVertexAttribPointer")             \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray, "glEnableVertexAttribArray") \
  X(PFNGLDRAWELEMENTSPROC, DrawElements, "glDrawElements")

struct GlApi {
#define CONGA_GL_MEMBER(type, member, symbol) type member = nullptr;
  CONGA_GL_FUNCTIONS(CONGA_GL_MEMBER)
#undef CONGA_GL_MEMBER

  /// Fills every pointer from the (current) context; throws RenderError naming the first missing
  /// entry point.
  void load(const Context& context);
};

/// Throws RenderError("<where>: GL error <name>") if glGetError reports one.
void check_gl(const GlApi& gl, const char* where);

}  // namespace conga::render::detail
