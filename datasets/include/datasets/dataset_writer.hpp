// Writing a synthetic iCubWorld dataset sequence by sequence: the JSON-lines manifest,
// the per-sequence writer with its completion marker, and resume.
//
// Manifest lines (a stable format: docs/datasets.md lists the fields), one JSON object per frame:
//   {"image": path, "crop": path|null, "t": s, "mode": "human|robot", "split": ..., "set": ...,
//    "category": ..., "instance": ..., "day": n, "box_detected": [x,y,w,h]|null,
//    "box_true": [x,y,w,h]|null, "iou": x, "visible_fraction": x, "joints": {name: rad},
//    "camera_pose": [x,y,z,qw,qx,qy,qz], "seed": n, "object_centre_px": [x,y]|null,
//    transformations only: "right_image": path|null, "not_written": reason|null;
//    with --masks / --depth: "mask": path|null, "depth": path|null, "K": [9], "object_pose": [7]}
// ("image" is null for a transformations frame the left eye did not write.)
// ("object_centre_px", the projection of the object's centre, serves the robot-mode quality
// check; lines without it parse as null.) Paths are relative to the dataset
// root; "iou" is 0 when either box is missing; camera_pose is the world-from-camera pose (position
// in m, unit quaternion), camera axes as OpenCV's.
//
// Completion and resume. A sequence appends its manifest lines to
// DIR/sequences/<id>.jsonl.partial (one write per line, so a killed run loses at most the line
// being written) while its images are written atomically (rename, no per-file fsync) into the
// directories it owns (dataset_layout.hpp). commit() writes img_info.txt, syncs the file system
// (syncfs: every image of the sequence is on disk), appends the file list and renames the
// manifest to DIR/sequences/<id>.jsonl (the sequence record, sequence_record.hpp): that rename is
// the completion marker. So on `--resume`:
//   complete (the .jsonl exists) → skip, unless sequence_damage() finds it damaged;
//   damaged, partial or absent   → SequenceWriter clears whatever the sequence owns and redoes it.
// A sequence is never half-visible in the final manifest: assemble_manifest() concatenates the
// complete sequence manifests in the canonical order (atomically), whatever the shards or the
// order in which jobs finished.
//
//   SequenceWriter writer(root, key);            // clears leftovers of a killed run
//   for (frame...) writer.write_frame(frame);    // images + manifest line + img_info entry
//   writer.commit();
//   assemble_manifest(root, keys, root / "manifest.jsonl");
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/atomic_file.hpp"
#include "datasets/dataset_layout.hpp"
#include "datasets/sequence_record.hpp"
#include "perception/image_box.hpp"

namespace icub::datasets {

struct ManifestRecord {
  std::string image;  // relative to the dataset root
  std::string crop;   // relative; "" → null (no crop written)
  double t = 0.0;     // s since the start of the sequence
  sim::ExplorationMode mode = sim::ExplorationMode::human;
  std::string split, set, category, instance;
  int day = 1;
  std::optional<perception::ImageBox> box_detected;
  std::optional<perception::ImageBox> box_true;
  double iou = 0.0;
  double visible_fraction = 0.0;
  std::map<std::string, double> joints;  // name → rad (sorted, so lines are deterministic)
  std::array<double, 7> camera_pose{0, 0, 0, 1, 0, 0, 0};  // x y z qw qx qy qz
  std::uint64_t seed = 0;
  std::optional<cv::Point2d> object_centre_px;  // projection of the object's centre, if known
  // Transformations: the right eye's frame ("" if not written), and why a frame is missing from
  // the released tree ("" if both eyes wrote it): "no blob", "dropped by the left eye", ...
  std::string right_image{}, not_written{};
  // With generate --masks / --depth: the left eye's object mask and depth image (paths, "" →
  // null), the intrinsics K (row-major 3×3, pixels) and the object's world pose
  // [x y z qw qx qy qz] (absent from lines written without them).
  std::string mask{}, depth{};
  std::optional<std::array<double, 9>> K{};
  std::optional<std::array<double, 7>> object_pose{};

  bool operator==(const ManifestRecord&) const = default;
};

std::string manifest_line(const ManifestRecord& record);  // one JSON object, no newline
// Parses one line; icub::Error naming the missing/bad field on malformed input.
ManifestRecord parse_manifest_line(std::string_view line);

// Appends lines to a file, each written (to the OS) as soon as it is given.
class ManifestWriter {
 public:
  explicit ManifestWriter(const std::filesystem::path& path);  // truncates
  ~ManifestWriter();
  ManifestWriter(const ManifestWriter&) = delete;
  ManifestWriter& operator=(const ManifestWriter&) = delete;

