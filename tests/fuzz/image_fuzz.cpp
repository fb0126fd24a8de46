// The image loader: the header check first (a small file may declare a huge image), then the
// decoder, as every command that reads images does.
#include "common/error.hpp"
#include "fuzz_input.hpp"
#include "recognition/image.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static icub::fuzz::InputFile file(".img");
  const std::string& path = file.write(icub::fuzz::as_text(data, size));
  icub::recognition::declared_image_size(path);
  try {
    icub::recognition::read_image(path);
  } catch (const icub::Error&) {
  }
  return 0;
}
