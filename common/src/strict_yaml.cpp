// Reading a YAML file's text with a size limit (see strict_yaml.hpp).
#include "common/strict_yaml.hpp"

#include <filesystem>
#include <fstream>
#include <system_error>

namespace icub::yaml {

std::string read_yaml_file(const std::string& path, const std::string& what,
                           std::uintmax_t max_bytes) {
  std::error_code error;
  const std::uintmax_t bytes = std::filesystem::file_size(path, error);
  if (error) throw Error("cannot open the " + what + ": " + error.message()).file(path);
  if (bytes > max_bytes) {
    throw Error("the " + what + " has " + std::to_string(bytes) + " bytes; at most " +
                std::to_string(max_bytes) + " are read")
        .file(path);
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot open the " + what).file(path);
  std::string text(static_cast<std::size_t>(bytes), '\0');
  in.read(text.data(), static_cast<std::streamsize>(bytes));
  if (in.gcount() != static_cast<std::streamsize>(bytes))
    throw Error("cannot read the " + what).file(path);
  return text;
}

}  // namespace icub::yaml
