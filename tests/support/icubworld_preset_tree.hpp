// Small trees in the twin's hello-icubworld and categorization layouts, written by the tests that
// check such trees: 64×48 PNG frames (generator.json's resolution), so crops of side 16 in human
// mode and 32 in robot mode in both presets.
//
// hello-icubworld: frames/{human,robot}/{train,test}/{bottle,pig}/0000{0,1,2}.png; frames 0 and 1
// with a box (human: 20×16 at (10, 8), 250 blob pixels; robot: the 32×32 square at (16, 8) with
// bbpxN -1), frame 2 the no-box line; crops/<same>/0000{0,1}.png.
// categorization: frames/<set>/{mug,car}/<instance>/0000{0,1}.png for the five sets, instances
// 1 and 2 (instance 3 in the categorization set); frame 0 with a box, frame 1 without;
// crops/<set>/<category>/<instance>_00000.png.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/icubworld_release_tree.hpp"

namespace icub::testing {

class PresetTree {
 public:
  enum class Kind { hello, categorization };
  static constexpr int kWidth = 64, kHeight = 48;
  static constexpr int kHumanCrop = 16, kRobotCrop = 32;

  PresetTree(std::filesystem::path root, Kind kind) : root_(std::move(root)), kind_(kind) {}
  const std::filesystem::path& root() const { return root_; }

  static std::vector<std::string> modes() { return {"human", "robot"}; }
  static std::vector<std::string> splits() { return {"train", "test"}; }
  static std::vector<std::string> objects() { return {"bottle", "pig"}; }
  static std::vector<std::string> sets() {
    return {"train", "demonstrator", "categorization", "robot", "background"};
  }
  static std::vector<std::string> categories() { return {"mug", "car"}; }
  static std::vector<std::string> instances(const std::string& set, const std::string& category) {
    if (set == "categorization") return {category + "3"};
    return {category + "1", category + "2"};
  }

  static std::string frame_name(int n) {
    char text[32];
    std::snprintf(text, sizeof text, "%05d.png", n);
    return text;
  }
  static std::string stamps(int n) {
    const std::string t = ReleaseTree::stamp(n * 0.05);
    return t + " " + t;
  }
  static std::string human_line(int n) {
    return frame_name(n) + " " + stamps(n) + " 20 16 250 10 8 20 16";
  }
  static std::string robot_line(int n) {
    return frame_name(n) + " " + stamps(n) + " 32 24 -1 16 8 32 32";
  }
  static std::string no_box_line(int n) {
    return frame_name(n) + " " + stamps(n) + " -1 -1 0 -1 -1 -1 -1";
  }

  // hello-icubworld's folders.
  std::filesystem::path frames(const std::string& mode, const std::string& split,
                               const std::string& object) const {
    return root_ / "frames" / mode / split / object;
  }
  std::filesystem::path crops(const std::string& mode, const std::string& split,
                              const std::string& object) const {
    return root_ / "crops" / mode / split / object;
  }
  // categorization's folders: an instance's frames, a category's crops.
  std::filesystem::path instance(const std::string& set, const std::string& category,
                                 const std::string& name) const {
    return root_ / "frames" / set / category / name;
  }
  std::filesystem::path category_crops(const std::string& set, const std::string& category) const {
    return root_ / "crops" / set / category;
  }

  static void write_png(const std::filesystem::path& path, int width, int height, int n) {
    std::filesystem::create_directories(path.parent_path());
    cv::Mat image(height, width, CV_8UC3, cv::Scalar(40 + n % 100, 90, 160));
    image(cv::Rect(width / 4, height / 4, width / 2, height / 2)).setTo(cv::Scalar(200, 30, n));
    if (!cv::imwrite(path.string(), image))
      throw std::runtime_error("cannot write " + path.string());
  }

  void write() const {
    if (!root_.is_absolute()) throw std::runtime_error("the tree's folder must be absolute");
    nlohmann::json generator = {
        {"format", 3},
        {"frames", kind_ == Kind::hello ? 3 : 2},
        {"preset", kind_ == Kind::hello ? "hello-icubworld" : "categorization"},
        {"resolution", {kWidth, kHeight}},
        {"seed", 1}};
    ReleaseTree::write_text(root_ / "generator.json", generator.dump(2) + "\n");
    ReleaseTree::write_text(root_ / "manifest.jsonl", "");
    ReleaseTree::write_text(root_ / "summary.json", "{}\n");
    std::filesystem::create_directories(root_ / "sequences");
    if (kind_ == Kind::hello)
      write_hello();
    else
      write_categorization();
  }

 private:
  void write_hello() const {
    for (const std::string& mode : modes())
      for (const std::string& split : splits())
        for (const std::string& object : objects()) {
          const bool robot = mode == "robot";
          std::string info;
          for (int n = 0; n < 3; ++n) {
            write_png(frames(mode, split, object) / frame_name(n), kWidth, kHeight, n);
            info += (n == 2 ? no_box_line(n) : robot ? robot_line(n) : human_line(n)) + "\n";
            const int side = robot ? kRobotCrop : kHumanCrop;
            if (n < 2) write_png(crops(mode, split, object) / frame_name(n), side, side, n);
          }
          ReleaseTree::write_text(frames(mode, split, object) / "img_info.txt", info);
        }
  }

  void write_categorization() const {
    for (const std::string& set : sets())
      for (const std::string& category : categories()) {
        std::filesystem::create_directories(category_crops(set, category));
        for (const std::string& name : instances(set, category)) {
          const bool robot = set == "robot";
          for (int n = 0; n < 2; ++n)
            write_png(instance(set, category, name) / frame_name(n), kWidth, kHeight, n);
          ReleaseTree::write_text(
              instance(set, category, name) / "img_info.txt",
              (robot ? robot_line(0) : human_line(0)) + "\n" + no_box_line(1) + "\n");
          const int side = robot ? kRobotCrop : kHumanCrop;
          write_png(category_crops(set, category) / (name + "_" + frame_name(0)), side, side, 0);
        }
      }
  }

  std::filesystem::path root_;
  Kind kind_;
};

}  // namespace icub::testing
