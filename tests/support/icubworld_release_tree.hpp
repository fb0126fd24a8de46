// A small tree in the released iCubWorld Transformations format, written by the tests that check
// such trees: one object, mug1 in part3, sets ROT2D and SCALE, days 3 and 4, left and right eyes
// of three real 640×480 JPEGs each (the eyes drop frames on their own: left keeps frames b, b+1,
// b+3 of a day's counter base b, right keeps b, b+2, b+3), both eyes' img_info.txt, each day's
// img_info_LR.txt pairing frames b and b+3, 256×256 crops of left frames b and b+3 of ROT2D in
// part3_cropped, and the detection release for ROT2D/day3/left frame b: its Annotations XML, its
// image in Images and ImageSets/train.txt listing it. Short folders: check with the frame-count
// rule off.
#pragma once

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace icub::testing {

class ReleaseTree {
 public:
  static constexpr const char* kObject = "part3/mug/mug1";

  explicit ReleaseTree(std::filesystem::path root) : root_(std::move(root)) {}
  const std::filesystem::path& root() const { return root_; }

  // The counter base of a set's day: frames b, b+1, b+2, b+3 were taken.
  static int base(const std::string& set, int day) {
    return 10 + ((set == "ROT2D" ? 0 : 2) + (day - 3)) * 10;
  }
  static std::string frame_name(int n, const char* extension = ".jpg") {
    char text[32];
    std::snprintf(text, sizeof text, "%08d%s", n, extension);
    return text;
  }
  // Frame n's img_t in an eye: 10 frames/s, the right eye's camera 4 ms after the left one.
  static double image_time(int n, bool right) {
    return 1466000000.0 + n * 0.1 + (right ? 0.004 : 0);
  }
  static std::string stamp(double t) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6f", t);
    return text;
  }
  // A valid img_info.txt line of frame n: a box of 80×80 at (280, 200), doubled values.
  static std::string info_line(int n, bool right) {
    const double t = image_time(n, right);
    return frame_name(n) + " " + stamp(t) + " " + stamp(t - 0.02) + " 320 240 1200 280 200 80 80";
  }

  std::filesystem::path day(const std::string& set, int day) const {
    return root_ / kObject / set / ("day" + std::to_string(day));
  }
  std::filesystem::path eye(const std::string& set, int day_number, const std::string& eye) const {
    return day(set, day_number) / eye;
  }
  std::filesystem::path annotation() const {
    return root_ / "Annotations/mug/mug1/ROT2D/day3/left" / frame_name(base("ROT2D", 3), ".xml");
  }
  static std::string annotation_xml(int n, double t) {
    return "<annotation>\n"
           "\t<folder>mug/mug1/ROT2D/day3/left</folder>\n"
           "\t<filename>" +
           frame_name(n, "") +
           "</filename>\n"
           "\t<size>\n\t\t<width>640</width>\n\t\t<height>480</height>\n\t\t<depth>3</depth>\n"
           "\t</size>\n"
           "\t<imgtstamp>" +
           stamp(t) +
           "</imgtstamp>\n"
           "\t<day>day3</day>\n"
           "\t<camera>left</camera>\n"
           "\t<object>\n"
           "\t\t<category>mug</category>\n"
           "\t\t<name>mug1</name>\n"
           "\t\t<pose>ROT2D</pose>\n"
           "\t\t<difficult>0</difficult>\n"
           "\t\t<bndbox>\n\t\t\t<xmin>280</xmin>\n\t\t\t<ymin>200</ymin>\n"
           "\t\t\t<xmax>360</xmax>\n\t\t\t<ymax>280</ymax>\n\t\t</bndbox>\n"
           "\t</object>\n"
           "</annotation>\n";
  }

  static void write_jpeg(const std::filesystem::path& path, int width, int height, int n) {
    std::filesystem::create_directories(path.parent_path());
    cv::Mat image(height, width, CV_8UC3, cv::Scalar(40 + n % 100, 90, 160));
    image(cv::Rect(width / 4, height / 4, width / 2, height / 2))
        .setTo(cv::Scalar(200, 30, n % 200));
    if (!cv::imwrite(path.string(), image))
      throw std::runtime_error("cannot write " + path.string());
  }
  static void write_text(const std::filesystem::path& path, const std::string& text) {
    std::filesystem::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
  }
  static std::string read_text(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  // Replaces line `number` (1-based) of a text file.
  static void replace_line(const std::filesystem::path& path, int number, const std::string& line) {
    std::istringstream in(read_text(path));
    std::string text, current;
    for (int i = 1; std::getline(in, current); ++i) text += (i == number ? line : current) + "\n";
    write_text(path, text);
  }
  static void remove_line(const std::filesystem::path& path, int number) {
    std::istringstream in(read_text(path));
    std::string text, current;
    for (int i = 1; std::getline(in, current); ++i)
      if (i != number) text += current + "\n";
    write_text(path, text);
  }
  static void append_line(const std::filesystem::path& path, const std::string& line) {
    write_text(path, read_text(path) + line + "\n");
  }

  void write() const {
    if (!root_.is_absolute()) throw std::runtime_error("the tree's folder must be absolute");
    for (const std::string set : {"ROT2D", "SCALE"}) {
      for (int d : {3, 4}) {
        const int b = base(set, d);
        for (const bool right : {false, true}) {
          const std::vector<int> frames =
              right ? std::vector<int>{b, b + 2, b + 3} : std::vector<int>{b, b + 1, b + 3};
          std::string info;
          for (int n : frames) {
            write_jpeg(eye(set, d, right ? "right" : "left") / frame_name(n), 640, 480, n);
            info += info_line(n, right) + "\n";
          }
          write_text(eye(set, d, right ? "right" : "left") / "img_info.txt", info);
        }
        std::string pairs;
        for (int n : {b, b + 3}) {
          const double r = image_time(n, true), l = image_time(n, false);
          pairs += frame_name(n) + " " + stamp(r) + " " + stamp(r - 0.02) + " 320 240 " +
                   frame_name(n) + " " + stamp(l) + " " + stamp(l - 0.02) +
                   " 320 240 1200 280 200 80 80\n";
        }
        write_text(day(set, d) / "img_info_LR.txt", pairs);
        if (set == "ROT2D")
          for (int n : {b, b + 3})
            write_jpeg(root_ / "part3_cropped/mug/mug1/ROT2D" / ("day" + std::to_string(d)) /
                           "left" / frame_name(n),
                       256, 256, n);
      }
    }
    const int b = base("ROT2D", 3);
    write_text(annotation(), annotation_xml(b, image_time(b, false)));
    write_jpeg(root_ / "Images/mug/mug1/ROT2D/day3/left" / frame_name(b), 640, 480, b);
    write_text(root_ / "ImageSets/train.txt",
               "mug/mug1/ROT2D/day3/left/" + frame_name(b, "") + "\n");
  }

 private:
  std::filesystem::path root_;
};

}  // namespace icub::testing
