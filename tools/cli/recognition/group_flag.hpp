// `--groups layout|image|FILE`, shared by evaluate and compare: how the training images are
// grouped for MLCW's cross-fitting (grouped_folds in recognition/pooling.hpp,
// recognition/dataset.hpp).
//   layout  the file names' groups: an instance (`<name>_<n>.jpg`), a sequence (a folder of frames)
//   image   every image alone (the cross-fitting of the first versions)
//   FILE    lines `<path below the train folder> <group>`
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "recognition/dataset.hpp"

namespace icub::cli {

struct GroupFlag {
  std::string value = "layout";
  void add_to(CLI::App& command_app);
  // Regroups the folder as asked (layout: as scanned). Errors name --groups or the file's line.
  void apply(recognition::ImageFolder& folder) const;
};

}  // namespace icub::cli
