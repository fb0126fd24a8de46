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
//   ImageFolder train = scan_image_folder("grocery-10/train");
//   std::vector<cv::Mat> images = load_images(train);   // BGR, in train.items order
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace icub::recognition {

struct ImageItem {
  std::string path;
  int label = 0;  // index into ImageFolder::class_names
};

struct ImageFolder {
  std::string root;
  std::vector<std::string> class_names;
  std::vector<ImageItem> items;  // grouped by class, sorted
  std::vector<int> labels() const;
};

ImageFolder scan_image_folder(const std::string& root);

// Reads every image (in parallel on `threads` threads, ≤ 0: all cores). Throws one icub::Error
// listing every path that could not be read.
std::vector<cv::Mat> load_images(const ImageFolder& folder, int threads = 0);

}  // namespace icub::recognition
