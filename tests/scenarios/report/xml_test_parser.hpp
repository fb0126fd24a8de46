// A small strict XML 1.0 parser for the tests (the JUnit writer's output is parsed back with it):
// elements, attributes, character data, comments, the XML declaration, the five predefined
// entities and numeric character references. Anything not well-formed — a mismatched or
// unclosed tag, a raw '<' or '&' in text or attributes, an unknown entity, a forbidden control
// character, a second root — throws std::runtime_error with the byte offset. No DTDs,
// namespaces or CDATA (the writer never produces them).
//
//   XmlElement root = parse_xml(text);
//   root.name;  root.attributes.at("tests");  root.children[0].text;
#pragma once

#include <cctype>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace icub::testing {

struct XmlElement {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::vector<XmlElement> children;
  std::string text;  // concatenated character data directly inside this element

  std::vector<const XmlElement*> all(const std::string& child_name) const {
    std::vector<const XmlElement*> found;
    for (const XmlElement& c : children)
      if (c.name == child_name) found.push_back(&c);
    return found;
  }
};

class XmlParser {
 public:
  explicit XmlParser(const std::string& text) : s_(text) {}

  XmlElement parse_document() {
    if (s_.compare(0, 5, "<?xml") == 0) {
      const auto end = s_.find("?>");
      if (end == std::string::npos) fail("unterminated XML declaration");
      i_ = end + 2;
    }
    skip_misc();
    if (i_ >= s_.size() || s_[i_] != '<') fail("no root element");
    XmlElement root = element();
    skip_misc();
    if (i_ != s_.size()) fail("content after the root element");
    return root;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("XML not well-formed at byte " + std::to_string(i_) + ": " + what);
  }
  static bool is_name_char(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' ||
           c == ':' || static_cast<unsigned char>(c) >= 0x80;
  }
  void check_char(char c) const {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 && c != '\t' && c != '\n' && c != '\r') fail("forbidden control character");
  }
  void skip_space() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  void skip_misc() {  // whitespace and comments outside the root
    for (;;) {
      skip_space();
      if (s_.compare(i_, 4, "<!--") != 0) return;
      const auto end = s_.find("-->", i_ + 4);
      if (end == std::string::npos) fail("unterminated comment");
      i_ = end + 3;
    }
  }
  std::string name() {
    const std::size_t start = i_;
    while (i_ < s_.size() && is_name_char(s_[i_])) ++i_;
    if (i_ == start) fail("expected a name");
    return s_.substr(start, i_ - start);
  }
  static void append_utf8(std::string& out, std::uint32_t cp) {
    if (cp < 0x80) {
      out += static_cast<char>(cp);
    } else if (cp < 0x800) {
      out += static_cast<char>(0xC0 | (cp >> 6));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      out += static_cast<char>(0xE0 | (cp >> 12));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (cp >> 18));
      out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    }
  }
  void reference(std::string& out) {  // at '&'
    const auto end = s_.find(';', i_);
    if (end == std::string::npos || end - i_ > 12) fail("'&' that is not a reference");
    const std::string ref = s_.substr(i_ + 1, end - i_ - 1);
    static const std::map<std::string, char> entities = {
        {"amp", '&'}, {"lt", '<'}, {"gt", '>'}, {"quot", '"'}, {"apos", '\''}};
    if (const auto e = entities.find(ref); e != entities.end()) {
      out += e->second;
    } else if (ref.size() > 1 && ref[0] == '#') {
      const bool hex = ref[1] == 'x';
      const std::string digits = ref.substr(hex ? 2 : 1);
      if (digits.empty()) fail("empty character reference");
      const auto cp = static_cast<std::uint32_t>(std::stoul(digits, nullptr, hex ? 16 : 10));
      if (cp < 0x20 && cp != 0x9 && cp != 0xA && cp != 0xD)
        fail("reference to a control character");
      append_utf8(out, cp);
    } else {
      fail("unknown entity &" + ref + ";");
    }
    i_ = end + 1;
  }
  std::string attribute_value() {
    if (i_ >= s_.size() || (s_[i_] != '"' && s_[i_] != '\'')) fail("unquoted attribute value");
    const char quote = s_[i_++];
    std::string value;
    while (i_ < s_.size() && s_[i_] != quote) {
      if (s_[i_] == '<') fail("raw '<' in an attribute value");
      if (s_[i_] == '&') {
        reference(value);
        continue;
      }
      check_char(s_[i_]);
      value += s_[i_++];
    }
    if (i_ >= s_.size()) fail("unterminated attribute value");
    ++i_;
    return value;
  }
  XmlElement element() {  // at '<'
    ++i_;
    XmlElement e;
    e.name = name();
    for (;;) {
      skip_space();
      if (i_ >= s_.size()) fail("unterminated start tag");
      if (s_.compare(i_, 2, "/>") == 0) {
        i_ += 2;
        return e;
      }
      if (s_[i_] == '>') {
        ++i_;
        break;
      }
      const std::string key = name();
      skip_space();
      if (i_ >= s_.size() || s_[i_] != '=') fail("expected '=' after attribute " + key);
      ++i_;
      skip_space();
      if (!e.attributes.emplace(key, attribute_value()).second) fail("duplicate attribute " + key);
    }
    for (;;) {  // content
      if (i_ >= s_.size()) fail("unclosed element <" + e.name + ">");
      if (s_.compare(i_, 2, "</") == 0) {
        i_ += 2;
        if (name() != e.name) fail("mismatched end tag for <" + e.name + ">");
        skip_space();
        if (i_ >= s_.size() || s_[i_] != '>') fail("unterminated end tag");
        ++i_;
        return e;
      }
      if (s_.compare(i_, 4, "<!--") == 0) {
        const auto end = s_.find("-->", i_ + 4);
        if (end == std::string::npos) fail("unterminated comment");
        i_ = end + 3;
      } else if (s_[i_] == '<') {
        e.children.push_back(element());
      } else if (s_[i_] == '&') {
        reference(e.text);
      } else {
        check_char(s_[i_]);
        e.text += s_[i_++];
      }
    }
  }

  const std::string& s_;
  std::size_t i_ = 0;
};

inline XmlElement parse_xml(const std::string& text) {
  return XmlParser(text).parse_document();
}

}  // namespace icub::testing
