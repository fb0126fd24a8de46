// The XML that Pascal-VOC annotation files use, and no more: elements, their text, attributes
// skipped, comments, processing instructions and CDATA. Bounded in depth and element count so
// a hostile file is an error, not a stack overflow. Text has the five predefined entities and
// character references decoded.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace icub::datasets::release_check {

struct XmlElement {
  std::string name;
  std::string text;  // the character data directly inside, surrounding whitespace trimmed
  int line = 0;
  std::vector<XmlElement> children;

  const XmlElement* child(std::string_view child_name) const;  // the first one, or null
  std::size_t count(std::string_view child_name) const;
};

struct XmlDocument {
  std::optional<XmlElement> root;  // set when the text parses
  std::string error;
  int error_line = 0;
};

XmlDocument parse_xml(std::string_view text);

}  // namespace icub::datasets::release_check
