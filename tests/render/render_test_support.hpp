#pragma once
// Shared by the render tests: the llvmpipe pin, one renderer per process, the golden-image check
// and the standard scenes of the golden set.
#include <string>

#include <gtest/gtest.h>

#include "conga/render.hpp"
#include "panda_dh.hpp"

namespace conga::render::test {

/// Sets GALLIUM_DRIVER=llvmpipe and LP_NUM_THREADS=2 unless the caller's environment already
/// chose; must run before the first context is created (Mesa reads them at screen creation).
void pin_llvmpipe();

/// One OSMesa renderer for the whole test program (created on first use, after pin_llvmpipe).
/// Throws ContextError if OSMesa cannot give a context: the tests then fail, they do not skip.
Renderer& osmesa_renderer();

inline constexpr int golden_width = 320;
inline constexpr int golden_height = 240;

/// Where actual and diff images go on failure: <build>/tests/render/render_output/.
std::string output_dir();

/// Compares `actual` with tests/data/golden/<name>.png. With CONGA_UPDATE_GOLDEN=1 it writes the
/// golden instead (and says so); nothing else ever writes a golden. On failure it writes
/// <output_dir>/<name>_actual.png and <name>_diff.png and names them in the message.
::testing::AssertionResult matches_golden(const std::string& name, const Image& actual);

/// The comparison alone (no writing, no re-baselining): for tests that must see it fail.
ImageComparison compare_with_golden(const std::string& name, const Image& actual);

// ---- the standard scenes -----------------------------------------------------------------------
inline constexpr Color arm1_color = colors::robot_orange;
inline constexpr Color arm2_color = colors::robot_cooperative;

/// Joint vector as the kinematics module takes it.
Eigen::Matrix<double, 7, 1> to_eigen(const JointVector& q);

/// The dual-Panda rig of the kinematics module (conga::robots::dual_panda_rig), built once.
const robots::DualArmRig<double, 7, 7>& rig();

/// Table plus two Pandas on the rig (franka_panda.md §6), arm 1 orange, arm 2 blue, drawn from the
/// kinematics module's chains. The pixel-free tests compute their expectations with the
/// independent DH model of panda_dh.hpp instead.
Scene dual_arm_scene(const JointVector& q1, const JointVector& q2);
/// The rig camera of the paper-like figures.
Camera rig_camera();

}  // namespace conga::render::test
