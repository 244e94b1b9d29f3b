// conga/sim/json_writer.hpp: the run summary's JSON.
#include "conga/sim/json_writer.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cstdlib>
#include <limits>
#include <string>

namespace conga::sim {
namespace {

TEST(JsonWriter, WritesFlatNumbersAndNestedObjects) {
  JsonWriter w;
  w.begin_object()
      .member("hold_max_tilt_deg", 0.25)
      .member("steps", 10000)
      .member("ok", true)
      .member("plant", "rigid_plate")
      .key("push")
      .begin_object()
      .member("start", 2.0)
      .member("duration", 0.1)
      .member("hand", 1)
      .member("force", Eigen::Vector3d(0.0, 0.0, -30.0))
      .end_object()
      .key("rig")
      .begin_object()
      .member("base1", Eigen::Vector3d(0.0, -0.5, 1.0))
      .member("flange_to_ee", Eigen::Matrix2d::Identity())
      .end_object()
      .end_object();
  EXPECT_EQ(w.str(),
            "{\"hold_max_tilt_deg\": 0.25, \"steps\": 10000, \"ok\": true, \"plant\": "
            "\"rigid_plate\", \"push\": {\"start\": 2, \"duration\": 0.1, \"hand\": 1, "
            "\"force\": [0, 0, -30]}, \"rig\": {\"base1\": [0, -0.5, 1], \"flange_to_ee\": "
            "[[1, 0], [0, 1]]}}");
}

TEST(JsonWriter, NumbersRoundTripAndNonFiniteBecomesNull) {
  const double awkward = 0.1 + 0.2;
  JsonWriter w;
  w.begin_array()
      .value(awkward)
      .value(1e-300)
      .value(std::numeric_limits<double>::quiet_NaN())
      .value(-std::numeric_limits<double>::infinity())
      .end_array();
  const std::string s = w.str();
  EXPECT_EQ(s, "[0.30000000000000004, 1e-300, null, null]");
  EXPECT_EQ(std::strtod(s.c_str() + 1, nullptr), awkward);
}

TEST(JsonWriter, StringsAreEscaped) {
  JsonWriter w;
  w.begin_object().member("a\"b", "line\nnext\\\x01").end_object();
  EXPECT_EQ(w.str(), "{\"a\\\"b\": \"line\\nnext\\\\\\u0001\"}");
}

TEST(JsonWriter, MisuseThrows) {
  JsonWriter open;
  open.begin_object();
  EXPECT_THROW((void)open.str(), std::logic_error);
  EXPECT_THROW(open.value(1.0), std::logic_error);  // a value in an object needs a key
  EXPECT_THROW(open.end_array(), std::logic_error);
  open.key("x");
  EXPECT_THROW(open.key("y"), std::logic_error);
  EXPECT_THROW(open.end_object(), std::logic_error);  // a key without its value
  open.value(1.0).end_object();
  EXPECT_EQ(open.str(), "{\"x\": 1}");
  EXPECT_THROW(open.value(2.0), std::logic_error);  // a second top-level value
  EXPECT_THROW(JsonWriter().key("k"), std::logic_error);
  EXPECT_THROW((void)JsonWriter().str(), std::logic_error);
}

TEST(JsonWriter, SaveFailsWithTheFileWriteError) {
  JsonWriter w;
  w.begin_object().end_object();
  EXPECT_THROW(w.save("/nonexistent_directory_of_conga/summary.json"), FileWriteError);
}

}  // namespace
}  // namespace conga::sim
