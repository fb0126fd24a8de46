// The release checker on a hostile tree: the input becomes an annotation file, an img_info.txt
// and an img_info_LR.txt of a one-object iCubWorld Transformations tree, which is then checked.
// Deviations are the expected answer; a crash, a hang or an exception that is not icub::Error
// is a finding.
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "common/error.hpp"
#include "datasets/icubworld_release_check.hpp"
#include "fuzz_input.hpp"

namespace {

namespace fs = std::filesystem;

void write(const fs::path& path, const std::uint8_t* data, std::size_t size) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), std::streamsize(size));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // One tree per fuzzing process, removed when it exits.
  static const struct Tree {
    fs::path root =
        fs::temp_directory_path() / ("icub_twin_fuzz_release_" + std::to_string(::getpid()));
    ~Tree() {
      std::error_code ignored;
      fs::remove_all(root, ignored);
    }
  } tree;
  const fs::path& root = tree.root;
  const fs::path day = root / "part3/mug/mug1/ROT2D/day5";
  write(day / "left/img_info.txt", data, size);
  write(day / "right/img_info.txt", data, size);
  write(day / "img_info_LR.txt", data, size);
  write(root / "Annotations/mug/mug1/ROT2D/day5/left/00000001.xml", data, size);
  write(root / "ImageSets/train.txt", data, size);
  try {
    icub::datasets::ReleaseCheckOptions options;
    options.check_frame_count = false;
    icub::datasets::check_icubworld_release(root, options);
  } catch (const icub::Error&) {
  }
  return 0;
}
