// Number flags checked after parsing (see number_flags.hpp).
#include "cli/number_flags.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>

#include "common/error.hpp"
#include "common/strict_yaml.hpp"

namespace icub::cli {
namespace {

void check_value(const CLI::Option& option, const std::string& text) {
  const std::string& type = option.get_type_name();
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (type == "FLOAT") {
    double value = 0;
    const auto [stop, error] = std::from_chars(begin, end, value);
    if (error != std::errc() || stop != end || !std::isfinite(value) ||
        std::abs(value) > yaml::kLargestNumber)
      throw usage_error("expected a finite number of magnitude at most 1e9, got '" + text + "'",
                        option.get_name());
  } else if (type == "UINT") {
    std::uint64_t value = 0;
    const auto [stop, error] = std::from_chars(begin, end, value);
    if (text.empty() || text.front() == '-' || error != std::errc() || stop != end)
      throw usage_error("expected a whole number in [0, 18446744073709551615], got '" + text + "'",
                        option.get_name());
  }
}

}  // namespace

void check_number_flags(const CLI::App& app) {
  for (const CLI::Option* option : app.get_options()) {
    if (option->count() == 0) continue;
    for (const std::string& text : option->results()) check_value(*option, text);
  }
  for (const CLI::App* command : app.get_subcommands()) check_number_flags(*command);
}

}  // namespace icub::cli
