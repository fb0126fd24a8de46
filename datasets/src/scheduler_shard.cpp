#include "datasets/scheduler_shard.hpp"

#include <charconv>
#include <cstdlib>
#include <string_view>

#include "common/error.hpp"

namespace icub::datasets {
namespace {

Error shard_error(const std::string& message) {
  return usage_error("auto: " + message, "shard");
}

// A non-negative integer variable; none when it is not set.
std::optional<long long> number(const Environment& environment, const std::string& name) {
  const std::optional<std::string> text = environment(name);
  if (!text) return std::nullopt;
  long long value = -1;
  const auto [end, error] = std::from_chars(text->data(), text->data() + text->size(), value);
  if (text->empty() || error != std::errc() || end != text->data() + text->size() || value < 0 ||
      value > 0x7fffffff)
    throw shard_error(name + "='" + *text + "' is not a non-negative integer");
  return value;
}

ShardSpec from_slurm(std::optional<int> given, const Environment& environment, long long id) {
  ShardSpec shard;
  const std::string job = environment("SLURM_ARRAY_JOB_ID").value_or("?");
  if (given) {
    // The task id is the shard: right for the first submission and for a resubmitted index.
    if (id >= *given)
      throw shard_error("SLURM_ARRAY_TASK_ID=" + std::to_string(id) +
                        " is not below N = " + std::to_string(*given) + "; number the array 0 to " +
                        std::to_string(*given - 1));
    shard.index = static_cast<int>(id);
    shard.count = *given;
    shard.origin = "Slurm array job " + job + " task " + std::to_string(id) + " (N given)";
    return shard;
  }
  const auto required = [&](const std::string& name) {
    const auto value = number(environment, name);
    if (!value) throw shard_error("SLURM_ARRAY_TASK_ID is set but " + name + " is not");
    return *value;
  };
  const long long first = required("SLURM_ARRAY_TASK_MIN");
  const long long last = required("SLURM_ARRAY_TASK_MAX");
  const long long count = required("SLURM_ARRAY_TASK_COUNT");
  const long long step = number(environment, "SLURM_ARRAY_TASK_STEP").value_or(1);
  // A resubmitted index (--array=3) is an array of its own, of one task: only an array numbered
  // 0..N-1 tells N.
  if (first != 0 || step != 1 || last != count - 1)
    throw shard_error("the array is not 0-" + std::to_string(count - 1) + " (its " +
                      std::to_string(count) + " task(s) run from " + std::to_string(first) +
                      " to " + std::to_string(last) +
                      ": a list, a step or a resubmitted index), so it does not tell N; give "
                      "the count as auto/N");
  shard.index = static_cast<int>(id);
  shard.count = static_cast<int>(count);
  shard.origin =
      "Slurm array job " + job + " task " + std::to_string(id) + " of 0-" + std::to_string(last);
  return shard;
}

}  // namespace

Environment process_environment() {
  return [](const std::string& name) -> std::optional<std::string> {
    const char* value = std::getenv(name.c_str());
    if (value == nullptr) return std::nullopt;
    return std::string(value);
  };
}

ShardSpec shard_from_scheduler(std::optional<int> count, const Environment& environment) {
  if (count && *count < 1) throw shard_error("N must be ≥ 1");
  if (const auto id = number(environment, "SLURM_ARRAY_TASK_ID"))
    return from_slurm(count, environment, *id);
  if (const auto index = number(environment, "JOB_COMPLETION_INDEX")) {
    if (!count)
      throw shard_error(
          "a Kubernetes Indexed Job gives the index (JOB_COMPLETION_INDEX) but not the count; "
          "give the count as auto/N, N = the Job's completions");
    if (*index >= *count)
      throw shard_error("JOB_COMPLETION_INDEX=" + std::to_string(*index) +
                        " is not below N = " + std::to_string(*count));
    ShardSpec shard;
    shard.index = static_cast<int>(*index);
    shard.count = *count;
    shard.origin = "Kubernetes Indexed Job, JOB_COMPLETION_INDEX=" + std::to_string(*index);
    return shard;
  }
  if (environment("SLURM_JOB_ID"))
    throw shard_error(
        "this Slurm job is not an array job (no SLURM_ARRAY_TASK_ID); submit it with "
        "an array numbered 0 to N-1, or give I/N");
  throw shard_error(
      "no scheduler index in the environment (neither Slurm's SLURM_ARRAY_TASK_ID nor "
      "Kubernetes' JOB_COMPLETION_INDEX); give I/N");
}

}  // namespace icub::datasets
