// Measurement, not a CI test (disabled; run it by hand): every action on every object of a
// table-top scene over several seeds, judged physically by TabletopSession::act, printed as the
// per-seed table of docs/scenarios.md. Environment (all optional):
//   TABLETOP_SWEEP_SCENE    scene file (default: models/scenes/tabletop-actions.yaml, the shipped
//   scenario's) TABLETOP_SWEEP_SEEDS    comma-separated seeds (default 1,2,3)
//   TABLETOP_SWEEP_ACTIONS  comma-separated actions (default point,touch,push,grasp)
//   TABLETOP_SWEEP_OBJECTS  keep only the scene's first N objects (default: all)
//   tests/scenarios_tabletop_tabletop_action_sweep_test --gtest_also_run_disabled_tests
#include <gtest/gtest.h>

#include <cstdlib>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "scenarios/tabletop_session.hpp"

namespace icub::scenarios {
namespace {

std::string env_or(const char* name, const std::string& fallback) {
  const char* value = std::getenv(name);
  return value != nullptr && *value != '\0' ? value : fallback;
}

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

TEST(TabletopActionSweep, DISABLED_EveryActionOnEveryObject) {
  const std::string scene =
      env_or("TABLETOP_SWEEP_SCENE",
             std::string(ICUB_TWIN_SOURCE_DIR) + "/models/scenes/tabletop-actions.yaml");
  std::vector<Action> actions;
  for (const std::string& a : split(env_or("TABLETOP_SWEEP_ACTIONS", "point,touch,push,grasp")))
    actions.push_back(parse_action(a));
  std::map<Action, std::map<std::string, int>> successes;  // per action, per seed
  std::map<Action, int> requests;
  for (const std::string& seed : split(env_or("TABLETOP_SWEEP_SEEDS", "1,2,3"))) {
    TabletopSessionOptions options;
    options.scene_path = scene;
    options.seed = std::stoull(seed);
    options.max_objects = std::stoi(env_or("TABLETOP_SWEEP_OBJECTS", "0"));
    TabletopSession table(options);
    const std::vector<Candidate> candidates = table.find_candidates();
    EXPECT_EQ(candidates.size(), table.object_names().size()) << "seed " << seed;
    for (const Candidate& c : candidates)
      for (Action action : actions) {
        const ActionResult r = table.act(action, c);
        std::cout << "seed " << seed << " " << action_name(action) << " " << c.true_object << ": "
                  << (r.success ? "success" : "FAILURE") << " — " << r.detail << " ("
                  << r.duration_s << " s)" << std::endl;
        successes[action][seed] += r.success;
        ++requests[action];
      }
  }
  int all = 0, total = 0;
  for (Action action : actions) {
    int n = 0;
    std::cout << action_name(action) << ":";
    for (const auto& [seed, k] : successes[action])
      std::cout << " seed " << seed << " " << k, n += k;
    std::cout << " → " << n << "/" << requests[action] << "\n";
    all += n, total += requests[action];
  }
  std::cout << "all: " << all << "/" << total << "\n";
}

}  // namespace
}  // namespace icub::scenarios
