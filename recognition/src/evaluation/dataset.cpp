#include "recognition/dataset.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "common/error.hpp"
#include "common/parallel_for.hpp"
#include "recognition/image.hpp"

namespace icub::recognition {
namespace fs = std::filesystem;

namespace {

bool is_image_file(const fs::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension == ".png" || extension == ".jpg" || extension == ".jpeg" ||
         extension == ".ppm" || extension == ".pgm";
}

}  // namespace

std::vector<int> ImageFolder::labels() const {
  std::vector<int> result;
  result.reserve(items.size());
  for (const auto& item : items) result.push_back(item.label);
  return result;
}

ImageFolder scan_image_folder(const std::string& root) {
  std::error_code error;
  if (!fs::is_directory(root, error))
    throw Error("dataset folder does not exist or is not a directory").file(root);
  ImageFolder folder;
  folder.root = root;
  std::vector<fs::path> class_dirs;
  for (const auto& entry : fs::directory_iterator(root))
    if (entry.is_directory()) class_dirs.push_back(entry.path());
  std::sort(class_dirs.begin(), class_dirs.end());
  if (class_dirs.empty())
    throw Error("dataset has no class folders (expected <root>/<class>/*.png|jpg...)").file(root);
  for (const auto& dir : class_dirs) {
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(dir))
      if (entry.is_regular_file() && is_image_file(entry.path())) files.push_back(entry.path());
    if (files.empty())
      throw Error("class folder has no images (png, jpg, jpeg, ppm, pgm)").file(dir.string());
    std::sort(files.begin(), files.end());
    const int label = static_cast<int>(folder.class_names.size());
    folder.class_names.push_back(dir.filename().string());
    for (const auto& file : files) folder.items.push_back({file.string(), label});
  }
  return folder;
}

std::vector<cv::Mat> load_images(const ImageFolder& folder, int threads) {
  std::vector<cv::Mat> images(folder.items.size());
  parallel_for(images.size(), threads, [&](std::size_t i) {
    const std::string& path = folder.items[i].path;
    // A file whose size cannot be read (another format, a damaged header) is not decoded, and a
    // header OpenCV refuses by throwing leaves no image: both are listed as unreadable below.
    if (!declared_image_size(path)) return;
    check_declared_image_size(path);
    try {
      images[i] = cv::imread(path, cv::IMREAD_COLOR);
    } catch (const cv::Exception&) {
    }
  });
  std::vector<std::string> bad;
  for (std::size_t i = 0; i < images.size(); ++i)
    if (images[i].empty()) bad.push_back(folder.items[i].path);
  if (!bad.empty()) {
    std::string list;
    for (const auto& path : bad) list += (list.empty() ? "" : ", ") + path;
    throw Error(std::to_string(bad.size()) + " unreadable or empty image(s): " + list)
        .file(bad.front());
  }
  return images;
}

}  // namespace icub::recognition
