// The table-top session: candidates found in the depth image match the objects (each once, no
// blob that is no object; the default scene's first 4 objects, seeded placement jitter), looking
// at a candidate centres it in the crop, and the actions — point, touch, push, grasp on every
// candidate, judged physically, physical grasp — succeed on >= 80 % of the requests on the
// shipped scenario's table (models/scenes/tabletop-actions.yaml: two bottles, two cans), here at
// seed 2 (the scenario test runs seed 1). Measured over seeds 1-5 with every action on every
// object: docs/scenarios.md (tabletop_tabletop_action_sweep_test, disabled, run by hand).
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

// The shipped scenario's table of graspable objects.
TabletopSessionOptions actions_table(std::uint64_t seed) {
  TabletopSessionOptions options;
  options.scene_path = std::string(ICUB_TWIN_SOURCE_DIR) + "/models/scenes/tabletop-actions.yaml";
  options.seed = seed;
  return options;
}

TEST(TabletopSession, ActionsAreJudgedPhysically) {
  TabletopSession table(actions_table(2));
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
  EXPECT_GE(total, 0.8 * 4 * static_cast<double>(candidates.size()));
  for (Action action : {Action::point, Action::touch, Action::push, Action::grasp})
    EXPECT_GE(successes[action], 3) << action_name(action);
  // Objects are put back: the candidates found afterwards match the first ones.
  const std::vector<Candidate> again = table.find_candidates();
  ASSERT_EQ(again.size(), candidates.size());
  for (size_t k = 0; k < again.size(); ++k)
    EXPECT_LT((again[k].position - candidates[k].position).norm(), 0.02) << again[k].true_object;
}

TEST(TabletopSession, WeldFallbackHoldsWhatTheHandTouches) {
  // The explicit fallback (off by default): the mug slips out of the physical grasp (0 cm lift,
  // seed 1); with the weld switched on once the hand touches it, it is lifted and held.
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
