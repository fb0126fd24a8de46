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
//  transformations (sets: ROT2D, ROT3D, SCALE, TRANSL, MIX; each object's own pair of days),
//  the released tree (docs/datasets.md#the-released-icubworld-transformations-format):
//    frames  DIR/part<K>/<category>/<instance>/<set>/day<N>/{left,right}/<8 digits>.jpg
//            with img_info.txt in both eye folders and img_info_LR.txt in the day folder
//    cropped DIR/part<K>_cropped/<category>/<instance>/<set>/day<N>/{left,right}/<8 digits>.jpg
//    detection DIR/Annotations/<category>/<instance>/<set>/day<N>/left/<8 digits>.xml and
//            DIR/Images/<category>/<instance>/<set>/day<N>/left/<8 digits>.jpg (hard links)
//    crops   DIR/crops/<set>/day<N>/<category>/<instance>_NNNNN.png (the twin's own)
//  the other presets' frame directories hold an img_info.txt in the same format;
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

#include <array>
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
  // Transformations: the acquisition's running frame counter at this sequence's first frame
  // (the released tree names frames by it). Not part of the id.
  int first_frame_number = 0;

  // Unique name within a dataset, '/'-separated, e.g. "human/train/mug1" (hello-icubworld),
  // "demonstrator/mug/mug1", "ROT2D/day1/mug/mug1" (transformations). Throws icub::Error if a
  // component is empty or would escape its directory ('/', "..", leading '.').
  std::string id() const;
};

struct SequencePaths {
  std::filesystem::path frames_dir;        // left (or only) eye
  std::filesystem::path right_frames_dir;  // transformations only, else empty
  std::filesystem::path crops_dir;         // the class directory of the crops
  std::string crop_prefix;      // this sequence's crop names start with it; "" = owns dir
  std::string frame_extension;  // ".png" or ".jpg"
  int first_frame_number = 0;   // frame i is named first_frame_number + i ...
  int frame_digits = 5;         // ... with this many digits (8 in the released tree)
  // Transformations only (else empty): the released tree's other folders of the sequence.
  std::filesystem::path day_dir;                         // holds img_info_LR.txt
  std::filesystem::path cropped_dir, right_cropped_dir;  // part<K>_cropped/.../{left,right}
  std::filesystem::path annotations_dir;                 // Annotations/.../left
  std::filesystem::path detection_images_dir;            // Images/.../left
  bool released_tree() const { return !day_dir.empty(); }
  // The twin's extras, with generate --masks / --depth: DIR/masks/<id>/, DIR/depth/<id>/.
  std::filesystem::path masks_dir, depth_dir;
  std::filesystem::path manifest;          // DIR/sequences/<id>.jsonl (exists ⇔ complete)
  std::filesystem::path manifest_partial;  // DIR/sequences/<id>.jsonl.partial while writing

  std::string frame_name(int index) const;  // "00042.png", "00005523.jpg"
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

// The 20 iCubWorld Transformations categories in their release order (part1's five first), and
// the part (1..4) the released tree files a category under; 0 for any other name.
inline constexpr std::array<std::string_view, 20> kIcwtCategories{
    "book",          "cellphone",  "mouse",     "pencilcase", "ringbinder", "hairbrush", "hairclip",
    "perfume",       "sunglasses", "wallet",    "flower",     "glass",      "mug",       "remote",
    "soapdispenser", "bodylotion", "ovenglove", "sodabottle", "sprayer",    "squeezer"};
int icwt_part_of(std::string_view category);

// One line of an iCubWorld Transformations img_info.txt:
//   name img_t bb_t cx cy blobPixels tlx tly w h
// times in seconds with 6 decimals, the rest integer pixels (box rounded to the nearest pixel;
// cx cy the blob's centroid when given, else the box centre). A frame without a box writes "-1"
// for cx cy tlx tly w h and 0 for blobPixels (the released tree has no such lines).
struct ImgInfoLine {
  std::string name;
  double image_time = 0.0;
  double box_time = 0.0;
  std::optional<perception::ImageBox> box;
  int blob_pixels = 0;
  std::optional<cv::Point2d> centre{};
};
std::string format_img_info_line(const ImgInfoLine& line);  // without the newline
ImgInfoLine parse_img_info_line(std::string_view text);     // icub::Error if malformed
// One line of img_info_LR.txt, pairing a right and a left frame (both with a box):
//   imgR_name imgR_t bbR_t bbR_cx bbR_cy imgL_name imgL_t bbL_t bbL_cx bbL_cy bbL_pxN bbL_tlx
//   bbL_tly bbL_w bbL_h
std::string format_img_info_lr_line(const ImgInfoLine& right, const ImgInfoLine& left);

}  // namespace icub::datasets
