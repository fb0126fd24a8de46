// The URDF loader: any text is either a checked RobotDescription or an icub::Error.
#include "common/error.hpp"
#include "fuzz_input.hpp"
#include "sim/model/robot_description.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    icub::sim::parse_robot_description(icub::fuzz::as_text(data, size), "fuzz.urdf");
  } catch (const icub::Error&) {
  }
  return 0;
}
