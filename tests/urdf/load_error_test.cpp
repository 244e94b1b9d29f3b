#include <conga/urdf/load_error.hpp>

#include <gtest/gtest.h>

#include <stdexcept>
#include <type_traits>

namespace {

using conga::urdf::LoadError;

static_assert(std::is_base_of_v<std::runtime_error, LoadError>);

TEST(LoadError, MessageNamesSourceElementAndDetail) {
  const LoadError error("robots/arm.urdf", "joint 'elbow' (line 12)", "<axis> is the zero vector");
  EXPECT_STREQ(error.what(), "robots/arm.urdf: joint 'elbow' (line 12): <axis> is the zero vector");
  EXPECT_EQ(error.source(), "robots/arm.urdf");
  EXPECT_EQ(error.element(), "joint 'elbow' (line 12)");
  EXPECT_EQ(error.detail(), "<axis> is the zero vector");
}

TEST(LoadError, CaughtAsRuntimeError) {
  try {
    throw LoadError("<string>", "XML", "not well-formed XML");
  } catch (const std::runtime_error& error) {
    EXPECT_STREQ(error.what(), "<string>: XML: not well-formed XML");
  }
}

}  // namespace
