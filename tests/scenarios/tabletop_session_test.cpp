// The table-top session on a CI-sized table (the default scene's first 4 objects, seeded
// placement jitter): candidates found in the depth image match the objects (each once, no blob
// that is no object), looking at a candidate centres it in the crop, and the actions — point,
// touch, push, grasp on every candidate, judged physically — succeed at the rates below.
//
// Measured with the physical grasp (no weld), every action on every object, seeds 1-3
// (docs/scenarios.md): point 12/12, touch 11/12, push 6/12, grasp 3/12 (67 % overall); this
// test's order (all points first, ...) gives point 4/4, touch 3/4, push 1/4, grasp 1/4 on seed 1.
// The issue's >= 80 % over all actions is NOT met yet; this test asserts what is met (pointing
// and touching >= 75 %, every action at least once) so that a regression fails, and prints every
// result.
#include "scenarios/tabletop_session.hpp"

#include <gtest/gtest.h>

#include <iostream>
#include <map>

#include "common/error.hpp"

namespace icub::scenarios {
namespace {

TabletopSessionOptions ci_table(std::uint64_t seed) {
  TabletopSessionOptions options;
  options.seed = seed;
  options.max_objects = 4;
  return options;
}

TEST(TabletopSession, CandidatesMatchTheObjects) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    TabletopSession table(ci_table(seed));
    const std::vector<Candidate> candidates = table.find_candidates();
    std::map<std::string, int> found;
    for (const Candidate& c : candidates) {
      ++found[c.true_object];
      EXPECT_FALSE(c.true_object.empty())
          << "seed " << seed << ": a blob that is no object at " << c.position.transpose();
      EXPECT_GT(c.pixels, 100) << c.true_object;
    }
    for (const std::string& object : table.object_names())
      EXPECT_EQ(found[object], 1) << "seed " << seed << ": " << object;
    EXPECT_NEAR(table.table_height(), 0.55, 0.005);
    EXPECT_FALSE(table.candidates_picture().empty());
  }
}

TEST(TabletopSession, LookingAtACandidateCentresItInTheCrop) {
  TabletopSession table(ci_table(1));
  for (const Candidate& c : table.find_candidates()) {
    const View view = table.look_at(c);
    EXPECT_EQ(view.crop.cols, 80);
    EXPECT_EQ(view.crop.rows, 80);
    const cv::Point2d centre = view.box.centre();
    EXPECT_NEAR(centre.x, view.frame.cols / 2.0, 25) << c.true_object;
    EXPECT_NEAR(centre.y, view.frame.rows / 2.0, 25) << c.true_object;
  }
}

TEST(TabletopSession, ActionsAreJudgedPhysically) {
  TabletopSession table(ci_table(1));
  const std::vector<Candidate> candidates = table.find_candidates();
  ASSERT_EQ(candidates.size(), 4u);
  std::map<Action, int> successes;
  int total = 0;
  for (Action action : {Action::point, Action::touch, Action::push, Action::grasp})
    for (const Candidate& c : candidates) {
      const ActionResult r = table.act(action, c);
      std::cout << action_name(action) << " " << c.true_object << ": "
                << (r.success ? "success" : "failure") << " — " << r.detail << " (" << r.duration_s
                << " s)\n";
      EXPECT_GT(r.duration_s, 1.0);
      successes[action] += r.success;
      total += r.success;
    }
  for (const auto& [action, n] : successes)
    std::cout << action_name(action) << ": " << n << "/" << candidates.size() << "\n";
  std::cout << "all actions: " << total << "/" << 4 * candidates.size() << "\n";
  EXPECT_GE(successes[Action::point], 3);
  EXPECT_GE(successes[Action::touch], 3);
  EXPECT_GE(successes[Action::push], 1);
  EXPECT_GE(successes[Action::grasp], 1);
  // Objects are put back: the candidates found afterwards match the first ones.
  const std::vector<Candidate> again = table.find_candidates();
  ASSERT_EQ(again.size(), candidates.size());
  for (size_t k = 0; k < again.size(); ++k)
    EXPECT_LT((again[k].position - candidates[k].position).norm(), 0.02) << again[k].true_object;
}

TEST(TabletopSession, WeldFallbackHoldsWhatTheHandTouches) {
  // The explicit fallback: the mug slips out of the physical grasp (0 cm lift, seed 1); with the
  // weld switched on once the hand touches it, it is lifted and held.
  TabletopSessionOptions options = ci_table(1);
  options.grasp_weld = true;
  TabletopSession table(options);
  int tried = 0;
  for (const Candidate& c : table.find_candidates()) {
    if (c.true_object != "mug") continue;
    ++tried;
    const ActionResult r = table.act(Action::grasp, c);
    std::cout << "grasp (weld fallback) " << c.true_object << ": " << r.detail << "\n";
    EXPECT_TRUE(r.success) << r.detail;
    EXPECT_NE(r.detail.find("weld fallback"), std::string::npos) << r.detail;
    EXPECT_GE(r.measured, 0.05);
  }
  EXPECT_EQ(tried, 1);
}

TEST(TabletopSession, ACandidateThatIsNoObjectCannotSucceed) {
  TabletopSession table(ci_table(1));
  Candidate nothing = table.find_candidates().front();
  nothing.true_object.clear();
  const double before = table.time();
  const ActionResult r = table.act(Action::touch, nothing);
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.detail.find("no scene object"), std::string::npos);
  EXPECT_EQ(table.time(), before);
}

TEST(TabletopSession, ActionNamesRoundTripAndBadOnesAreErrors) {
  for (Action a : {Action::point, Action::touch, Action::push, Action::grasp})
    EXPECT_EQ(parse_action(action_name(a)), a);
  try {
    parse_action("wave");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("wave"), std::string::npos);
  }
  TabletopSessionOptions bad = ci_table(1);
  bad.crop_side = 400;
  try {
    TabletopSession table(bad);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("crop_side"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace icub::scenarios
