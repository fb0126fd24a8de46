// OptionTable: one declaration per field drives the check (errors name the dotted field), JSON
// both ways (nested by the dots), text (the command line) and YAML; included tables keep their
// names. Also the value codecs of option_values.hpp.
#include "common/option_table.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

namespace {

using icub::Error;
using icub::OptionTable;
namespace checks = icub::option_checks;

enum class Shape { box, ball };
constexpr auto kShapeNames =
    icub::enum_names<Shape>("shape", {{Shape::box, "box"}, {Shape::ball, "ball"}});

struct Grid {
  int step = 4;
  std::vector<int> sizes{16};
  float weight = 0.5f;
  bool smooth = false;
  Shape shape = Shape::box;
  std::uint64_t seed = 7;
  std::string label = "x";
  std::vector<double> costs{1, 10};
};

struct Job {
  Grid grid;
  int threads = 0;
};

const OptionTable<Grid>& grid_table() {
  static const auto table =
      OptionTable<Grid>()
          .add("grid.step", &Grid::step, "Step in pixels", checks::at_least(1))
          .add("grid.sizes", &Grid::sizes, "Patch sides", checks::non_empty<int>())
          .add("grid.weight", &Grid::weight, "Weight", checks::in_range(0.0f, 1.0f))
          .add("grid.smooth", &Grid::smooth, "Smooth first")
          .add_enum("grid.shape", &Grid::shape, "Shape", kShapeNames)
          .add("grid.seed", &Grid::seed, "Seed")
          .add("grid.label", &Grid::label, "Label")
          .absent_means_default()
          .add("grid.costs", &Grid::costs, "Costs", checks::each(checks::above(0.0)))
          .rule([](const Grid& g) {
            for (int size : g.sizes)
              if (size < g.step)
                throw icub::usage_error("every size must be ≥ grid.step", "grid.sizes");
          });
  return table;
}

const OptionTable<Job>& job_table() {
  static const auto table = OptionTable<Job>()
                                .include(&Job::grid, grid_table())
                                .add("threads", &Job::threads, "Worker threads");
  return table;
}

Error check_error(const Job& job) {
  try {
    job_table().check(job);
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "no error";
  return Error("none");
}

TEST(OptionTable, FieldsKeepTheirDottedNamesInOrder) {
  std::vector<std::string> names;
  for (const auto& field : job_table().fields()) names.push_back(field.name);
  EXPECT_EQ(names, (std::vector<std::string>{"grid.step", "grid.sizes", "grid.weight",
                                             "grid.smooth", "grid.shape", "grid.seed", "grid.label",
                                             "grid.costs", "threads"}));
  EXPECT_TRUE(job_table().find("grid.smooth")->is_switch);
  EXPECT_FALSE(job_table().find("grid.step")->is_switch);
  EXPECT_EQ(job_table().find("grid.shape")->help, "Shape (box | ball)");
  EXPECT_EQ(job_table().find("grid.step")->kind, "integer");
  EXPECT_EQ(job_table().find("nothing"), nullptr);
}

TEST(OptionTable, CheckNamesTheDottedFieldWithTheRange) {
  EXPECT_NO_THROW(job_table().check(Job{}));
  Job job;
  job.grid.step = 0;
  Error e = check_error(job);
  EXPECT_EQ(e.field().value_or(""), "grid.step");
  EXPECT_EQ(e.message(), "must be ≥ 1, got 0");
  EXPECT_EQ(e.kind(), Error::Kind::bad_usage);
  EXPECT_STREQ(e.what(), "grid.step: must be ≥ 1, got 0");

  job = {};
  job.grid.weight = 1.5f;
  e = check_error(job);
  EXPECT_EQ(e.field().value_or(""), "grid.weight");
  EXPECT_EQ(e.message(), "must lie in [0, 1], got 1.5");

  job = {};
  job.grid.costs = {1, -2};
  EXPECT_EQ(check_error(job).field().value_or(""), "grid.costs");

  job = {};
  job.grid.sizes = {};
  EXPECT_EQ(check_error(job).message(), "needs at least one value");

  job = {};
  job.grid.sizes = {2};  // passes its own check, fails the rule
  e = check_error(job);
  EXPECT_EQ(e.field().value_or(""), "grid.sizes");
  EXPECT_EQ(e.message(), "every size must be ≥ grid.step");
}

TEST(OptionTable, JsonIsNestedByTheDotsAndRoundTrips) {
  Job job;
  job.grid.sizes = {8, 16};
  job.grid.shape = Shape::ball;
  job.grid.seed = 1ull << 40;
  job.threads = 3;
  const nlohmann::json json = job_table().to_json(job);
  EXPECT_EQ(json, nlohmann::json::parse(R"({"grid": {"step": 4, "sizes": [8, 16],
      "weight": 0.5, "smooth": false, "shape": "ball", "seed": 1099511627776, "label": "x",
      "costs": [1.0, 10.0]}, "threads": 3})"));
  Job back;
  job_table().from_json(json, back);
  EXPECT_EQ(job_table().to_json(back), json);
  EXPECT_EQ(back.grid.shape, Shape::ball);
  EXPECT_EQ(back.grid.seed, 1ull << 40);
}

TEST(OptionTable, AFieldMarkedAbsentMeansDefaultMayBeMissingFromJson) {
  nlohmann::json json = job_table().to_json(Job{});
  json["grid"].erase("label");
  Job job;
  job.grid.label = "kept";
  job_table().from_json(json, job);  // through include() too
  EXPECT_EQ(job.grid.label, "kept");
  json["grid"]["label"] = 3;  // present but ill-typed: still an error
  EXPECT_THROW(job_table().from_json(json, job), Error);
  EXPECT_THROW(OptionTable<Grid>().absent_means_default(), Error);
}

TEST(OptionTable, JsonErrorsNameTheDottedField) {
  const auto field_of = [](nlohmann::json json) {
    Job job;
    try {
      job_table().from_json(json, job);
    } catch (const Error& e) {
      return e.field().value_or("");
    }
    return std::string("no error");
  };
  nlohmann::json json = job_table().to_json(Job{});
  json["grid"].erase("weight");
  EXPECT_EQ(field_of(json), "grid.weight");
  json = job_table().to_json(Job{});
  json["grid"]["step"] = "four";
  EXPECT_EQ(field_of(json), "grid.step");
  json = job_table().to_json(Job{});
  json["grid"]["shape"] = "cone";
  EXPECT_EQ(field_of(json), "grid.shape");
  json = job_table().to_json(Job{});
  json["unknown"] = 1;  // keys the table does not know are ignored
  EXPECT_EQ(field_of(json), "no error");
}

TEST(OptionTable, SetParsesTextAndNamesTheFieldOnError) {
  Job job;
  const auto& table = job_table();
  table.set(job, "grid.step", "8");
  table.set(job, "grid.sizes", "8,16,24");
  table.set(job, "grid.weight", "0.25");
  table.set(job, "grid.smooth", "true");
  table.set(job, "grid.shape", "ball");
  table.set(job, "grid.seed", "18446744073709551615");
  table.set(job, "grid.label", "a b");
  table.set(job, "grid.costs", "0.5,2e3");
  table.set(job, "threads", "-1");
  EXPECT_EQ(job.grid.step, 8);
  EXPECT_EQ(job.grid.sizes, (std::vector<int>{8, 16, 24}));
  EXPECT_FLOAT_EQ(job.grid.weight, 0.25f);
  EXPECT_TRUE(job.grid.smooth);
  EXPECT_EQ(job.grid.shape, Shape::ball);
  EXPECT_EQ(job.grid.seed, 18446744073709551615ull);
  EXPECT_EQ(job.grid.label, "a b");
  EXPECT_EQ(job.grid.costs, (std::vector<double>{0.5, 2000}));
  EXPECT_EQ(job.threads, -1);

  const auto error_of = [&](const std::string& name, const std::string& text) {
    try {
      table.set(job, name, text);
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), Error::Kind::bad_usage);
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error_of("grid.step", "4x"), "grid.step: expected an integer, got '4x'");
  EXPECT_EQ(error_of("grid.seed", "-1"), "grid.seed: expected a non-negative integer, got '-1'");
  EXPECT_EQ(error_of("grid.sizes", "8,,16"),
            "grid.sizes: expected a comma-separated list of integers, got '8,,16'");
  EXPECT_EQ(error_of("grid.smooth", "maybe"), "grid.smooth: expected true or false, got 'maybe'");
  EXPECT_EQ(error_of("grid.shape", "cone"),
            "grid.shape: unknown shape 'cone' (expected box or ball)");
  EXPECT_EQ(error_of("grid.weight", ""), "grid.weight: expected a number, got ''");
  EXPECT_EQ(error_of("grid.stride", "1"), "grid.stride: unknown option 'grid.stride'");
}

