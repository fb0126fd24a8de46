// Session options without a simulation: the shared SessionCommon check names its owner's field
// (make_human_session checks before it builds anything), the robot's own fields are checked after
// it, and the exploration modes round-trip through their one spelling.
#include "sim/exploration/session_options.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "common/error.hpp"
#include "sim/exploration/exploration_mode.hpp"
#include "sim/exploration/exploration_session.hpp"

namespace icub::sim {
namespace {

std::string field_of(const std::function<void()>& call) {
  try {
    call();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), Error::Kind::bad_usage) << e.what();
    return e.field().value_or("");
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

TEST(HumanSession, BadOptionsAreErrorsNamingTheField) {
  auto check = [](HumanSessionOptions o) { return field_of([&] { o.check(); }); };
  const HumanSessionOptions good{.common = {.object = "mug_1", .duration_s = 1.0}};
  EXPECT_EQ(field_of([&] { good.check(); }), "(no error)");
  HumanSessionOptions o = good;
  o.common.object = "";
  EXPECT_EQ(check(o), "HumanSessionOptions.object");
  o = good;
  o.common.object = "mugg_1";
  EXPECT_EQ(check(o), "HumanSessionOptions.object");
  o = good;
  o.common.duration_s = 0.0;
  EXPECT_EQ(check(o), "HumanSessionOptions.duration_s");
  o = good;
  o.common.outputs.width = 2;
  EXPECT_EQ(check(o), "HumanSessionOptions.outputs.width");
  o = good;
  o.common.outputs.frame_rate = 0.0;
  EXPECT_EQ(check(o), "HumanSessionOptions.outputs.frame_rate");
  o = good;
  o.common.outputs.crop_side = 500;
  EXPECT_EQ(check(o), "HumanSessionOptions.outputs.crop_side");
  o = good;
  o.common.day.camera_noise_sigma = -1.0;
  EXPECT_EQ(check(o), "HumanSessionOptions.day.camera_noise_sigma");
  o = good;
  o.common.object = "nonexistent_thing";
  EXPECT_EQ(field_of([&] { make_human_session(o); }), "HumanSessionOptions.object");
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
    EXPECT_EQ(e.message(), "unknown exploration mode 'demonstrator' (expected human or robot)");
    EXPECT_EQ(e.field().value_or(""), "mode");
  }
}

}  // namespace
}  // namespace icub::sim
