// `--shard auto`: the shard of a Slurm array task or a Kubernetes Indexed Job pod, read from the
// environment the scheduler sets, and a clear usage error for anything else.
#include "datasets/scheduler_shard.hpp"

#include <gtest/gtest.h>

#include <map>

#include "common/error.hpp"

namespace icub::datasets {
namespace {

Environment environment(std::map<std::string, std::string> variables) {
  return [variables](const std::string& name) -> std::optional<std::string> {
    const auto found = variables.find(name);
    if (found == variables.end()) return std::nullopt;
    return found->second;
  };
}

std::string refusal(std::optional<int> count, std::map<std::string, std::string> variables) {
  try {
    shard_from_scheduler(count, environment(std::move(variables)));
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), Error::Kind::bad_usage);
    EXPECT_EQ(e.field().value_or(""), "shard");
    return e.message();
  }
  return "accepted";
}

// The variables Slurm sets in task `id` of an array job 81 (MIN, MAX, COUNT, STEP).
std::map<std::string, std::string> slurm_task(const char* id, const char* first, const char* last,
                                              const char* count, const char* step = "1") {
  return {{"SLURM_JOB_ID", "84"},         {"SLURM_ARRAY_JOB_ID", "81"},
          {"SLURM_ARRAY_TASK_ID", id},    {"SLURM_ARRAY_TASK_MIN", first},
          {"SLURM_ARRAY_TASK_MAX", last}, {"SLURM_ARRAY_TASK_COUNT", count},
          {"SLURM_ARRAY_TASK_STEP", step}};
}

const std::map<std::string, std::string> kSlurmTask2Of0To3 = slurm_task("2", "0", "3", "4");

TEST(SchedulerShard, SlurmArrayTaskGivesIndexAndCount) {
  const ShardSpec shard = shard_from_scheduler(std::nullopt, environment(kSlurmTask2Of0To3));
  EXPECT_EQ(shard.index, 2);
  EXPECT_EQ(shard.count, 4);
  EXPECT_EQ(shard.origin, "Slurm array job 81 task 2 of 0-3");
  EXPECT_EQ(shard_from_scheduler(4, environment(kSlurmTask2Of0To3)).index, 2);  // auto/4 agrees
}

// An index resubmitted on its own (its task was cancelled before it started) is a one-task
// array: its count says 1, so only a given N keeps it shard 3 of 4.
TEST(SchedulerShard, AResubmittedIndexNeedsTheCountGiven) {
  const auto resubmitted = slurm_task("3", "3", "3", "1");
  const ShardSpec shard = shard_from_scheduler(4, environment(resubmitted));
  EXPECT_EQ(shard.index, 3);
  EXPECT_EQ(shard.count, 4);
  EXPECT_EQ(shard.origin, "Slurm array job 81 task 3 (N given)");
  EXPECT_NE(refusal(std::nullopt, resubmitted).find("give the count as auto/N"), std::string::npos);
  const auto step = slurm_task("2", "0", "6", "4", "2");  // --array=0-6:2
  EXPECT_NE(refusal(std::nullopt, step).find("a list, a step or a resubmitted index"),
            std::string::npos);
}

TEST(SchedulerShard, KubernetesIndexedJobNeedsTheCountGiven) {
  const auto pod = environment({{"JOB_COMPLETION_INDEX", "5"}});
  const ShardSpec shard = shard_from_scheduler(8, pod);
  EXPECT_EQ(shard.index, 5);
  EXPECT_EQ(shard.count, 8);
  EXPECT_EQ(shard.origin, "Kubernetes Indexed Job, JOB_COMPLETION_INDEX=5");
  EXPECT_NE(refusal(std::nullopt, {{"JOB_COMPLETION_INDEX", "5"}})
                .find("give the count as auto/N, N = the Job's completions"),
            std::string::npos);
  EXPECT_NE(refusal(4, {{"JOB_COMPLETION_INDEX", "5"}}).find("is not below N = 4"),
            std::string::npos);
}

TEST(SchedulerShard, EverythingElseIsAClearUsageError) {
  EXPECT_NE(refusal(std::nullopt, {}).find("no scheduler index in the environment"),
            std::string::npos);
  EXPECT_NE(refusal(std::nullopt, {{"SLURM_JOB_ID", "7"}}).find("not an array job"),
            std::string::npos);
  const auto list = slurm_task("4", "1", "9", "3");  // --array=1,4,9
  EXPECT_NE(refusal(std::nullopt, list).find("the array is not 0-2"), std::string::npos);
  EXPECT_NE(refusal(2, kSlurmTask2Of0To3).find("SLURM_ARRAY_TASK_ID=2 is not below N = 2"),
            std::string::npos);
  const auto malformed = slurm_task("two", "0", "3", "4");
  EXPECT_EQ(refusal(std::nullopt, malformed),
            "auto: SLURM_ARRAY_TASK_ID='two' is not a non-negative integer");
  auto incomplete = kSlurmTask2Of0To3;
  incomplete.erase("SLURM_ARRAY_TASK_COUNT");
  EXPECT_NE(refusal(std::nullopt, incomplete).find("SLURM_ARRAY_TASK_COUNT is not"),
            std::string::npos);
}

TEST(SchedulerShard, ParseReadsAutoAndAutoSlashN) {
  EXPECT_THROW(ShardSpec::parse("auto/0"), Error);
  EXPECT_THROW(ShardSpec::parse("auto/x"), Error);
  EXPECT_EQ(ShardSpec::parse("1/3").origin, "");
}

}  // namespace
}  // namespace icub::datasets
