// `icub-twin dataset verify DIR`: checks a generated dataset (docs/reliability.md): every
// sequence record under DIR/sequences parses, lists the frame count of DIR/generator.json, and
// every file it lists has its recorded size and checksum (--sizes-only: the size, a stat per
// file). Prints one line per damaged or incomplete sequence and a summary; exit 1 if any.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cli/command_registry.hpp"
#include "common/error.hpp"
#include "datasets/sequence_record.hpp"

namespace icub::cli {
namespace {
namespace fs = std::filesystem;

struct VerifyArguments {
  std::string directory;
  bool sizes_only = false;
};

// What DIR/generator.json says about the records: their frame count, if it records one, and
// whether they predate file lists (no "format").
struct RecordedInputs {
  std::optional<int> frames;
  datasets::OlderRecords older = datasets::OlderRecords::damaged;
};

RecordedInputs recorded_inputs(const fs::path& root) {
  const fs::path path = root / "generator.json";
  std::ifstream in(path);
  if (!in) return {};
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    if (!j.is_object()) throw Error("expected a JSON object").file(path.string());
    RecordedInputs inputs;
    if (j.contains("frames")) inputs.frames = j.at("frames").get<int>();
    if (!j.contains("format")) inputs.older = datasets::OlderRecords::accepted;
    return inputs;
  } catch (const nlohmann::json::exception& e) {
    throw Error(std::string("not JSON: ") + e.what()).file(path.string());
  }
}

void run_verify(const VerifyArguments& args) {
  const fs::path root = args.directory;
  const fs::path sequences = root / "sequences";
  if (!fs::is_directory(sequences))
    throw usage_error("not a generated dataset (no sequences/ folder): " + root.string(), "DIR");
  const RecordedInputs inputs = recorded_inputs(root);
  std::vector<fs::path> records, partial;
  for (const auto& entry : fs::recursive_directory_iterator(sequences)) {
    if (!entry.is_regular_file()) continue;
    const std::string name = entry.path().filename().string();
    if (name.ends_with(".jsonl")) records.push_back(entry.path());
    if (name.ends_with(".jsonl.partial")) partial.push_back(entry.path());
  }
  std::sort(records.begin(), records.end());
  std::sort(partial.begin(), partial.end());
  const auto id_of = [&](const fs::path& record, std::string_view suffix) {
    const std::string relative = record.lexically_relative(sequences).generic_string();
    return relative.substr(0, relative.size() - suffix.size());
  };
  const datasets::FileCheck check =
      args.sizes_only ? datasets::FileCheck::size : datasets::FileCheck::checksum;
  std::size_t damaged = 0;
  for (const fs::path& record : records) {
    if (const auto damage =
            datasets::record_damage(root, record, inputs.frames, check, inputs.older)) {
      std::printf("damaged: %s (%s)\n", id_of(record, ".jsonl").c_str(), damage->c_str());
      ++damaged;
    }
  }
  for (const fs::path& record : partial)
    std::printf("incomplete: %s\n", id_of(record, ".jsonl.partial").c_str());
  std::printf("%zu complete sequences checked (%s): %zu damaged, %zu incomplete\n", records.size(),
              args.sizes_only ? "sizes" : "sizes and checksums", damaged, partial.size());
  if (damaged > 0 || !partial.empty())
    throw Error(std::to_string(damaged) + " damaged and " + std::to_string(partial.size()) +
                " incomplete sequences; run the same generate command with --resume to redo "
                "them")
        .file(root.string());
}

void register_dataset_command(CLI::App& app) {
  auto* dataset = app.add_subcommand("dataset", "Check a dataset written by `icub-twin generate`");
  dataset->require_subcommand(1);
  auto args = std::make_shared<VerifyArguments>();
  auto* verify = dataset->add_subcommand(
      "verify",
      "Check every sequence record of DIR and the files it lists (size and checksum); exit 1 "
      "if a sequence is damaged or incomplete");
  verify->add_option("DIR", args->directory, "The dataset directory (generate --out)")->required();
  verify->add_flag("--sizes-only", args->sizes_only,
                   "Compare the sizes only (a stat per file) instead of reading every file");
  verify->callback([args] { run_verify(*args); });
}

const CommandRegistration registration{"dataset", register_dataset_command};

}  // namespace
}  // namespace icub::cli
