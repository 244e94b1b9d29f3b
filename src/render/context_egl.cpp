// EGL back-end without any window system: the Mesa surfaceless platform first, then every device
// of EGL_EXT_platform_device. No surface is created (EGL_KHR_surfaceless_context): all drawing
// goes to the renderer's own framebuffer object.
#include <memory>
#include <string>

#include "conga/render/error.hpp"
#include "context_backends.hpp"

#if CONGA_RENDER_HAVE_EGL

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <cstring>
#include <vector>

namespace conga::render::detail {

namespace {

std::string egl_error_name(EGLint code) {
  switch (code) {
    case EGL_SUCCESS:
      return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED:
      return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
      return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
      return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
      return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
      return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
      return "EGL_BAD_CONTEXT";
    case EGL_BAD_CURRENT_SURFACE:
      return "EGL_BAD_CURRENT_SURFACE";
    case EGL_BAD_DISPLAY:
      return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
      return "EGL_BAD_MATCH";
    case EGL_BAD_NATIVE_PIXMAP:
      return "EGL_BAD_NATIVE_PIXMAP";
    case EGL_BAD_NATIVE_WINDOW:
      return "EGL_BAD_NATIVE_WINDOW";
    case EGL_BAD_PARAMETER:
      return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE:
      return "EGL_BAD_SURFACE";
    case EGL_CONTEXT_LOST:
      return "EGL_CONTEXT_LOST";
    default: {
      char hex[16];
      std::snprintf(hex, sizeof hex, "0x%04x", static_cast<unsigned>(code));
      return hex;
    }
  }
}

bool has_extension(const char* list, const char* name) {
  if (list == nullptr) return false;
  const std::size_t length = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += length) {
    const bool starts = p == list || p[-1] == ' ';
    const bool ends = p[length] == ' ' || p[length] == '\0';
    if (starts && ends) return true;
  }
  return false;
}

class EglContext final : public Context {
 public:
  EglContext(EGLDisplay display, EGLContext context, std::string description)
      : display_(display), context_(context), description_(std::move(description)) {}
  // The display is not terminated: EGL displays are per process and shared by every context on
  // the same platform, so terminating would pull the ground from under other renderers.
  ~EglContext() override {
    if (eglGetCurrentContext() == context_) {
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    eglDestroyContext(display_, context_);
  }

  [[nodiscard]] Backend backend() const noexcept override { return Backend::egl; }

  void make_current() override {
    if (eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_) != EGL_TRUE) {
      throw RenderError("conga::render: eglMakeCurrent failed: " + egl_error_name(eglGetError()));
    }
  }

  [[nodiscard]] GlProc proc_address(const char* name) const override {
    return reinterpret_cast<GlProc>(eglGetProcAddress(name));
  }

  [[nodiscard]] std::string description() const override { return description_; }

 private:
  EGLDisplay display_;
  EGLContext context_;
  std::string description_;
};

// Creates a GL 3.3 core context on an initialised display, or returns why not.
std::unique_ptr<Context> context_on(EGLDisplay display,
                                    const std::string& platform,
                                    std::string& why) {
  EGLint major = 0;
  EGLint minor = 0;
  if (eglInitialize(display, &major, &minor) != EGL_TRUE) {
    why = platform + ": eglInitialize failed (" + egl_error_name(eglGetError()) + ")";
    return nullptr;
  }
  const char* extensions = eglQueryString(display, EGL_EXTENSIONS);
  if (!has_extension(extensions, "EGL_KHR_surfaceless_context")) {
    why = platform + ": display lacks EGL_KHR_surfaceless_context";
    return nullptr;
  }
  if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) {
    why = platform + ": eglBindAPI(EGL_OPENGL_API) failed (" + egl_error_name(eglGetError()) + ")";
    return nullptr;
  }
  EGLConfig config = nullptr;
  if (!has_extension(extensions, "EGL_KHR_no_config_context")) {
    const EGLint config_attributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLint count = 0;
    if (eglChooseConfig(display, config_attributes, &config, 1, &count) != EGL_TRUE || count < 1) {
      why = platform + ": no EGL config with EGL_OPENGL_BIT";
      return nullptr;
    }
  }
  const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                       3,
                                       EGL_CONTEXT_MINOR_VERSION,
                                       3,
                                       EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                       EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                       EGL_NONE};
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attributes);
  if (context == EGL_NO_CONTEXT) {
    why =
        platform + ": eglCreateContext(GL 3.3 core) failed (" + egl_error_name(eglGetError()) + ")";
    return nullptr;
  }
  const char* vendor = eglQueryString(display, EGL_VENDOR);
  auto result = std::make_unique<EglContext>(
      display, context,
      "EGL " + std::to_string(major) + "." + std::to_string(minor) + " " + platform + " (" +
          (vendor != nullptr ? vendor : "unknown vendor") + ")");
  try {
    result->make_current();
  } catch (const RenderError& error) {
    why = platform + ": " + error.what();
    return nullptr;
  }
  return result;
}

}  // namespace

std::unique_ptr<Context> create_egl_context() {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (client == nullptr) {
    throw ContextError("EGL client extensions unavailable (EGL_EXT_client_extensions missing)");
  }
  const auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (get_platform_display == nullptr) {
    throw ContextError("eglGetPlatformDisplayEXT not available");
  }
  std::vector<std::string> failures;
  if (has_extension(client, "EGL_MESA_platform_surfaceless")) {
    EGLDisplay display =
        get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    std::string why;
    if (display == EGL_NO_DISPLAY) {
      failures.push_back("surfaceless: no display (" + egl_error_name(eglGetError()) + ")");
    } else if (auto context = context_on(display, "surfaceless", why)) {
      return context;
    } else {
      failures.push_back(why);
    }
  } else {
    failures.push_back("EGL_MESA_platform_surfaceless not supported");
  }
  if (has_extension(client, "EGL_EXT_platform_device") &&
      has_extension(client, "EGL_EXT_device_enumeration")) {
    const auto query_devices =
        reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    EGLint count = 0;
    EGLDeviceEXT devices[16];
    if (query_devices == nullptr || query_devices(16, devices, &count) != EGL_TRUE || count == 0) {
      failures.push_back("device platform: no EGL device");
    }
    for (EGLint i = 0; i < count; ++i) {
      const std::string platform = "device " + std::to_string(i);
      EGLDisplay display = get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
      std::string why;
      if (display == EGL_NO_DISPLAY) {
        failures.push_back(platform + ": no display (" + egl_error_name(eglGetError()) + ")");
      } else if (auto context = context_on(display, platform, why)) {
        return context;
      } else {
        failures.push_back(why);
      }
    }
  } else {
    failures.push_back("EGL_EXT_platform_device not supported");
  }
  std::string message;
  for (const std::string& failure : failures) message += (message.empty() ? "" : "; ") + failure;
  throw ContextError(message);
}

}  // namespace conga::render::detail

#else  // !CONGA_RENDER_HAVE_EGL

namespace conga::render::detail {
std::unique_ptr<Context> create_egl_context() {
  throw ContextError("not compiled in (EGL was not found when conga was configured)");
}
}  // namespace conga::render::detail

#endif
