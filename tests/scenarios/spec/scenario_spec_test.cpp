// The scenario-file reader (scenarios/scenario_spec.hpp): what a file turns into, and errors that
// name the file, the line and the field.
#include "scenarios/scenario_spec.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "common/error.hpp"

namespace icub::scenarios {
namespace {

using ::testing::HasSubstr;

const char* kHuman = R"(name: t
mode: human
seed: 4
world:
  objects: {mug: mug_2, car: toy_car_1}
  test_day: {index: 2, seed: 9}
pipeline: {coder: llc, pooling: mlcw, dictionary_size: 64, classifier: svm, c: 2}
voting: {buffer: 10, share: 0.8}
defaults: {train_seconds: 3, what_seconds: 2}
script:
  - train mug
  - train: {label: car, seconds: 1.5}
  - what mug
  - what: {object: toy_car_1, expect: car, seconds: 1, day: 1}
  - forget all
criteria:
  - {metric: voted_accuracy, op: ">=", value: 0.8, units: fraction}
)";

// The error's rendered text for `yaml`, or "" if it parses.
Error parse_error(const std::string& yaml) {
  try {
    parse_scenario_spec(yaml, "bad.yaml");
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "parsed without error:\n" << yaml;
  return Error("no error");
}

TEST(ScenarioSpec, ReadsEveryPart) {
  const ScenarioSpec spec = parse_scenario_spec(kHuman, "t.yaml");
  EXPECT_EQ(spec.name, "t");
  EXPECT_EQ(spec.mode, ScenarioMode::human);
  EXPECT_EQ(spec.seed, 4u);
  EXPECT_EQ(spec.pipeline.coder.type, recognition::CoderType::llc);
  EXPECT_EQ(spec.pipeline.pooling.type, recognition::PoolingType::mlcw);
  EXPECT_EQ(spec.pipeline.dictionary.size, 64);
  EXPECT_EQ(spec.pipeline.classifier.type, recognition::ClassifierType::svm);
  EXPECT_DOUBLE_EQ(spec.pipeline.classifier.c, 2);
  EXPECT_EQ(spec.pipeline.dictionary.seed, 5u);  // derived from the scenario seed
  EXPECT_EQ(spec.voting.buffer, 10);
  EXPECT_DOUBLE_EQ(spec.voting.share, 0.8);
  ASSERT_TRUE(spec.world.test_day.has_value());
  EXPECT_EQ(spec.world.test_day->seed, 9u);
  ASSERT_EQ(spec.script.size(), 5u);
  EXPECT_EQ(spec.script[0].kind, CommandKind::train);
  EXPECT_EQ(spec.script[0].object, "mug_2");    // from world.objects
  EXPECT_DOUBLE_EQ(spec.script[0].seconds, 3);  // from defaults
  EXPECT_EQ(spec.script[0].line, 11);
  EXPECT_DOUBLE_EQ(spec.script[1].seconds, 1.5);
  EXPECT_EQ(spec.script[2].kind, CommandKind::what);
  EXPECT_EQ(spec.script[2].expect, "mug");
  EXPECT_EQ(spec.script[2].object, "mug_2");
  EXPECT_DOUBLE_EQ(spec.script[2].seconds, 2);
  EXPECT_EQ(spec.script[3].expect, "car");
  EXPECT_EQ(spec.script[3].day, 1);
  EXPECT_EQ(spec.script[4].kind, CommandKind::forget);
  EXPECT_EQ(spec.script[4].label, "all");
  ASSERT_EQ(spec.criteria.size(), 1u);
  EXPECT_EQ(spec.criteria[0].metric, "voted_accuracy");
  EXPECT_EQ(spec.criteria[0].op, ">=");
  EXPECT_DOUBLE_EQ(spec.criteria[0].value, 0.8);

  const nlohmann::json json = to_json(spec);
  EXPECT_EQ(json["mode"], "human");
  EXPECT_EQ(json["script"].size(), 5u);
  EXPECT_EQ(json["script"][1]["label"], "car");
}

TEST(ScenarioSpec, SetSeedRederivesEverySeed) {
  ScenarioSpec spec = parse_scenario_spec(kHuman, "t.yaml");
  set_seed(spec, 10);
  EXPECT_EQ(spec.seed, 10u);
  EXPECT_EQ(spec.pipeline.dictionary.seed, 11u);
  EXPECT_EQ(spec.pipeline.pooling.seed, 11u);
}

TEST(ScenarioSpec, ErrorsNameFileLineAndField) {
  struct Case {
    std::string yaml, field, message;
    int line;
  };
  const std::vector<Case> cases = {
      {"name: a\nmode: human\nscript: [forget all]\ncolour: 3\n", "colour", "unknown key", 4},
      {"name: a\nmode: flying\nscript: []\n", "mode", "unknown mode", 2},
      {"name: a\nmode: human\nworld:\n  objects: {mug: mug_99}\nscript: [train mug]\n",
       "world.objects.mug", "not in the object catalogue", 4},
      {"name: a\nmode: human\nscript:\n  - train mug\n", "script[0].train", "no object for label",
       4},
      {"name: a\nmode: human\nscript:\n  - train: {label: mug, object: mug_1, seconds: -1}\n",
       "script[0].train.seconds", "(0, 600]", 4},
      {"name: a\nmode: human\nscript:\n  - jump mug\n", "script[0]", "unknown command", 4},
      {"name: a\nmode: human\nscript:\n  - push mug\n", "script[0].push",
       "not a command of the human mode", 4},
      {"name: a\nmode: table-top\nscript:\n  - train: {label: m, object: mug_1}\n",
       "script[0].train", "not a command of the table-top mode", 4},
      {"name: a\nmode: human\npipeline:\n  coder: fancy\nscript: [forget all]\n", "pipeline.coder",
       "unknown coder", 4},
      {"name: a\nmode: human\npipeline:\n  dictionary_size: 0\nscript: [forget all]\n",
       "pipeline.dictionary", "", 4},
      {"name: a\nmode: human\nvoting: {buffer: 15, share: 1.5}\nscript: [forget all]\n",
       "voting.share", "(0, 1]", 3},
      {"name: a\nmode: human\nscript: [forget all]\ncriteria:\n  - {metric: x, op: '=>', "
       "value: 1}\n",
       "criteria[0].op", "unknown comparison", 5},
      {"name: a\nmode: human\nscript: [forget all]\ncriteria:\n  - {metric: x, op: '>='}\n",
       "criteria[0].value", "missing", 5},
      {"name: a\nmode: human\nscript: []\n", "script", "missing or empty", 3},
      {"name: a\nmode: stability\nstability: {objects: [mug_1], shift: 0}\n", "stability.shift",
       "[1, 16]", 3},
      {"name: a\nmode: human\nseed: 1.5\nscript: [forget all]\n", "seed", "integer", 3},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.yaml);
    const Error e = parse_error(c.yaml);
    EXPECT_EQ(e.file().value_or(""), "bad.yaml");
    EXPECT_THAT(e.field().value_or(""), HasSubstr(c.field));
    EXPECT_THAT(e.message(), HasSubstr(c.message));
    EXPECT_EQ(e.line().value_or(-1), c.line);
    EXPECT_THAT(std::string(e.what()), HasSubstr("bad.yaml:" + std::to_string(c.line)));
  }
}

TEST(ScenarioSpec, MissingFileAndSyntaxErrorsNameTheFile) {
  try {
    load_scenario_spec("/nonexistent/scenario.yaml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.file().value_or(""), "/nonexistent/scenario.yaml");
  }
  const Error e = parse_error("name: a\nmode: [human\n");
  EXPECT_THAT(e.message(), HasSubstr("YAML syntax error"));
  EXPECT_TRUE(e.line().has_value());
}

TEST(ScenarioSpec, TabletopCommandsAndShippedScenariosParse) {
  const ScenarioSpec spec = parse_scenario_spec(
      "name: t\nmode: table-top\nscript:\n  - name mug\n  - name: {label: cup, object: box}\n"
      "  - where cup\n  - what mug\n  - grasp cup\n",
      "t.yaml");
  ASSERT_EQ(spec.script.size(), 5u);
  EXPECT_EQ(spec.script[1].object, "box");
  EXPECT_EQ(spec.script[3].kind, CommandKind::what);
  EXPECT_EQ(spec.script[3].expect, "mug");
  EXPECT_EQ(spec.script[4].kind, CommandKind::grasp);

  const std::string dir = shipped_scenarios_directory();
  int shipped = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    EXPECT_NO_THROW(load_scenario_spec(entry.path().string()));
    ++shipped;
  }
  EXPECT_GE(shipped, 5);
}

}  // namespace
}  // namespace icub::scenarios
