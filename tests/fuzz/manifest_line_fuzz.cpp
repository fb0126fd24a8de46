// One dataset manifest line, read and written back.
#include "common/error.hpp"
#include "datasets/dataset_writer.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace icub::datasets;
  try {
    manifest_line(parse_manifest_line(icub::fuzz::as_text(data, size)));
  } catch (const icub::Error&) {
  }
  return 0;
}
