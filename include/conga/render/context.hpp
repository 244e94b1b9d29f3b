#pragma once
/// \file
/// Creation of an off-screen OpenGL 3.3 core-profile context, behind a small interface with two
/// back-ends: OSMesa (software, Debian libosmesa6-dev) and EGL without a window system
/// (EGL_MESA_platform_surfaceless, then EGL_EXT_platform_device). The renderer draws into its own
/// framebuffer object, so the context itself needs no drawable of any useful size.
///
/// The Mesa driver is chosen by Mesa's environment: GALLIUM_DRIVER=llvmpipe (with LP_NUM_THREADS)
/// is our documented default for tests; conga does not set it behind the caller's back.

#include <memory>
#include <string>
#include <string_view>

namespace conga::render {

enum class Backend {
  automatic,  ///< $CONGA_RENDER_BACKEND ("osmesa" or "egl") if set, else OSMesa, then EGL
  osmesa,
  egl,
};

[[nodiscard]] std::string_view to_string(Backend backend) noexcept;

/// An OpenGL 3.3 (or later) core-profile context. Not copyable; not thread-safe.
class Context {
 public:
  using GlProc = void (*)();

  Context() = default;
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;
  virtual ~Context() = default;

  [[nodiscard]] virtual Backend backend() const noexcept = 0;
  /// Makes this context current on the calling thread. Throws RenderError on failure.
  virtual void make_current() = 0;
  /// Address of a GL entry point (core or extension); nullptr if unknown.
  [[nodiscard]] virtual GlProc proc_address(const char* name) const = 0;
  /// Which display/platform the back-end used, e.g. "EGL surfaceless (Mesa Project)".
  [[nodiscard]] virtual std::string description() const = 0;
};

/// Creates and makes current a GL 3.3 core context. With Backend::automatic every back-end is
/// tried in turn; the ContextError thrown when none works names each one and why it failed.
[[nodiscard]] std::unique_ptr<Context> create_context(Backend backend = Backend::automatic);

/// True if this build has the back-end compiled in (OSMesa always; EGL when found at build time).
[[nodiscard]] bool backend_compiled_in(Backend backend) noexcept;

}  // namespace conga::render
