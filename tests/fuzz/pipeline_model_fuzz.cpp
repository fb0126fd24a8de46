// The recognition model loader (Pipeline::load, recognition/archive.hpp). The input's last 8
// bytes are replaced by the checksum of the rest: otherwise nearly every input would stop at the
// checksum and the fuzzer would never reach the header and blobs behind it. The archive's FNV-1a
// starts from its own basis (archive.cpp), which model files already on disk depend on.
#include <cstring>

#include "common/error.hpp"
#include "common/fnv1a.hpp"
#include "fuzz_input.hpp"
#include "recognition/pipeline.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static icub::fuzz::InputFile file(".icubrec");
  std::string bytes = icub::fuzz::as_text(data, size);
  if (bytes.size() >= 16) {
    const std::size_t body = bytes.size() - sizeof(std::uint64_t);
    const std::uint64_t checksum =
        icub::fnv1a64(std::span(reinterpret_cast<const unsigned char*>(bytes.data()), body),
                      1469598103934665603ULL);
    std::memcpy(bytes.data() + body, &checksum, sizeof checksum);
  }
  try {
    icub::recognition::Pipeline::load(file.write(bytes));
  } catch (const icub::Error&) {
  }
  return 0;
}
