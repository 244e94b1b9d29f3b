#pragma once
/// \file
/// Draws a Scene through a Camera into an Image: GL 3.3 core, our own multisampled framebuffer
/// object, Phong lighting with two view-fixed lights, opaque objects first, then translucent
/// objects far to near.

#include <memory>
#include <string>

#include "conga/render/camera.hpp"
#include "conga/render/context.hpp"
#include "conga/render/image.hpp"
#include "conga/render/scene.hpp"

namespace conga::render {

struct RendererOptions {
  Backend backend = Backend::automatic;
  int samples = 4;  ///< MSAA samples per pixel (1 = none); clamped to what the driver offers
  Color background = colors::background;
  bool log_renderer = true;  ///< print back-end and GL_RENDERER to std::clog once, at construction
};

class Renderer {
 public:
  /// Creates the GL context (see create_context) and the GPU resources. Throws ContextError when
  /// no back-end works, RenderError when the context lacks what we need.
  explicit Renderer(const RendererOptions& options = {});
  ~Renderer();
  Renderer(Renderer&&) noexcept;
  /// A moved-from Renderer may be destroyed or assigned to; render() on it throws
  /// std::logic_error, and the accessors return "", Backend::automatic and 0.
  Renderer& operator=(Renderer&&) noexcept;

  /// Renders `scene` at width × height pixels. Throws std::invalid_argument for a size outside
  /// [1, max_image_size] (image.hpp) or an invalid camera, RenderError on a GL error,
  /// std::logic_error on a moved-from Renderer. The scene's warnings are
  /// the caller's to read; skipped objects are simply absent.
  [[nodiscard]] Image render(const Scene& scene, const Camera& camera, int width, int height);

  /// GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  [[nodiscard]] const std::string& renderer_string() const noexcept;
  /// GL_VERSION of the context.
  [[nodiscard]] const std::string& version_string() const noexcept;
  [[nodiscard]] Backend backend() const noexcept;
  /// MSAA samples actually used.
  [[nodiscard]] int samples() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace conga::render
