#include "datasets/dataset_writer.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>

#include "common/error.hpp"
#include "common/fnv1a.hpp"
#include "common/json_errors.hpp"
#include "common/json_integer.hpp"
#include "datasets/sequence_record.hpp"
#include "perception/image_crop.hpp"
#include "voc_annotation.hpp"

namespace icub::datasets {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json box_json(const std::optional<perception::ImageBox>& box) {
  if (!box) return nullptr;
  return json::array({box->x, box->y, box->width, box->height});
}

const json& member(const json& object, const char* key) {
  const auto it = object.find(key);
  if (it == object.end()) throw Error("missing field").field(std::string("manifest.") + key);
  return *it;
}

template <typename T>
T value(const json& object, const char* key) {
  const json& j = member(object, key);
  try {
    if constexpr (std::is_integral_v<T>)
      return json_integer<T>(j);
    else
      return j.get<T>();
  } catch (const Error& e) {
    throw Error("bad value: " + e.message()).field(std::string("manifest.") + key);
  } catch (const json::exception& e) {
    throw Error("bad value: " + describe_json_error(e)).field(std::string("manifest.") + key);
  }
}

std::optional<perception::ImageBox> parse_box(const json& object, const char* key) {
  const json& j = member(object, key);
  if (j.is_null()) return std::nullopt;
  if (!j.is_array() || j.size() != 4 ||
      !std::all_of(j.begin(), j.end(), [](const json& v) { return v.is_number(); }))
    throw Error("expected [x, y, w, h] or null").field(std::string("manifest.") + key);
  return perception::ImageBox{j[0].get<double>(), j[1].get<double>(), j[2].get<double>(),
                              j[3].get<double>()};
}

std::string relative_to_root(const fs::path& path, const fs::path& root) {
  return path.lexically_relative(root).generic_string();
}

void write_all(int fd, std::string_view text, const fs::path& path) {
  std::size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0)
      throw Error(std::string("cannot write: ") + std::strerror(n < 0 ? errno : EIO))
          .file(path.string());
    written += std::size_t(n);
  }
}

void make_directories(const fs::path& directory) {
  std::error_code error;
  fs::create_directories(directory, error);
  if (error)
    throw Error("cannot create the directory: " + error.message()).file(directory.string());
}

void remove_tree(const fs::path& path) {
  std::error_code error;
  fs::remove_all(path, error);
  if (error) throw Error("cannot remove: " + error.message()).file(path.string());
}

}  // namespace

std::string manifest_line(const ManifestRecord& r) {
  json j = json::object();
  j["image"] = r.image.empty() ? json(nullptr) : json(r.image);
  j["crop"] = r.crop.empty() ? json(nullptr) : json(r.crop);
  // --masks / --depth: the extra images, K and the object's pose (absent otherwise).
  if (r.K || r.object_pose || !r.mask.empty() || !r.depth.empty()) {
    j["mask"] = r.mask.empty() ? json(nullptr) : json(r.mask);
    j["depth"] = r.depth.empty() ? json(nullptr) : json(r.depth);
    if (r.K) j["K"] = *r.K;
    if (r.object_pose) j["object_pose"] = *r.object_pose;
  }
  // The released tree's two eyes, and why a frame is not in it (transformations only).
  if (!r.right_image.empty() || !r.not_written.empty()) {
    j["right_image"] = r.right_image.empty() ? json(nullptr) : json(r.right_image);
    j["not_written"] = r.not_written.empty() ? json(nullptr) : json(r.not_written);
  }
  j["t"] = r.t;
  j["mode"] = to_string(r.mode);
  j["split"] = r.split;
  j["set"] = r.set;
  j["category"] = r.category;
  j["instance"] = r.instance;
  j["day"] = r.day;
  j["box_detected"] = box_json(r.box_detected);
  j["box_true"] = box_json(r.box_true);
  j["iou"] = r.iou;
  j["visible_fraction"] = r.visible_fraction;
  j["joints"] = r.joints;
  j["camera_pose"] = r.camera_pose;
  j["seed"] = r.seed;
  j["object_centre_px"] = r.object_centre_px
                              ? json::array({r.object_centre_px->x, r.object_centre_px->y})
                              : json(nullptr);
  return j.dump();
}

