// The scene file reader: any YAML text is either a SceneSpec or an icub::Error.
#include "common/error.hpp"
#include "fuzz_input.hpp"
#include "sim/model/scene_spec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    icub::sim::parse_scene_spec(icub::fuzz::as_text(data, size), "fuzz.yaml");
  } catch (const icub::Error&) {
  }
  return 0;
}
