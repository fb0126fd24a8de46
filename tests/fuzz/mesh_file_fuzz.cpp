// The user-object mesh readers: any bytes are a bounded mesh or an icub::Error. The first byte
// picks the reader: 'o' OBJ, 's' STL as given (ASCII or binary), anything else a binary STL
// whose header is made to announce exactly the records that follow, so the fuzzer reaches the
// coordinates without guessing the size.
#include <cstring>

#include "common/error.hpp"
#include "fuzz_input.hpp"
#include "sim/objects/mesh_file_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  icub::sim::MeshFileLimits limits;
  limits.max_file_bytes = 1u << 20;
  limits.max_vertices = 20'000;
  limits.max_triangles = 40'000;
  const std::string rest = icub::fuzz::as_text(data + 1, size - 1);
  try {
    if (data[0] == 'o') {
      icub::sim::parse_obj(rest, "fuzz.obj", limits);
    } else if (data[0] == 's') {
      icub::sim::parse_stl(rest, "fuzz.stl", limits);
    } else {
      const std::uint32_t count = static_cast<std::uint32_t>(rest.size() / 50);
      std::string framed(80, ' ');
      framed.append(reinterpret_cast<const char*>(&count), 4);
      framed.append(rest, 0, std::size_t(count) * 50);
      icub::sim::parse_stl(framed, "fuzz.stl", limits);
    }
  } catch (const icub::Error&) {
  }
  return 0;
}