ManifestRecord parse_manifest_line(std::string_view line) {
  json j;
  try {
    j = json::parse(line);
  } catch (const json::exception& e) {
    throw Error("not JSON: " + describe_json_error(e)).field("manifest");
  }
  if (!j.is_object()) throw Error("a manifest line must be a JSON object").field("manifest");
  ManifestRecord r;
  r.image = member(j, "image").is_null() ? std::string() : value<std::string>(j, "image");
  const json& crop = member(j, "crop");
  r.crop = crop.is_null() ? std::string() : value<std::string>(j, "crop");
  if (const auto it = j.find("K"); it != j.end() && !it->is_null())
    r.K = value<std::array<double, 9>>(j, "K");
  if (const auto it = j.find("object_pose"); it != j.end() && !it->is_null())
    r.object_pose = value<std::array<double, 7>>(j, "object_pose");
  for (const auto& [key, field] :
       {std::pair{"right_image", &r.right_image}, std::pair{"not_written", &r.not_written},
        std::pair{"mask", &r.mask}, std::pair{"depth", &r.depth}})
    if (const auto it = j.find(key); it != j.end() && !it->is_null())
      *field = value<std::string>(j, key);
  r.t = value<double>(j, "t");
  try {
    r.mode = sim::parse_exploration_mode(value<std::string>(j, "mode"), "manifest.mode");
  } catch (Error& e) {
    throw e.kind(Error::Kind::failure);  // a bad file, not a bad request
  }
  r.split = value<std::string>(j, "split");
  r.set = value<std::string>(j, "set");
  r.category = value<std::string>(j, "category");
  r.instance = value<std::string>(j, "instance");
  r.day = value<int>(j, "day");
  r.box_detected = parse_box(j, "box_detected");
  r.box_true = parse_box(j, "box_true");
  r.iou = value<double>(j, "iou");
  r.visible_fraction = value<double>(j, "visible_fraction");
  r.joints = value<std::map<std::string, double>>(j, "joints");
  r.camera_pose = value<std::array<double, 7>>(j, "camera_pose");
  r.seed = value<std::uint64_t>(j, "seed");
  if (const auto it = j.find("object_centre_px"); it != j.end() && !it->is_null()) {
    const auto xy = value<std::array<double, 2>>(j, "object_centre_px");
    r.object_centre_px = cv::Point2d(xy[0], xy[1]);
  }
  return r;
}

ManifestWriter::ManifestWriter(const fs::path& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw Error(std::string("cannot open for writing: ") + std::strerror(errno))
        .file(path.string());
}

ManifestWriter::~ManifestWriter() {
  if (fd_ >= 0) ::close(fd_);
}

void ManifestWriter::append(const ManifestRecord& record) {
  if (fd_ < 0) throw Error("append after close").file(path_.string());
  write_all(fd_, manifest_line(record) + "\n", path_);
  ++lines_;
}

void ManifestWriter::append_last_line(std::string_view line) {
  if (fd_ < 0) throw Error("append after close").file(path_.string());
  write_all(fd_, std::string(line) + "\n", path_);
}

void ManifestWriter::close() {
  if (fd_ < 0) return;
  const int fd = fd_;
  fd_ = -1;
  const bool synced = ::fsync(fd) == 0;
  const int sync_error = errno;
  if (::close(fd) != 0 || !synced)
    throw Error(std::string("cannot flush to disk: ") + std::strerror(synced ? errno : sync_error))
        .file(path_.string());
}

