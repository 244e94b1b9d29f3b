// OSMesa back-end. OSMesa renders into a client buffer we never look at (1×1): all drawing goes to
// the renderer's own framebuffer object.
#include <GL/osmesa.h>

#include <array>
#include <cstdlib>
#include <memory>
#include <string>

#include "conga/render/error.hpp"
#include "context_backends.hpp"

namespace conga::render::detail {

namespace {

class OsmesaContext final : public Context {
 public:
  explicit OsmesaContext(OSMesaContext context) : context_(context) {}
  ~OsmesaContext() override {
    if (OSMesaGetCurrentContext() == context_) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(context_);
  }

  [[nodiscard]] Backend backend() const noexcept override { return Backend::osmesa; }

  void make_current() override {
    if (OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, 1, 1) == 0) {
      throw RenderError("conga::render: OSMesaMakeCurrent failed");
    }
  }

  [[nodiscard]] GlProc proc_address(const char* name) const override {
    return reinterpret_cast<GlProc>(OSMesaGetProcAddress(name));
  }

  [[nodiscard]] std::string description() const override { return "OSMesa"; }

 private:
  OSMesaContext context_;
  alignas(4) std::array<unsigned char, 4> buffer_{};
};

}  // namespace

std::unique_ptr<Context> create_osmesa_context() {
  // OSMesa drives only Gallium's software rasterisers; Mesa 22.3 dereferences a null screen inside
  // OSMesaCreateContextAttribs (SIGSEGV) when GALLIUM_DRIVER names anything else, so refuse first.
  if (const char* driver = std::getenv("GALLIUM_DRIVER"); driver != nullptr) {
    const std::string name = driver;
    if (name != "llvmpipe" && name != "softpipe") {
      throw ContextError("GALLIUM_DRIVER='" + name +
                         "' is not a software driver OSMesa can use (llvmpipe or softpipe)");
    }
  }
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            24,
                            OSMESA_STENCIL_BITS,
                            0,
                            OSMESA_ACCUM_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            3,
                            0};
  OSMesaContext raw = OSMesaCreateContextAttribs(attributes, nullptr);
  if (raw == nullptr) {
    throw ContextError(
        "OSMesaCreateContextAttribs(core profile 3.3) returned NULL (is the Gallium build of "
        "OSMesa installed, and GALLIUM_DRIVER unset or 'llvmpipe'?)");
  }
  auto context = std::make_unique<OsmesaContext>(raw);
  try {
    context->make_current();
  } catch (const RenderError& error) {
    throw ContextError(error.what());
  }
  return context;
}

}  // namespace conga::render::detail
