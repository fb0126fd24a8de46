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
  objects: {mug: mug_2, car: car_1}
  test_day: {index: 2, seed: 9}
pipeline: {coder: llc, pooling: mlcw, dictionary_size: 64, classifier: svm, c: 2}
voting: {buffer: 10, share: 0.8}
defaults: {train_seconds: 3, what_seconds: 2}
script:
  - train mug
  - train: {label: car, seconds: 1.5}
  - what mug
  - what: {object: car_1, expect: car, seconds: 1, day: 1}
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

// A minimal human-mode file with `pipeline` as its pipeline section.
std::string with_pipeline(const std::string& pipeline) {
  return "name: a\nmode: human\npipeline:\n" + pipeline + "script: [forget all]\n";
}

TEST(ScenarioSpec, DottedPipelineKeysAndTheirOldAliasesReadTheSameOptions) {
  const ScenarioSpec old_keys = parse_scenario_spec(
      with_pipeline("  coder: llc\n  neighbours: 3\n  sc_lambda: 0.2\n  pooling: mwl\n"
                    "  levels: [0, 1]\n  mwl_clusters: 8\n  mlcw_level: 2\n  mlcw_folds: 4\n"
                    "  dictionary_size: 64\n  dictionary_samples: 9000\n"
                    "  dictionary_iterations: 12\n  classifier: svm\n  c: 2\n"
                    "  rls_lambda: 0.5\n  weighted: true\n  step: 6\n  patch: 24\n"
                    "  power: 0.5\n  threads: 2\n"),
      "old.yaml");
  const ScenarioSpec dotted = parse_scenario_spec(
      with_pipeline("  coder.type: llc\n  coder.neighbours: 3\n  coder.lambda: 0.2\n"
                    "  pooling.type: mwl\n  pooling.levels: [0, 1]\n"
                    "  pooling.mwl_clusters: 8\n  pooling.mlcw_level: 2\n"
                    "  pooling.mlcw_folds: 4\n  dictionary.size: 64\n"
                    "  dictionary.max_samples: 9000\n  dictionary.max_iterations: 12\n"
                    "  classifier.type: svm\n  classifier.c: 2\n  classifier.lambda: 0.5\n"
                    "  classifier.weighted: true\n  sift.step: 6\n  sift.patch_sizes: [24]\n"
                    "  normalization.power: 0.5\n  threads: 2\n"),
      "new.yaml");
  EXPECT_EQ(recognition::to_json(old_keys.pipeline), recognition::to_json(dotted.pipeline));
  EXPECT_EQ(dotted.pipeline.dictionary.size, 64);
  EXPECT_EQ(dotted.pipeline.pooling.type, recognition::PoolingType::mwl);
  EXPECT_EQ(dotted.pipeline.sift.patch_sizes, std::vector<int>{24});
  EXPECT_EQ(dotted.pipeline.dictionary.seed, 2u);  // still derived from the scenario seed
  EXPECT_EQ(old_keys.pipeline_keys["patch"], nlohmann::json::array({24}));
  EXPECT_EQ(dotted.pipeline_keys["dictionary.size"], 64);
  // Fields without an old key: approximate BCE, custom grids, the SVM solver.
  const ScenarioSpec more = parse_scenario_spec(
      with_pipeline("  coder.type: bce-ann\n  coder.bce_comparisons: 200\n"
                    "  pooling.grids: [[1, 1], [3, 1]]\n  classifier.dual: false\n"),
      "more.yaml");
  EXPECT_EQ(more.pipeline.coder.type, recognition::CoderType::bce_ann);
  EXPECT_EQ(more.pipeline.coder.bce_comparisons, 200);
  ASSERT_EQ(more.pipeline.pooling.grids.size(), 2u);
  EXPECT_EQ(more.pipeline.pooling.grids[1].cols, 3);
  EXPECT_FALSE(more.pipeline.classifier.dual);
  // The scenario defaults stay where the file says nothing.
  EXPECT_EQ(more.pipeline.dictionary.size, 128);
  EXPECT_EQ(more.pipeline.classifier.type, recognition::ClassifierType::rls);
}

TEST(ScenarioSpec, PipelineErrorsNameTheDottedFieldAndTheLine) {
  struct Case {
    std::string pipeline, text;
  };
  for (const Case& c : std::vector<Case>{
           {"  dictionary.size: 1\n", "bad.yaml:4: pipeline.dictionary.size: must be ≥ 2, got 1"},
           {"  coder: llc\n  dictionary_size: 1\n",
            "bad.yaml:5: pipeline.dictionary.size: must be ≥ 2, got 1"},
           {"  coder.type: fisher\n",
            "bad.yaml:4: pipeline.coder.type: unknown coder 'fisher' (expected vq, sc, llc, bce "
            "or bce-ann)"},
           {"  pooling.levels: [0, x]\n",
            "bad.yaml:4: pipeline.pooling.levels[1]: expected a number"},
           {"  coder.typo: 3\n", "bad.yaml:4: pipeline.coder.typo: unknown key (typo?)"},
           {"  dictionary.seed: 3\n",
            "bad.yaml:4: pipeline.dictionary.seed: derived from the scenario's seed"},
           {"  coder: llc\n  coder.type: sc\n",
            "bad.yaml:5: pipeline.coder.type: sets coder.type again (already set as coder)"},
           {"  patch: [8, 16]\n", "bad.yaml:4: pipeline.patch: expected a number"},
       }) {
    SCOPED_TRACE(c.pipeline);
    const Error e = parse_error(with_pipeline(c.pipeline));
    EXPECT_THAT(std::string(e.what()), HasSubstr(c.text));
  }
}

TEST(ScenarioSpec, ModesAndCommandsRoundTripTheirNames) {
  for (const ScenarioMode mode : kScenarioModeNames.values())
    EXPECT_EQ(kScenarioModeNames.parse(to_string(mode)), mode);
  for (const CommandKind kind : kCommandKindNames.values())
    EXPECT_EQ(kCommandKindNames.parse(to_string(kind)), kind);
  EXPECT_EQ(to_string(ScenarioMode::tabletop), "table-top");
  const Error e = parse_error("name: a\nmode: flying\nscript: []\n");
  EXPECT_THAT(e.message(), HasSubstr("(expected human, robot, table-top or stability)"));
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
      // A scene name longer than the file system allows is a missing scene, not a crash.
      {"name: a\nmode: human\nworld:\n  scene: " + std::string(5000, 's') +
           ".yaml\nscript: [forget all]\n",
       "world.scene", "no such scene file", 4},
      // Keys that are lists, and bytes that are not UTF-8: once yaml-cpp's exception, and JSON
      // reports that could not be written.
      {"name: a\nmode: human\npipeline:\n  [coder]: vq\nscript: [forget all]\n", "pipeline",
       "expected a key", 4},
      {"name: a\nmode: human\nscript:\n  - {[train]: mug}\n", "script[0]", "expected a key", 4},
      {"name: a\nmode: human\nscript: [forget all]\ncriteria: []\n# caf\xe9\n", "", "not UTF-8", 5},
      // A control character (here DEL; NUL too, which yaml-cpp read as an escape).
      {"name: a\nmode: human\nscript: [\"name gree\x7f_x\"]\n", "", "control character (0x7F)", 3},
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