std::vector<ManifestRecord> read_manifest(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw Error("cannot open the manifest").file(path.string());
  std::vector<ManifestRecord> records;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || is_sequence_files_line(line)) continue;
    try {
      records.push_back(parse_manifest_line(line));
    } catch (Error& e) {
      e.file(path.string()).line(number);
      throw;
    }
  }
  return records;
}

SequenceState sequence_state(const fs::path& root, const SequenceKey& key) {
  const SequencePaths paths = sequence_paths(root, key);
  if (fs::exists(paths.manifest)) return SequenceState::complete;
  if (fs::exists(paths.manifest_partial) || fs::exists(paths.frames_dir))
    return SequenceState::partial;
  return SequenceState::absent;
}

void clear_sequence(const fs::path& root, const SequenceKey& key) {
  const SequencePaths paths = sequence_paths(root, key);
  remove_tree(paths.frames_dir);
  if (!paths.right_frames_dir.empty()) remove_tree(paths.right_frames_dir);
  if (paths.released_tree()) {
    remove_tree(paths.day_dir / "img_info_LR.txt");
    for (const fs::path* dir : {&paths.cropped_dir, &paths.right_cropped_dir,
                                &paths.annotations_dir, &paths.detection_images_dir})
      remove_tree(*dir);
  }
  if (paths.crop_prefix.empty()) {
    remove_tree(paths.crops_dir);
  } else if (fs::is_directory(paths.crops_dir)) {
    // This sequence's crops and the temporaries of their atomic writes ("." + name + ".tmp-…").
    std::vector<fs::path> owned;
    for (const auto& entry : fs::directory_iterator(paths.crops_dir)) {
      const std::string name = entry.path().filename().string();
      if (name.starts_with(paths.crop_prefix) || name.starts_with("." + paths.crop_prefix))
        owned.push_back(entry.path());
    }
    for (const auto& path : owned) remove_tree(path);
  }
  remove_tree(paths.masks_dir);
  remove_tree(paths.depth_dir);
  remove_tree(paths.manifest);
  remove_tree(paths.manifest_partial);
}

namespace {
SequencePaths prepared_paths(const fs::path& root, const SequenceKey& key) {
  clear_sequence(root, key);
  SequencePaths paths = sequence_paths(root, key);
  make_directories(paths.frames_dir);
  if (!paths.right_frames_dir.empty()) make_directories(paths.right_frames_dir);
  if (paths.released_tree())
    for (const fs::path* dir : {&paths.cropped_dir, &paths.right_cropped_dir,
                                &paths.annotations_dir, &paths.detection_images_dir})
      make_directories(*dir);
  make_directories(paths.crops_dir);
  make_directories(paths.manifest.parent_path());
  return paths;
}
}  // namespace

SequenceWriter::SequenceWriter(fs::path root, SequenceKey key, ImageWriteOptions images)
    : root_(std::move(root)),
      key_(std::move(key)),
      images_(images),
      paths_(prepared_paths(root_, key_)),
      manifest_(paths_.manifest_partial) {
  images_.check();
  images_.sync = FileSync::none;
}

