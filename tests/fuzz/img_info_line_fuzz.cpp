// One line of an iCubWorld Transformations img_info.txt.
#include "common/error.hpp"
#include "datasets/dataset_layout.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace icub::datasets;
  try {
    format_img_info_line(parse_img_info_line(icub::fuzz::as_text(data, size)));
  } catch (const icub::Error&) {
  }
  return 0;
}
