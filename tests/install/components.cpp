// The install test's second program: uses the installed compiled components that CI found
// (CONGA_TEST_HAS_<COMPONENT> is defined for each), so that their libraries and their own
// dependencies really link and run from the installation.
//   urdf:   loads the installed Franka Panda description and checks its seven joints.
//   render: creates an off-screen GL context and prints which back-end and driver it got.
//   sim:    steps conga's own dual-Panda plant (free arms) for 0.1 s under zero torque.
#include <cstdio>
#include <exception>
#include <string>

#if defined(CONGA_TEST_HAS_URDF)
#include <conga/urdf.hpp>
#endif
#if defined(CONGA_TEST_HAS_RENDER)
#include <conga/render/context.hpp>
#endif
#if defined(CONGA_TEST_HAS_SIM)
#include <conga/sim/plate_grasp_configuration.hpp>
#include <conga/sim/rigid_plate_plant.hpp>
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
#if defined(CONGA_TEST_HAS_SIM)
    conga::sim::RigidPlatePlantOptions free_arms;
    free_arms.with_plate = false;  // two free arms falling under gravity: nothing to lose
    conga::sim::RigidPlatePlant plant(free_arms);
    if (plant.reset(conga::sim::dual_panda_ready(), conga::sim::DualVector::Zero()) !=
        conga::sim::PlantStatus::ok) {
      std::fprintf(stderr, "conga install test: the plant refused the ready pose\n");
      return 1;
    }
    for (int k = 0; k < 100; ++k) plant.step(conga::sim::DualVector::Zero());
    if (plant.status() != conga::sim::PlantStatus::ok || !plant.q().allFinite()) {
      std::fprintf(stderr, "conga install test: conga::sim plant step failed\n");
      return 1;
    }
    std::printf("conga install test: conga::sim stepped the plant to t = %.3f s\n", plant.time());
#endif
  } catch (const std::exception& error) {
    std::fprintf(stderr, "conga install test: %s\n", error.what());
    return 1;
  }
  return 0;
}
