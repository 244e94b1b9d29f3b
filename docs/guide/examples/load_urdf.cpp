// Guide: load a robot from URDF (docs/guide/urdf.md). Component conga::urdf.
#include <Eigen/Core>
#include <conga/algebra/eigen.hpp>
#include <conga/urdf.hpp>
#include <cstdio>
#include <string>

int main(int argc, char** argv) {
  // The path of a URDF file; the installed package ships the Panda's under conga_ROBOTS_DIR.
  const std::string file =
      argc > 1 ? argv[1] : std::string(CONGA_GUIDE_ROBOTS_DIR) + "/franka_panda/panda.urdf";
  conga::urdf::LoadOptions options;
  options.tip_link = "panda_hand_tcp";  // the URDF's tree has three leaves (TCP and two fingers)
  try {
    // Chain<double> (joint count at run time); load_chain<double, 7> gives a fixed-size chain
    // and throws if the file does not have 7 moving joints.
    const conga::Chain<double, 7> panda = conga::urdf::load_chain<double, 7>(file, options);
    std::printf("%s: %d joints, tool '%s'\n", panda.name().c_str(), panda.dof(),
                panda.tool_name().c_str());
    for (const std::string& name : panda.joint_names()) std::printf("  joint %s\n", name.c_str());
    for (const auto& frame : panda.frames())
      std::printf("  fixed frame %s on body %d\n", frame.name.c_str(), frame.body);
    const Eigen::Matrix<double, 7, 1> lower = panda.lower_limits(), upper = panda.upper_limits();
    std::printf("joint 4 limits [%.4f, %.4f] rad\n", lower[3], upper[3]);
    const Eigen::Vector3d p = conga::translation_vector(panda.end_effector(lower * 0.0));
    std::printf("TCP at q = 0: (%.4f, %.4f, %.4f) m\n", p.x(), p.y(), p.z());
    return panda.dof() == 7 ? 0 : 1;
  } catch (const conga::urdf::LoadError& error) {
    // Messages name the file, the element and the line: "panda.urdf:57: joint 'j4': ...".
    std::fprintf(stderr, "%s\n", error.what());
    return 1;
  }
}