TEST(OptionTable, PrintShowsTheValuesAsText) {
  const Job job;
  const auto print = [&](const std::string& name) { return job_table().find(name)->print(job); };
  EXPECT_EQ(print("grid.step"), "4");
  EXPECT_EQ(print("grid.sizes"), "16");
  EXPECT_EQ(print("grid.weight"), "0.5");
  EXPECT_EQ(print("grid.smooth"), "false");
  EXPECT_EQ(print("grid.shape"), "box");
  EXPECT_EQ(print("grid.costs"), "1,10");
  // Text → value → text round trip.
  Job copy;
  for (const auto& field : job_table().fields()) field.parse(copy, field.print(job));
  EXPECT_EQ(job_table().to_json(copy), job_table().to_json(job));
}

TEST(OptionTable, YamlValuesAreTypedAndErrorsNameFileLineAndField) {
  const YAML::Node root = YAML::Load(
      "step: 2\nsizes: [4, 8]\nshape: ball\nweight: 0.75\n"
      "smooth: true\nbad: [1, x]\nseed: -3\n");
  const icub::yaml::YamlContext context{"job.yaml"};
  const auto& table = job_table();
  Job job;
  table.find("grid.step")->from_yaml(job, root["step"], "step", context);
  table.find("grid.sizes")->from_yaml(job, root["sizes"], "sizes", context);
  table.find("grid.shape")->from_yaml(job, root["shape"], "shape", context);
  table.find("grid.weight")->from_yaml(job, root["weight"], "weight", context);
  table.find("grid.smooth")->from_yaml(job, root["smooth"], "smooth", context);
  EXPECT_EQ(job.grid.step, 2);
  EXPECT_EQ(job.grid.sizes, (std::vector<int>{4, 8}));
  EXPECT_EQ(job.grid.shape, Shape::ball);
  EXPECT_FLOAT_EQ(job.grid.weight, 0.75f);
  EXPECT_TRUE(job.grid.smooth);
  const auto error_of = [&](const std::string& name, const char* key) {
    try {
      table.find(name)->from_yaml(job, root[key], key, context);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error_of("grid.sizes", "bad"), "job.yaml:6: bad[1]: expected a number, got 'x'");
  EXPECT_EQ(error_of("grid.step", "sizes"), "job.yaml:2: sizes: expected a number");
  EXPECT_EQ(error_of("grid.shape", "step"),
            "job.yaml:1: step: unknown shape '2' (expected box or ball)");
  EXPECT_EQ(error_of("grid.seed", "seed"),
            "job.yaml:7: seed: expected a non-negative integer, got '-3'");
}

}  // namespace
