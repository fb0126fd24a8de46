#include "cli/recognition/group_flag.hpp"

#include <filesystem>

#include "common/error.hpp"

namespace icub::cli {

void GroupFlag::add_to(CLI::App& command_app) {
  command_app
      .add_option("--groups", value,
                  "How MLCW's cross-fitting groups the training images, so that related ones stay "
                  "in one fold: 'layout' (a file name's stem without its frame number: an "
                  "instance such as Golden-Delicious_014.jpg, or the whole class folder for "
                  "numbered frames, cut into consecutive blocks), 'image' (every image alone) or "
                  "a FILE of '<path below --train> <group>' lines")
      ->capture_default_str();
}

void GroupFlag::apply(recognition::ImageFolder& folder) const {
  if (value == "layout") return;
  if (value == "image") return recognition::group_each_image(folder);
  std::error_code error;
  if (!std::filesystem::is_regular_file(value, error))
    throw usage_error("expected layout, image or a group file; '" + value + "' is none of them",
                      "--groups");
  recognition::read_group_file(folder, value);
}

}  // namespace icub::cli
