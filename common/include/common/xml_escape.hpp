// XML text and attribute values, escaped: the five specials (& < > " ') as entities, the
// control characters XML 1.0 forbids (below 0x20 but tab, newline and carriage return) dropped,
// UTF-8 bytes from 0x80 passed through. Used by the scenario reports (JUnit XML, report.html) and
// the datasets' Pascal-VOC annotations.
#pragma once

#include <string>

namespace icub {

inline std::string xml_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r') break;
        out += c;
    }
  }
  return out;
}

}  // namespace icub
