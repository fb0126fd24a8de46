// A dataset's sequence record (DIR/sequences/<id>.jsonl): manifest lines, then the file list.
#include "common/error.hpp"
#include "datasets/sequence_record.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static icub::fuzz::InputFile file(".jsonl");
  try {
    icub::datasets::read_sequence_record(file.write(icub::fuzz::as_text(data, size)));
  } catch (const icub::Error&) {
  }
  return 0;
}
