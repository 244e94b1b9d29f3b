// conga/mujoco/model.hpp: MJCF text compiles without touching the disk, and a model that does
// not compile throws CompileError with MuJoCo's own message (never a crash).
#include "conga/mujoco/model.hpp"

#include <gtest/gtest.h>

#include <string>

namespace conga::mujoco {
namespace {

TEST(MujocoModel, CompilesTextAndFindsNamedObjects) {
  Model mj = Model::from_xml(
      "<mujoco><worldbody><body name=\"b\"><joint name=\"j\" type=\"hinge\"/>"
      "<inertial pos=\"0 0 0\" mass=\"1\" diaginertia=\"1 1 1\"/></body></worldbody></mujoco>");
  EXPECT_EQ(mj.model()->nv, 1);
  ASSERT_NE(mj.data(), nullptr);
  EXPECT_EQ(mj.id(mjOBJ_JOINT, "j"), 0);
  EXPECT_THROW((void)mj.id(mjOBJ_JOINT, "missing"), std::invalid_argument);
}

TEST(MujocoModel, AModelThatDoesNotCompileGivesMujocosErrorText) {
  // An unknown joint type: a schema error MuJoCo reports with the element and the line.
  try {
    (void)Model::from_xml(
        "<mujoco>\n<worldbody>\n<body>\n<joint type=\"bogus\"/>\n</body>\n"
        "</worldbody>\n</mujoco>\n");
    FAIL() << "the model compiled";
  } catch (const CompileError& e) {
    const std::string text = e.what();
    EXPECT_NE(text.find("does not compile"), std::string::npos) << text;
    EXPECT_NE(e.mujoco_message().find("bogus"), std::string::npos) << e.mujoco_message();
  }
  // A moving body without mass: a compiler error, not an XML one.
  try {
    (void)Model::from_xml(
        "<mujoco><compiler inertiafromgeom=\"false\"/><worldbody><body>"
        "<joint type=\"hinge\"/></body></worldbody></mujoco>");
    FAIL() << "the model compiled";
  } catch (const CompileError& e) {
    EXPECT_FALSE(e.mujoco_message().empty());
  }
  // Not XML at all, and nothing.
  EXPECT_THROW((void)Model::from_xml("this is not xml"), CompileError);
  EXPECT_THROW((void)Model::from_xml(""), CompileError);
}

}  // namespace
}  // namespace conga::mujoco