  void append(const ManifestRecord& record);
  // A line that is not a record (a sequence record's file list, sequence_record.hpp): not
  // counted in lines(), nothing may follow it.
  void append_last_line(std::string_view line);
  void close();  // fsync + close; errors name the path
  std::size_t lines() const { return lines_; }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  std::size_t lines_ = 0;
};

// Reads a manifest file or a sequence record (for tests, summaries); a record's file list line
// is skipped.
std::vector<ManifestRecord> read_manifest(const std::filesystem::path& path);

enum class SequenceState { absent, partial, complete };
SequenceState sequence_state(const std::filesystem::path& root, const SequenceKey& key);

struct FrameOutput {
  int index = 0;
  cv::Mat frame;                   // left (or only) eye, 8-bit BGR
  cv::Mat right_frame;             // transformations: the right eye; else empty
  cv::Mat crop;                    // empty → no crop written, "crop": null
  ManifestRecord record;           // the writer fills in image, crop, iou and the key's fields
  int blob_pixels = 0;             // for img_info.txt (-1: robot mode, no blob)
  std::optional<double> box_time;  // for img_info.txt; none → record.t
  // img_info.txt's box when it is not the detected one (robot mode: the square crop window
  // around the hand, as the real module writes).
  std::optional<perception::ImageBox> img_info_box{};
  // --masks: the object's pixels (CV_8U, 255 = object); --depth: metres along the optical axis
  // (CV_32F), written as 16-bit PNG in millimetres (0: nothing within 65.5 m).
  cv::Mat mask{}, depth{};
  // The released tree (transformations): each eye's image time stamp (epoch seconds), whether
  // the eye writes the frame (none → record.not_written says why), the tracker's centroid and
  // the right eye's box.
  double image_time = 0.0, right_image_time = 0.0;
  bool write_left = true, write_right = true;
  std::optional<cv::Point2d> centroid{}, right_centroid{};
  std::optional<perception::ImageBox> right_box{};
};

class SequenceWriter {
 public:
  // Removes everything the sequence owns (a partial run's files, a stale completed manifest),
  // creates its directories and opens DIR/sequences/<id>.jsonl.partial. `images.sync` is
  // ignored: images are renamed into place without fsync, commit() syncs them all at once.
  SequenceWriter(std::filesystem::path root, SequenceKey key, ImageWriteOptions images = {});

  void write_frame(FrameOutput frame);
  // Writes img_info.txt (left/right), removes an owned crop directory left empty, ends the
  // record with its file list (sequence_record.hpp), closes it and renames it into place.
  void commit();

  const SequencePaths& paths() const { return paths_; }
  std::size_t frames() const { return manifest_.lines(); }

 private:
  std::filesystem::path root_;
  SequenceKey key_;
  ImageWriteOptions images_;
  SequencePaths paths_;
  ManifestWriter manifest_;
  std::vector<std::string> img_info_, right_img_info_, img_info_lr_;
  std::vector<RecordedFile> files_;  // every file written so far, with size and checksum
  bool committed_ = false;

  // Encodes, checksums the encoded bytes and writes them atomically.
  void write_image(const std::filesystem::path& path, const cv::Mat& image);
  void write_text(const std::filesystem::path& path, const std::string& text);
  // The transformations frame into the released tree: eyes, cropped, detection release.
  void write_released_frame(FrameOutput& frame, const std::string& name);
};

// Removes the files a sequence owns (its frame directories, its crops, its manifests).
void clear_sequence(const std::filesystem::path& root, const SequenceKey& key);

struct AssembledManifest {
  std::size_t sequences = 0;         // complete sequences included
  std::vector<std::string> missing;  // ids of sequences not complete
  std::size_t lines = 0;
};

// Concatenates the manifest lines of the complete sequences among `keys`, in that order, into
// `output` (atomically, without the records' file lists). Each record is checked first
// (read_sequence_record): a bad one is an icub::Error naming its file and line, and `output`
// keeps its old content. Memory holds one sequence at a time.
AssembledManifest assemble_manifest(const std::filesystem::path& root,
                                    const std::vector<SequenceKey>& keys,
                                    const std::filesystem::path& output);

}  // namespace icub::datasets