void SequenceWriter::write_frame(FrameOutput frame) {
  if (committed_) throw Error("write after commit").file(paths_.manifest.string());
  const std::string name = paths_.frame_name(frame.index);
  ManifestRecord& record = frame.record;
  if (paths_.released_tree()) {
    write_released_frame(frame, name);
  } else {
    const fs::path image = paths_.frames_dir / name;
    write_image(image, frame.frame);
    if (!frame.right_frame.empty()) {
      if (paths_.right_frames_dir.empty())
        throw Error("this preset has no right-eye frames").field("FrameOutput.right_frame");
      write_image(paths_.right_frames_dir / name, frame.right_frame);
    }
    record.image = relative_to_root(image, root_);
    const auto box = record.box_detected ? frame.img_info_box.value_or(*record.box_detected)
                                         : std::optional<perception::ImageBox>();
    img_info_.push_back(format_img_info_line(
        {name, record.t, frame.box_time.value_or(record.t), box, box ? frame.blob_pixels : 0}));
  }
  record.crop.clear();
  const std::string stem = name.substr(0, name.size() - paths_.frame_extension.size());
  if (!frame.mask.empty()) {
    const fs::path mask = paths_.masks_dir / (stem + ".png");
    make_directories(paths_.masks_dir);
    write_image(mask, frame.mask);
    record.mask = relative_to_root(mask, root_);
  }
  if (!frame.depth.empty()) {
    cv::Mat millimetres;
    frame.depth.convertTo(millimetres, CV_16U, 1000.0);  // saturates beyond 65.535 m
    const fs::path depth = paths_.depth_dir / (stem + ".png");
    make_directories(paths_.depth_dir);
    write_image(depth, millimetres);
    record.depth = relative_to_root(depth, root_);
  }
  if (!frame.crop.empty()) {
    const fs::path crop = paths_.crops_dir / paths_.crop_name(frame.index);
    write_image(crop, frame.crop);
    record.crop = relative_to_root(crop, root_);
  }
  record.mode = key_.mode;
  record.split = key_.split;
  record.set = key_.set;
  record.category = key_.category;
  record.instance = key_.instance;
  record.day = key_.day;
  record.iou =
      record.box_detected && record.box_true ? iou(*record.box_detected, *record.box_true) : 0.0;
  manifest_.append(record);
}

void SequenceWriter::write_released_frame(FrameOutput& frame, const std::string& name) {
  ManifestRecord& record = frame.record;
  const std::optional<perception::ImageBox>& box = record.box_detected;
  // The real acquisition wrote a frame only when the tracker had a blob.
  if (!box) {
    frame.write_left = frame.write_right = false;
    record.not_written = "no blob";
  }
  if (frame.write_right && frame.right_frame.empty())
    throw Error("the released tree needs the right eye").field("FrameOutput.right_frame");
  const ImgInfoLine left{name, frame.image_time,  frame.box_time.value_or(frame.image_time),
                         box,  frame.blob_pixels, frame.centroid};
  const ImgInfoLine right{name,
                          frame.right_image_time,
                          left.box_time,
                          frame.right_box ? frame.right_box : box,
                          frame.blob_pixels,
                          frame.right_centroid ? frame.right_centroid
                          : frame.right_box    ? std::nullopt  // its box's centre
                                               : frame.centroid};
  const int cropped_side = std::min({256, frame.frame.cols, frame.frame.rows});
  if (frame.write_left) {
    const fs::path image = paths_.frames_dir / name;
    write_image(image, frame.frame);
    record.image = relative_to_root(image, root_);
    // The detection release's Images/ tree shares the left frames' bytes.
    const fs::path link = paths_.detection_images_dir / name;
    const fs::path temporary = paths_.detection_images_dir / ("." + name + ".tmp-link");
    std::error_code error;
    fs::remove(temporary, error);
    fs::create_hard_link(image, temporary, error);
    if (!error) fs::rename(temporary, link, error);
    if (error) throw Error("cannot link the frame: " + error.message()).file(link.string());
    const RecordedFile written = files_.back();
    files_.push_back({relative_to_root(link, root_), written.bytes, written.fnv1a64});
    const std::string stem = name.substr(0, name.size() - paths_.frame_extension.size());
    VocAnnotation annotation;
    annotation.folder = relative_to_root(paths_.annotations_dir, root_ / "Annotations");
    annotation.filename = stem;
    annotation.size = frame.frame.size();
    annotation.image_time = left.image_time;
    annotation.box_time = left.box_time;
    annotation.day = "day" + std::to_string(key_.day);
    annotation.object = key_.instance;
    annotation.category = key_.category;
    annotation.set = key_.set;
    annotation.box = *box;
    annotation.centroid = frame.centroid.value_or(box->centre());
    annotation.blob_pixels = frame.blob_pixels;
    write_text(paths_.annotations_dir / (stem + ".xml"), voc_annotation_xml(annotation));
    write_image(paths_.cropped_dir / name,
                perception::crop_square(frame.frame, *box, cropped_side).image);
    img_info_.push_back(format_img_info_line(left));
  } else if (record.not_written.empty()) {
    record.not_written = "dropped by the left eye";
  }
  if (frame.write_right) {
    const fs::path image = paths_.right_frames_dir / name;
    write_image(image, frame.right_frame);
    record.right_image = relative_to_root(image, root_);
    write_image(paths_.right_cropped_dir / name,
                perception::crop_square(frame.right_frame, *right.box, cropped_side).image);
    right_img_info_.push_back(format_img_info_line(right));
  } else if (record.not_written.empty()) {
    record.not_written = "dropped by the right eye";
  }
  if (frame.write_left && frame.write_right)
    img_info_lr_.push_back(format_img_info_lr_line(right, left));
}

