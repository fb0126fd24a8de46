#include "recognition/dataset.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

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

std::vector<int> ImageFolder::groups() const {
  std::map<std::pair<int, std::string>, int> id;
  std::vector<int> result;
  result.reserve(items.size());
  for (const auto& item : items)
    result.push_back(
        id.try_emplace({item.label, item.group}, static_cast<int>(id.size())).first->second);
  return result;
}

std::string group_from_file_name(const std::string& file_name) {
  std::string stem = fs::path(file_name).stem().string();
  while (!stem.empty() && std::isdigit(static_cast<unsigned char>(stem.back()))) stem.pop_back();
  while (!stem.empty() &&
         (stem.back() == '_' || stem.back() == '-' || stem.back() == '.' || stem.back() == ' '))
    stem.pop_back();
  return stem;
}

void group_each_image(ImageFolder& folder) {
  for (auto& item : folder.items) item.group = fs::path(item.path).filename().string();
}

void read_group_file(ImageFolder& folder, const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error("cannot read the group file").file(path);
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < folder.items.size(); ++i)
    index[fs::path(folder.items[i].path).lexically_relative(folder.root).generic_string()] = i;
  std::vector<bool> seen(folder.items.size(), false);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const auto where = [&] { return path + ":" + std::to_string(number); };
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream fields(line);
    std::string image, group, extra;
    if (!(fields >> image)) continue;
    if (!(fields >> group) || (fields >> extra))
      throw Error("a line must be '<image path below the folder> <group>'")
          .file(where())
          .field("group");
    const auto found = index.find(fs::path(image).lexically_normal().generic_string());
    if (found == index.end())
      throw Error("'" + image + "' is not an image of " + folder.root).file(where()).field("image");
    if (seen[found->second]) throw Error("'" + image + "' is listed twice").file(where());
    seen[found->second] = true;
    folder.items[found->second].group = group;
  }
  if (in.bad()) throw Error("cannot read the group file").file(path);
  std::size_t missing = 0;
  std::string first;
  for (std::size_t i = 0; i < seen.size(); ++i)
    if (!seen[i] && missing++ == 0) first = folder.items[i].path;
  if (missing > 0)
    throw Error(std::to_string(missing) + " images of the folder have no group, e.g. " + first)
        .file(path);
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
    for (const auto& file : files)
      folder.items.push_back(
          {file.string(), label, group_from_file_name(file.filename().string())});
  }
  return folder;
}

std::vector<cv::Mat> load_images(const ImageFolder& folder, int threads) {
  std::vector<cv::Mat> images(folder.items.size());
  std::vector<std::string> problems(folder.items.size());
  parallel_for(images.size(), threads, [&](std::size_t i) {
    try {
      images[i] = read_image(folder.items[i].path);
    } catch (const Error& e) {
      problems[i] = e.message();
    }
  });
  std::vector<std::size_t> bad;
  for (std::size_t i = 0; i < problems.size(); ++i)
    if (!problems[i].empty()) bad.push_back(i);
  if (bad.size() == 1) throw Error(problems[bad[0]]).file(folder.items[bad[0]].path);
  if (!bad.empty()) {
    constexpr std::size_t kListed = 5;  // one line, however many are bad
    std::string list;
    for (std::size_t k = 0; k < std::min(bad.size(), kListed); ++k)
      list += (k > 0 ? "; " : "") + folder.items[bad[k]].path + ": " + problems[bad[k]];
    if (bad.size() > kListed) list += "; and " + std::to_string(bad.size() - kListed) + " more";
    throw Error(std::to_string(bad.size()) + " unreadable images: " + list);
  }
  return images;
}

}  // namespace icub::recognition
