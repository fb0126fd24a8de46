// The object catalogue reader: any YAML text is either a catalogue of checked objects or an
// icub::Error.
#include "common/error.hpp"
#include "fuzz_input.hpp"
#include "sim/objects/object_catalogue.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    icub::sim::ObjectCatalogue::parse(icub::fuzz::as_text(data, size), "fuzz.yaml");
  } catch (const icub::Error&) {
  }
  return 0;
}
