#include "cli/option_flags.hpp"

namespace icub::cli {

std::string flag_type_name(const std::string& kind) {
  if (kind == "integer") return "INT";
  if (kind == "number") return "NUM";
  if (kind == "text") return "TEXT";
  if (kind.find("comma-separated") != std::string::npos) return "LIST";
  return "NAME";  // an enumeration: the help line lists the names
}

Error with_field(const Error& error, const std::string& flag) {
  Error renamed(error.message(), error.kind());
  renamed.field(flag);
  if (error.file()) renamed.file(*error.file());
  if (error.line()) renamed.line(*error.line());
  return renamed;
}

}  // namespace icub::cli
