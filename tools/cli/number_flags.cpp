// Number flags checked after parsing (see number_flags.hpp).
#include "cli/number_flags.hpp"

#include <cstdint>
#include <string>

#include "common/error.hpp"
#include "common/option_values.hpp"

namespace icub::cli {
namespace {

// The option table's own number parser states the rules (finite, |x| ≤ 1e9; unsigned: digits
// that fit); its message names the value, the flag is added here.
void check_value(const CLI::Option& option, const std::string& text) {
  const std::string& type = option.get_type_name();
  try {
    if (type == "FLOAT") (void)option_values::parse_number<double>(text);
    if (type == "UINT") (void)option_values::parse_number<std::uint64_t>(text);
  } catch (const Error& e) {
    throw usage_error(e.message(), option.get_name());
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
