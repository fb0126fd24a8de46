// `icub-twin dataset verify DIR` and `icub-twin dataset merge OUT SHARD_DIR...`: check a
// generated dataset without generating (datasets/dataset_verification.hpp), and combine shards
// that wrote their own directories into one dataset (datasets/dataset_merge.hpp).
// `icub-twin dataset check DIR`: whether DIR is in the released iCubWorld Transformations format
// or in the twin's hello-icubworld or categorization layout (datasets/icubworld_release_check.hpp).
// JSON (--json FILE): {"root", "format", "ok", "top_folders", "counts": {...},
// "deviation_count", "count_by_rule": {rule: n}, "deviations": [{"path", "line", "rule",
// "message"}]} with the deviations listed up to --max-report.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli/command_registry.hpp"
#include "cli/path_checks.hpp"
#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "datasets/dataset_merge.hpp"
#include "datasets/dataset_verification.hpp"
#include "datasets/icubworld_release_check.hpp"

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

struct CheckArguments {
  std::string directory;
  std::string format = "auto";
  bool any_length = false;
  std::size_t max_report = 1000;
  std::string json;
};

std::string plural(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

nlohmann::json to_json(const datasets::ReleaseCheckReport& report, const std::string& root) {
  const datasets::ReleaseCheckCounts& c = report.counts;
  nlohmann::json deviations = nlohmann::json::array();
  for (const datasets::ReleaseDeviation& d : report.deviations)
    deviations.push_back(
        {{"path", d.path}, {"line", d.line}, {"rule", d.rule}, {"message", d.message}});
  return {{"root", root},
          {"format", datasets::kReleaseFormatNames.print(report.format)},
          {"ok", report.ok()},
          {"top_folders", report.top_folders},
          {"counts",
           {{"parts", c.parts},
            {"cropped_parts", c.cropped_parts},
            {"objects", c.objects},
            {"frame_folders", c.frame_folders},
            {"frames", c.frames},
            {"lines", c.lines},
            {"annotations", c.annotations},
            {"image_set_ids", c.image_set_ids},
            {"crops", c.crops}}},
          {"deviation_count", report.deviation_count},
          {"count_by_rule", report.count_by_rule},
          {"deviations", deviations}};
}

// The check only reads DIR; a report written into it would change what it describes.
void refuse_json_inside(const CheckArguments& args) {
  if (args.json.empty()) return;
  const fs::path tree = fs::canonical(args.directory);
  const fs::path json = fs::weakly_canonical(args.json);
  const auto [tree_end, json_end] =
      std::mismatch(tree.begin(), tree.end(), json.begin(), json.end());
  (void)json_end;
  if (tree_end == tree.end())
    throw usage_error("the report would be written inside DIR, which the check never writes to",
                      "--json");
}

// What the check compared DIR with, for the last line and the error.
std::string format_description(datasets::ReleaseFormat format) {
  switch (format) {
    case datasets::ReleaseFormat::icwt:
      return "the released iCubWorld Transformations format";
    case datasets::ReleaseFormat::hello_icubworld:
      return "the hello-icubworld (iCubWorld 1.0) tree format";
    case datasets::ReleaseFormat::categorization:
      return "the categorization (iCubWorld Categorization) tree format";
    case datasets::ReleaseFormat::automatic:
      break;
  }
  return "every iCubWorld tree format";
}

std::string found_counts(const datasets::ReleaseCheckReport& report) {
  const datasets::ReleaseCheckCounts& c = report.counts;
  if (report.format == datasets::ReleaseFormat::hello_icubworld ||
      report.format == datasets::ReleaseFormat::categorization)
    return plural(c.objects, "object", "objects") + ", " +
           plural(c.frame_folders, "frame folder", "frame folders") + ", " +
           plural(c.frames, "frame", "frames") + ", " + plural(c.lines, "line", "lines") + ", " +
           plural(c.crops, "crop", "crops") + " read";
  std::string text = "(";
  text.append(plural(c.parts, "part", "parts")).append(", ");
  text.append(plural(c.cropped_parts, "cropped part", "cropped parts")).append("); ");
  text.append(plural(c.objects, "object", "objects")).append(", ");
  text.append(plural(c.frame_folders, "frame folder", "frame folders")).append(", ");
  text.append(plural(c.frames, "frame", "frames")).append(", ");
  text.append(plural(c.lines, "line", "lines")).append(" read; ");
  text.append(plural(c.annotations, "annotation", "annotations")).append(", ");
  return text.append(plural(c.image_set_ids, "image-set id", "image-set ids"));
}

void run_check(const CheckArguments& args) {
  refuse_json_inside(args);
  datasets::ReleaseCheckOptions options;
  try {
    options.format = datasets::kReleaseFormatNames.parse(args.format);
  } catch (const Error& e) {
    throw usage_error(e.message(), "--format");
  }
  options.check_frame_count = !args.any_length;
  options.max_reported = args.max_report;
  const datasets::ReleaseCheckReport report =
      datasets::check_icubworld_release(args.directory, options);
  for (const datasets::ReleaseDeviation& d : report.deviations) {
    if (d.line > 0)
      std::printf("%s:%d: [%s] %s\n", d.path.c_str(), d.line, d.rule.c_str(), d.message.c_str());
    else
      std::printf("%s: [%s] %s\n", d.path.c_str(), d.rule.c_str(), d.message.c_str());
  }
  if (report.deviations.size() < report.deviation_count)
    std::printf("... %zu more deviations not listed (--max-report)\n",
                report.deviation_count - report.deviations.size());
  std::string found;
  for (const std::string& folder : report.top_folders)
    found += (found.empty() ? "" : ", ") + folder;
  const bool preset = report.format == datasets::ReleaseFormat::hello_icubworld ||
                      report.format == datasets::ReleaseFormat::categorization;
  std::printf("checked %s%s%s: %s%s%s\n", args.directory.c_str(), preset ? " as " : "",
              preset ? datasets::kReleaseFormatNames.print(report.format).c_str() : "",
              found.empty() ? "nothing of the release" : found.c_str(), preset ? "; " : " ",
              found_counts(report).c_str());
  if (!report.ok()) std::printf("deviations by rule:\n");
  for (const auto& [rule, n] : report.count_by_rule) std::printf("  %-28s %zu\n", rule.c_str(), n);
  if (!args.json.empty())
    icub::write_file_atomically(args.json, to_json(report, args.directory).dump(2) + "\n");
  const std::string against = format_description(report.format);
  if (report.ok()) {
    std::printf("no deviations from %s\n", against.c_str());
    return;
  }
  std::string message = plural(report.deviation_count, "deviation", "deviations");
  message.append(" from ").append(against);
  throw Error(message).file(args.directory);
}

void register_dataset_command(CLI::App& app) {
  auto* dataset = app.add_subcommand(
      "dataset",
      "Check a dataset written by `icub-twin generate`, merge shard directories, or check a "
      "tree in the released iCubWorld Transformations format or the twin's hello-icubworld or "
      "categorization layout");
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

  auto check_args = std::make_shared<CheckArguments>();
  auto* check = dataset->add_subcommand(
      "check",
      "Check that DIR is an iCubWorld Transformations tree as the real set was released, so that "
      "its loaders read it unchanged, or a hello-icubworld or categorization tree as the twin "
      "lays them out (--format; by default what DIR holds); only reads DIR. Prints each "
      "deviation as `path:line: [rule] message` (paths relative to DIR), then what was found "
      "and the deviations by rule. Exit 0 without deviations, 1 with any.");
  check->footer(R"(
What is checked (docs/datasets.md#the-released-icubworld-transformations-format):
  partK/<category>/<category><N>/<SET>/day<D>/{left,right}/<8 digits>.jpg
    the category in its part (part1 book cellphone mouse pencilcase ringbinder, part2 hairbrush
    hairclip perfume sunglasses wallet, part3 flower glass mug remote soapdispenser, part4
    bodylotion ovenglove sodabottle sprayer squeezer); N = 1..10; SET one of ROT2D ROT3D SCALE
    TRANSL MIX; two days per set, one pair {day1,day2} .. {day7,day8}, the same for all sets;
    JPEG 640x480x3 (header and end marker); 100..499 frames per folder (--any-length: any)
  img_info.txt in each eye folder: a line per frame, `name img_t bb_t bb_cx bb_cy bbpxN bb_tlx
    bb_tly bb_w bb_h`; names in order, epoch stamps increasing, |img_t - bb_t| <= 0.5 s, a box
    inside 640x480 (no -1 "no box" lines), even coordinates, bbpxN a multiple of 4 (or -1)
  img_info_LR.txt in each day folder: 15 fields pairing a right and a left frame of that day,
    with their img_t as in the eyes' img_info.txt, at most 0.05 s apart
  partK_cropped/...: crops of at most 256x256, each a frame of the matching partK folder
  Annotations/<id>.xml (Pascal VOC: filename, size 640x480x3, imgtstamp, day, one object with
    name = the object, difficult, bndbox inside the image), Images/<id>.jpg, ImageSets/**/*.txt
    lists of ids such as mug/mug1/ROT2D/day5/left/00000147
hello-icubworld, categorization (docs/datasets.md#the-other-presets-trees):
  frames/{human,robot}/{train,test}/<object>/<5 digits>.png, the same objects in all four;
  frames/{train,demonstrator,categorization,robot,background}/<category>/<category><N>/...
    PNG frames of one size (generator.json's resolution, else the first frame's), numbered
    from 00000 without gaps, with img_info.txt: a line per frame, the same 10 fields; stamps
    in seconds from the sequence's start, non-decreasing; a box inside the image (bbpxN >= 0)
    or the no-box line `-1 -1 0 -1 -1 -1 -1`; robot mode: bbpxN -1 and the square crop window
  crops/<mode>/<split>/<object>/<5 digits>.png, crops/<set>/<category>/<instance>_<5 digits>.png:
    a crop for every frame with a box and none for the others; square, of side 80*W/320
    (human) or 160*W/320 (robot); 160*W/640 and 320*W/640 in categorization
Lines over 4096 bytes, unreadable files and links leading out of DIR are deviations too.

Examples:
  icub-twin dataset check /data/iCWT
  icub-twin dataset check small-set --any-length --max-report 20 --json check.json
  icub-twin dataset check hello          # written by generate --preset hello-icubworld)");
  check
      ->add_option("DIR", check_args->directory,
                   "The tree's folder (holding part1 .. part4, or frames and crops)")
      ->required()
      ->check(input_directory());
  check
      ->add_option("--format", check_args->format,
                   "The tree's format: " + datasets::kReleaseFormatNames.list() +
                       " (auto: partK/ or Annotations/ is icwt, frames/ or crops/ the preset that "
                       "generator.json or the folders name)")
      ->capture_default_str();
  check->add_flag("--any-length", check_args->any_length,
                  "icwt: accept frame folders of any number of frames (short test sets)");
  check
      ->add_option("--max-report", check_args->max_report,
                   "List at most N deviations (all are counted)")
      ->capture_default_str();
  check->add_option("--json", check_args->json, "Write the report as JSON to this file")
      ->check(output_file());
  check->callback([check_args] { run_check(*check_args); });
}

const CommandRegistration registration{"dataset", register_dataset_command};

}  // namespace
}  // namespace icub::cli
