// The JSON library's refusals in our words: nlohmann::json prefixes each message with a tag such
// as "[json.exception.parse_error.101] parse error at ", which means nothing to a user. The
// position and the reason are kept: "line 1, column 5: syntax error while parsing value ...".
#pragma once

#include <exception>
#include <string>

namespace icub {

std::string describe_json_error(const std::exception& error);

}  // namespace icub
