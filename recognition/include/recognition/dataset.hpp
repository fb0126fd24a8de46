// Image-folder datasets: `<root>/<class>/*.{png,jpg,jpeg,ppm,pgm}` (the iCubWorld / ImageNet
// folder layout).
//
// Classes are the sub-directories of root, sorted by name (byte order); images within a class are
// sorted by file name, so the order (and every result computed from it) is deterministic.
// Extensions are matched case-insensitively; other files are ignored. Errors (icub::Error naming
// the path): root missing or not a directory, no class folder, a class folder without images,
// and — when images are loaded — every unreadable or empty image, all listed in one error rather
// than silently skipped.
//
// Groups (related images, kept in one fold by MLCW's cross-fitting: grouped_folds in pooling.hpp):
// by default an image's group is its file name without the trailing frame number and separator —
// `Golden-Delicious_014.jpg` → `Golden-Delicious` (an instance), `mug1_00042.png` → `mug1`, and a
// folder of `00042.png` frames is one group (one sequence). `group_each_image` makes every image
// its own group; `read_group_file` takes them from a file of `<path below root> <group>` lines.
//
//   ImageFolder train = scan_image_folder("grocery-10/train");
//   std::vector<cv::Mat> images = load_images(train);   // BGR, in train.items order
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace icub::recognition {

struct ImageItem {
  std::string path;
  int label = 0;      // index into ImageFolder::class_names
  std::string group;  // related images share it (within a class)
};

struct ImageFolder {
  std::string root;
  std::vector<std::string> class_names;
  std::vector<ImageItem> items;  // grouped by class, sorted
  std::vector<int> labels() const;
  // One id per item, the same for items of one class and group (0, 1, ... by first appearance).
  std::vector<int> groups() const;
};

ImageFolder scan_image_folder(const std::string& root);

// The group the layout gives a file name (see the top of the file).
std::string group_from_file_name(const std::string& file_name);
void group_each_image(ImageFolder& folder);
// Lines `<path relative to folder.root> <group>` (whitespace between, `#` comments, blank lines
// skipped). Every image of the folder must be listed once; errors name the file and the line.
void read_group_file(ImageFolder& folder, const std::string& path);

// Reads every image (in parallel on `threads` threads, ≤ 0: all cores). Throws one icub::Error
// listing every path that could not be read.
std::vector<cv::Mat> load_images(const ImageFolder& folder, int threads = 0);

}  // namespace icub::recognition
