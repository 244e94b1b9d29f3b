// The install test's second program: uses the installed compiled components that CI found
// (CONGA_TEST_HAS_<COMPONENT> is defined for each), so that their libraries and their own
// dependencies really link and run from the installation.
//   urdf:   loads the installed Franka Panda description and checks its seven joints.
//   render: creates an off-screen GL context and prints which back-end and driver it got.
#include <cstdio>
#include <exception>
#include <string>

#if defined(CONGA_TEST_HAS_URDF)
#include <conga/urdf.hpp>
#endif
#if defined(CONGA_TEST_HAS_RENDER)
#include <conga/render/context.hpp>
#endif

int main() {
  try {
#if defined(CONGA_TEST_HAS_URDF)
    const std::string panda = std::string(CONGA_TEST_ROBOTS_DIR) + "/franka_panda/panda.urdf";
    conga::urdf::LoadOptions options;
    options.tip_link = "panda_hand_tcp";  // the fingers are two more leaves of the tree
    const auto chain = conga::urdf::load_chain(panda, options);
    std::printf("conga install test: conga::urdf loaded %s with %d joints\n", panda.c_str(),
                chain.dof());
    if (chain.dof() != 7) {
      std::fprintf(stderr, "conga install test: expected 7 joints\n");
      return 1;
    }
#endif
#if defined(CONGA_TEST_HAS_RENDER)
    const auto context = conga::render::create_context();
    std::printf("conga install test: conga::render context: %s\n", context->description().c_str());
#endif
  } catch (const std::exception& error) {
    std::fprintf(stderr, "conga install test: %s\n", error.what());
    return 1;
  }
  return 0;
}
