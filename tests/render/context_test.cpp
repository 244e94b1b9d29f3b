#include "conga/render/context.hpp"

#include <cstdlib>
#include <string>

#include <GL/glcorearb.h>
#include <gtest/gtest.h>

#include "conga/render/error.hpp"
#include "render_test_support.hpp"

namespace conga::render {
namespace {

std::string renderer_of(const Context& context) {
  const auto get_string = reinterpret_cast<PFNGLGETSTRINGPROC>(context.proc_address("glGetString"));
  if (get_string == nullptr) return "";
  const auto* text = reinterpret_cast<const char*>(get_string(GL_RENDERER));
  return text != nullptr ? text : "";
}

class ContextTest : public ::testing::Test {
 protected:
  void SetUp() override { test::pin_llvmpipe(); }
};

// CI renders with OSMesa: if it cannot give a context, the render tests must fail, not skip.
TEST_F(ContextTest, OsmesaGivesACoreContextOnLlvmpipe) {
  std::unique_ptr<Context> context;
  ASSERT_NO_THROW(context = create_context(Backend::osmesa));
  EXPECT_EQ(context->backend(), Backend::osmesa);
  EXPECT_NE(context->proc_address("glDrawElements"), nullptr);
  EXPECT_NE(context->proc_address("glBlitFramebuffer"), nullptr);
  const std::string renderer = renderer_of(*context);
  std::cout << "[ renderer ] " << context->description() << ": " << renderer << "\n";
  EXPECT_NE(renderer.find("llvmpipe"), std::string::npos) << renderer;
}

TEST_F(ContextTest, EglSurfacelessGivesACoreContextOrSkipsWithTheReason) {
  if (!backend_compiled_in(Backend::egl)) GTEST_SKIP() << "EGL back-end not compiled in";
  std::unique_ptr<Context> context;
  try {
    context = create_context(Backend::egl);
  } catch (const ContextError& error) {
    GTEST_SKIP() << "no EGL device here: " << error.what();
  }
  EXPECT_EQ(context->backend(), Backend::egl);
  EXPECT_NE(context->description().find("EGL"), std::string::npos);
  std::cout << "[ renderer ] " << context->description() << ": " << renderer_of(*context) << "\n";
  EXPECT_FALSE(renderer_of(*context).empty());
}

TEST_F(ContextTest, BothBackEndsCoexistInOneProcess) {
  if (!backend_compiled_in(Backend::egl)) GTEST_SKIP() << "EGL back-end not compiled in";
  std::unique_ptr<Context> osmesa = create_context(Backend::osmesa);
  std::unique_ptr<Context> egl;
  try {
    egl = create_context(Backend::egl);
  } catch (const ContextError& error) {
    GTEST_SKIP() << "no EGL device here: " << error.what();
  }
  osmesa->make_current();
  EXPECT_FALSE(renderer_of(*osmesa).empty());
  egl->make_current();
  EXPECT_FALSE(renderer_of(*egl).empty());
  osmesa->make_current();
}

TEST_F(ContextTest, AutomaticHonoursTheEnvironmentVariable) {
  const char* saved = std::getenv("CONGA_RENDER_BACKEND");
  const std::string restore = saved != nullptr ? saved : "";
  setenv("CONGA_RENDER_BACKEND", "osmesa", 1);
  EXPECT_EQ(create_context()->backend(), Backend::osmesa);
  setenv("CONGA_RENDER_BACKEND", "vulkan", 1);
  try {
    (void)create_context();
    ADD_FAILURE() << "expected ContextError";
  } catch (const ContextError& error) {
    EXPECT_NE(std::string(error.what()).find("vulkan"), std::string::npos) << error.what();
  }
  if (saved != nullptr) {
    setenv("CONGA_RENDER_BACKEND", restore.c_str(), 1);
  } else {
    unsetenv("CONGA_RENDER_BACKEND");
  }
}

// With a driver that does not exist, every back-end fails and the message lists each one (and
// OSMesa, which would crash on such a driver, is not even called).
TEST(ContextFailure, MessageNamesEveryBackEndTried) {
  ::testing::FLAGS_gtest_death_test_style = "threadsafe";
  // Runs in a child process: Mesa reads GALLIUM_DRIVER once per process.
  EXPECT_EXIT(
      {
        setenv("GALLIUM_DRIVER", "no-such-driver", 1);
        unsetenv("CONGA_RENDER_BACKEND");
        try {
          (void)create_context(Backend::automatic);
          std::fprintf(stderr, "a context was created");
          std::exit(2);
        } catch (const ContextError& error) {
          std::fprintf(stderr, "%s", error.what());
          std::exit(1);
        }
      },
      ::testing::ExitedWithCode(1),
      "tried:(.|\n)*osmesa: GALLIUM_DRIVER='no-such-driver'(.|\n)*egl: ");
}

}  // namespace
}  // namespace conga::render
