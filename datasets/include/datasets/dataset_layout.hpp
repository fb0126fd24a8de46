// Where the synthetic iCubWorld generator puts things (the released layouts these follow are in
// docs/datasets.md#the-released-icubworld-sets), and how its work is
// split into shards.
//
// A dataset is a list of sequences (acquisitions: one object, one mode, one set, one day). Each
// sequence owns its files exclusively, so it can be redone on its own after a killed run:
//
//  hello-icubworld (iCubWorld 1.0: object × {human, robot} × {train, test}):
//    frames  DIR/frames/<mode>/<split>/<instance>/NNNNN.png
//    crops   DIR/crops/<mode>/<split>/<instance>/NNNNN.png      (owns the directory)
//  categorization (sets: train, demonstrator, categorization, robot, background):
//    frames  DIR/frames/<set>/<category>/<instance>/NNNNN.png
//    crops   DIR/crops/<set>/<category>/<instance>_NNNNN.png    (owns the "<instance>_" files)
//  transformations (sets: ROT2D, ROT3D, SCALE, TRANSL, MIX; days 1, 2):
//    frames  DIR/Images/<category>/<instance>/<set>/day<N>/{left,right}/NNNNN.jpg
//    crops   DIR/crops/<set>/day<N>/<category>/<instance>_NNNNN.png
//  every frame directory (the left one for transformations) holds an img_info.txt in the
//  iCubWorld Transformations format, with the detected boxes;
//  sequence manifests DIR/sequences/<id>.jsonl (see dataset_writer.hpp).
// Every crop root (DIR/crops/<mode>/<split>, DIR/crops/<set>, DIR/crops/<set>/day<N>) is an
// image-folder dataset (`<root>/<class>/*.png`) that `icub-twin evaluate` reads as is.
//
// Shards: `--shard I/N` (0 ≤ I < N) takes the sequences at positions p ≡ I (mod N) of the
// canonical sequence list — disjoint, deterministic, and their union is the whole list.
//
//   SequencePaths paths = sequence_paths("out", key);
//   ShardSpec shard = ShardSpec::parse("1/4");
//   for (std::size_t p : shard_positions(keys.size(), shard)) generate(keys[p]);
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/enum_names.hpp"
#include "perception/image_box.hpp"
#include "sim/exploration/exploration_mode.hpp"

namespace icub::datasets {

enum class DatasetPreset { hello_icubworld, categorization, transformations };
inline constexpr auto kDatasetPresetNames =
    enum_names<DatasetPreset>("preset", {{DatasetPreset::hello_icubworld, "hello-icubworld"},
                                         {DatasetPreset::categorization, "categorization"},
                                         {DatasetPreset::transformations, "transformations"}});
std::string_view preset_name(DatasetPreset preset);  // "hello-icubworld", ...
DatasetPreset parse_preset(std::string_view name);   // usage error (field "preset") if unknown

struct SequenceKey {
  DatasetPreset preset = DatasetPreset::hello_icubworld;
  sim::ExplorationMode mode = sim::ExplorationMode::human;
  std::string split = "train";  // "train" | "test"
  std::string set = "train";    // see above; hello-icubworld uses split as set
  std::string category;
  std::string instance;
  int day = 1;

  // Unique name within a dataset, '/'-separated, e.g. "human/train/mug1" (hello-icubworld),
  // "demonstrator/mug/mug1", "ROT2D/day1/mug/mug1" (transformations). Throws icub::Error if a
  // component is empty or would escape its directory ('/', "..", leading '.').
  std::string id() const;
};

struct SequencePaths {
  std::filesystem::path frames_dir;        // left (or only) eye
  std::filesystem::path right_frames_dir;  // transformations only, else empty
  std::filesystem::path crops_dir;         // the class directory of the crops
  std::string crop_prefix;         // this sequence's crop names start with it; "" = owns dir
  std::string frame_extension;     // ".png" or ".jpg"
  std::filesystem::path manifest;  // DIR/sequences/<id>.jsonl (exists ⇔ complete)
  std::filesystem::path manifest_partial;  // DIR/sequences/<id>.jsonl.partial while writing

  std::string frame_name(int index) const;  // "00042.png"
  std::string crop_name(int index) const;   // "00042.png" or "mug1_00042.png"
};

SequencePaths sequence_paths(const std::filesystem::path& root, const SequenceKey& key);

struct ShardSpec {
  ShardSpec() = default;
  ShardSpec(int i, int n) : index(i), count(n) {}
  int index = 0;  // I, 0-based
  int count = 1;  // N ≥ 1
  // Where I and N came from when a scheduler gave them ("Slurm array job 81 task 3 of 0-3");
  // empty when they were given as I/N.
  std::string origin;
  // Parses "I/N", or "auto" / "auto/N" for the task's scheduler index (scheduler_shard.hpp);
  // anything else (non-digits, N = 0, I ≥ N) is a usage error on field "shard".
  static ShardSpec parse(std::string_view text);
  bool owns(std::size_t position) const {
    return position % std::size_t(count) == std::size_t(index);
  }
};

// Positions 0..n-1 owned by the shard, ascending.
std::vector<std::size_t> shard_positions(std::size_t n, const ShardSpec& shard);

// One line of an iCubWorld Transformations img_info.txt:
//   name img_t bb_t cx cy blobPixels tlx tly w h
// times in seconds with 6 decimals, the rest integer pixels (box rounded to the nearest pixel).
// A frame without a box writes "-1" for cx cy tlx tly w h and 0 for blobPixels.
struct ImgInfoLine {
  std::string name;
  double image_time = 0.0;
  double box_time = 0.0;
  std::optional<perception::ImageBox> box;
  int blob_pixels = 0;
};
std::string format_img_info_line(const ImgInfoLine& line);  // without the newline
ImgInfoLine parse_img_info_line(std::string_view text);     // icub::Error if malformed

}  // namespace icub::datasets
