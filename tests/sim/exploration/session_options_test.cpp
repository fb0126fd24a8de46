// Session options without a simulation: the shared SessionCommon check names its owner's field,
// the robot's own fields are checked after it, and the exploration modes round-trip through
// their one spelling.
#include "sim/exploration/session_options.hpp"

#include <gtest/gtest.h>

#include "common/error.hpp"
#include "sim/exploration/exploration_mode.hpp"

namespace icub::sim {
namespace {

template <typename Function>
std::string field_of(Function&& function) {
  try {
    function();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), Error::Kind::bad_usage) << e.what();
    return e.field().value_or("(no field)");
  }
  return "(no error)";
}

TEST(SessionCommon, CheckNamesTheOwnersField) {
  const SessionCommon good{.object = "mug_1", .duration_s = 2.0};
  EXPECT_EQ(field_of([&] { good.check("Owner"); }), "(no error)");
  SessionCommon bad = good;
  bad.duration_s = 4000.0;
  EXPECT_EQ(field_of([&] { bad.check("Owner"); }), "Owner.duration_s");
  bad = good;
  bad.outputs.height = 5000;
  EXPECT_EQ(field_of([&] { bad.check("Owner"); }), "Owner.outputs.height");
  bad = good;
  bad.day.light_intensity_jitter = -0.5;
  EXPECT_EQ(field_of([&] { bad.check("Owner"); }), "Owner.day.light_intensity_jitter");
}

TEST(SessionCommon, BothModesShareItsCheck) {
  const SessionCommon no_object{.duration_s = 2.0};
  EXPECT_EQ(field_of([&] { HumanSessionOptions{.common = no_object}.check(); }),
            "HumanSessionOptions.object");
  EXPECT_EQ(field_of([&] { RobotSessionOptions{.common = no_object}.check(); }),
            "RobotSessionOptions.object");
  const SessionCommon good{.object = "mug_1", .duration_s = 2.0};
  EXPECT_EQ(field_of([&] { HumanSessionOptions{.common = good}.check(); }), "(no error)");
  EXPECT_EQ(
      field_of([&] { RobotSessionOptions{.common = good, .calibration_error_px = -1.0}.check(); }),
      "RobotSessionOptions.calibration_error_px");
}

TEST(ExplorationMode, RoundTripsThroughItsSpelling) {
  EXPECT_EQ(to_string(ExplorationMode::human), "human");
  EXPECT_EQ(to_string(ExplorationMode::robot), "robot");
  for (ExplorationMode mode : {ExplorationMode::human, ExplorationMode::robot})
    EXPECT_EQ(parse_exploration_mode(to_string(mode)), mode);
  EXPECT_EQ(field_of([] { parse_exploration_mode("Human", "--mode"); }), "--mode");
  try {
    parse_exploration_mode("demonstrator");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.message(), "expected human or robot, got 'demonstrator'");
    EXPECT_EQ(e.field().value_or(""), "mode");
  }
}

}  // namespace
}  // namespace icub::sim