void SequenceWriter::write_text(const fs::path& path, const std::string& text) {
  write_file_atomically(path, text);
  files_.push_back({relative_to_root(path, root_), text.size(), fnv1a64(text)});
}

void SequenceWriter::write_image(const fs::path& path, const cv::Mat& image) {
  std::vector<unsigned char> bytes;
  try {
    bytes = encode_image(image, image_format_for(path), images_);
  } catch (Error& e) {
    e.file(path.string());
    throw;
  }
  write_file_atomically(path, bytes, images_.sync);
  files_.push_back({relative_to_root(path, root_), bytes.size(), fnv1a64(bytes)});
}

void SequenceWriter::commit() {
  if (committed_) return;
  const auto lines = [](const std::vector<std::string>& list) {
    std::string text;
    for (const std::string& line : list) text += line + "\n";
    return text;
  };
  write_text(paths_.frames_dir / "img_info.txt", lines(img_info_));
  if (paths_.released_tree()) {
    write_text(paths_.right_frames_dir / "img_info.txt", lines(right_img_info_));
    write_text(paths_.day_dir / "img_info_LR.txt", lines(img_info_lr_));
  }
  // Every image of the sequence reaches the disk before the completion marker does.
  const int directory = ::open(paths_.frames_dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (directory < 0 || ::syncfs(directory) != 0) {
    const int error_number = errno;
    if (directory >= 0) ::close(directory);
    throw Error(std::string("cannot sync the sequence to disk: ") + std::strerror(error_number))
        .file(paths_.frames_dir.string());
  }
  ::close(directory);
  manifest_.append_last_line(sequence_files_line(files_, manifest_.lines()));
  manifest_.close();
  std::error_code error;
  // A crop directory the sequence owns stays only if it holds crops (a human-mode sequence whose
  // detector never fired has none), so every class folder of a crop root has images.
  if (paths_.crop_prefix.empty() && fs::is_empty(paths_.crops_dir, error))
    fs::remove(paths_.crops_dir, error);
  fs::rename(paths_.manifest_partial, paths_.manifest, error);
  if (error)
    throw Error("cannot mark the sequence complete: " + error.message())
        .file(paths_.manifest.string());
  committed_ = true;
}

AssembledManifest assemble_manifest(const fs::path& root, const std::vector<SequenceKey>& keys,
                                    const fs::path& output) {
  AssembledManifest result;
  // Every record is read and checked before it goes into the temporary; the temporary replaces
  // `output` only once all of them passed, so a bad record never replaces a good manifest.
  AtomicFileWriter out(output);
  for (const SequenceKey& key : keys) {
    const SequencePaths paths = sequence_paths(root, key);
    if (!fs::exists(paths.manifest)) {
      result.missing.push_back(key.id());
      continue;
    }
    const SequenceRecord record = read_sequence_record(paths.manifest);
    ++result.sequences;
    std::string text;
    for (const std::string& line : record.manifest_lines) text += line + "\n";
    out.write(text);
    result.lines += record.manifest_lines.size();
  }
  out.commit();
  return result;
}

}  // namespace icub::datasets
