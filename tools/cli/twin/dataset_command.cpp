// `icub-twin dataset verify DIR` and `icub-twin dataset merge OUT SHARD_DIR...`: check a
// generated dataset without generating (datasets/dataset_verification.hpp), and combine shards
// that wrote their own directories into one dataset (datasets/dataset_merge.hpp).
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "cli/command_registry.hpp"
#include "cli/path_checks.hpp"
#include "common/error.hpp"
#include "datasets/dataset_merge.hpp"
#include "datasets/dataset_verification.hpp"

namespace icub::cli {
namespace {
namespace fs = std::filesystem;

struct VerifyArguments {
  std::string directory;
  bool sizes_only = false;
  std::string shard;
};

void print_all(const char* label, const std::vector<std::string>& items) {
  for (const std::string& item : items) std::printf("%s: %s\n", label, item.c_str());
}

void run_verify(const VerifyArguments& args) {
  std::optional<datasets::ShardSpec> shard;
  if (!args.shard.empty()) shard = datasets::ShardSpec::parse(args.shard);
  const datasets::VerificationReport report = datasets::verify_dataset(
      args.directory, args.sizes_only ? datasets::FileCheck::size : datasets::FileCheck::checksum,
      shard);
  print_all("damaged", report.damaged);
  print_all("pending", report.pending);
  print_all("extra", report.extra);
  print_all("inconsistent", report.inconsistent);
  std::printf(
      "%zu complete sequences checked (%s): %zu damaged, %zu pending, %zu extra files, %s\n",
      report.checked, args.sizes_only ? "sizes" : "sizes and checksums", report.damaged.size(),
      report.pending.size(), report.extra.size(),
      !report.plan_known ? "plan unknown (older generator.json)"
      : report.inconsistent.empty()
          ? (report.damaged.empty() && report.pending.empty() ? "manifest and summary consistent"
                                                              : "manifest not checked")
          : "manifest or summary inconsistent");
  if (report.ok()) return;
  std::string what;
  const auto add = [&](std::size_t n, const char* kind) {
    if (n > 0) what += (what.empty() ? "" : ", ") + std::to_string(n) + " " + kind;
  };
  add(report.damaged.size(), "damaged");
  add(report.pending.size(), "pending");
  add(report.extra.size(), "extra");
  add(report.inconsistent.size(), "inconsistent");
  std::string advice = "; run the same generate command with --resume to redo what is damaged";
  if (report.damaged.empty())
    advice =
        report.pending.empty() ? "" : "; pending sequences are still being written or not started";
  throw Error("the dataset is not whole: " + what + advice).file(args.directory);
}

struct MergeArguments {
  std::string out;
  std::vector<std::string> shards;
  bool verify = false;
  bool copy = false;
};

void run_merge(const MergeArguments& args) {
  datasets::MergeOptions options;
  options.out = args.out;
  for (const std::string& shard : args.shards) options.shards.emplace_back(shard);
  options.verify = args.verify;
  options.copy = args.copy;
  options.notice = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
  const datasets::MergeResult result = datasets::merge_datasets(options);
  std::printf(
      "merged %zu sequences into %s (%zu files linked, %zu copied); %zu were already there\n",
      result.sequences_placed, args.out.c_str(), result.files_linked, result.files_copied,
      result.sequences_already);
  if (!result.missing.empty()) {
    print_all("missing", result.missing);
    throw Error(std::to_string(result.missing.size()) +
                " planned sequences are in no shard yet (first: " + result.missing.front() +
                "); merge again once their shards are complete — what is merged stays")
        .file(args.out);
  }
  const datasets::GeneratorSummary& summary = result.dataset->summary;
  std::printf("dataset: %llu frames in %zu complete sequences\nmanifest: %s\nsummary:  %s\n",
              static_cast<unsigned long long>(summary.frames), summary.sequences_complete,
              result.dataset->manifest.c_str(), result.dataset->summary_json.c_str());
}

void register_dataset_command(CLI::App& app) {
  auto* dataset = app.add_subcommand(
      "dataset", "Check a dataset written by `icub-twin generate`, or merge shard directories");
  dataset->require_subcommand(1);

  auto verify_args = std::make_shared<VerifyArguments>();
  auto* verify = dataset->add_subcommand(
      "verify",
      "Check DIR against its plan (generator.json): every planned sequence complete, every file "
      "its record lists of the recorded size and checksum, no extra file, manifest.jsonl and "
      "summary.json consistent with the records. Sequences still being written (a shard still "
      "running on a shared file system) are listed as pending. Exit 1 if anything is wrong.");
  verify->add_option("DIR", verify_args->directory, "The dataset directory (generate --out)")
      ->required()
      ->check(input_directory());
  verify->add_flag("--sizes-only", verify_args->sizes_only,
                   "Compare the sizes only (a stat per file) instead of reading every file");
  verify->add_option("--shard", verify_args->shard,
                     "Check only shard I/N of the plan (or auto, as generate --shard)");
  verify->callback([verify_args] { run_verify(*verify_args); });

  auto merge_args = std::make_shared<MergeArguments>();
  auto* merge = dataset->add_subcommand(
      "merge",
      "Combine shard directories (each written by `generate --shard I/N --out SHARD_DIR`) into "
      "one dataset OUT: checks that they share one plan and that their sequences are whole, "
      "hard-links their files into OUT (copies across file systems), then assembles the manifest "
      "and summary.json over the whole plan. Resumable: a merge cut short is run again.");
  merge->footer(R"(
Examples:
  icub-twin dataset merge hello /scratch/node1/hello /scratch/node2/hello
  icub-twin dataset merge hello        # the shards all wrote into hello: assemble it
  icub-twin dataset verify hello)");
  merge->add_option("OUT", merge_args->out, "The merged dataset's directory (created)")
      ->required()
      ->check(output_directory());
  merge
      ->add_option("SHARD_DIR", merge_args->shards,
                   "The shards' directories (none: OUT is the directory the shards shared)")
      ->check(input_directory());
  merge->add_flag("--verify", merge_args->verify,
                  "Read every file to compare its checksum before placing it (copies always are)");
  merge->add_flag("--copy", merge_args->copy,
                  "Copy every file, also where a hard link could be made (OUT then shares no "
                  "inode with the shards)");
  merge->callback([merge_args] { run_merge(*merge_args); });
}

const CommandRegistration registration{"dataset", register_dataset_command};

}  // namespace
}  // namespace icub::cli
