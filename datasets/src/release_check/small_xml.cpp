#include "release_check/small_xml.hpp"

#include <algorithm>
#include <cctype>
#include <stdexcept>

namespace icub::datasets::release_check {
namespace {

constexpr int kMaxDepth = 32;
constexpr int kMaxElements = 4096;

struct ParseFailure {
  std::string message;
  int line;
};

class Parser {
 public:
  explicit Parser(std::string_view text) : text_(text) {}

  XmlElement document() {
    skip_prolog();
    if (at_end() || peek() != '<') fail("no root element");
    XmlElement root = element(0);
    skip_prolog();
    if (!at_end()) fail("content after the root element </" + root.name + ">");
    return root;
  }

 private:
  [[noreturn]] void fail(const std::string& message) { throw ParseFailure{message, line_}; }
  bool at_end() const { return position_ >= text_.size(); }
  char peek() const { return text_[position_]; }
  bool starts(std::string_view prefix) const { return text_.substr(position_).starts_with(prefix); }
  void advance(std::size_t n = 1) {
    for (std::size_t i = 0; i < n && !at_end(); ++i, ++position_)
      if (text_[position_] == '\n') ++line_;
  }
  void skip_space() {
    while (!at_end() && std::isspace(static_cast<unsigned char>(peek()))) advance();
  }
  void skip_past(std::string_view end, const char* what) {
    const std::size_t found = text_.find(end, position_);
    if (found == std::string_view::npos) fail(std::string("unterminated ") + what);
    advance(found + end.size() - position_);
  }
  // Space, comments, processing instructions and a DOCTYPE outside the root element.
  void skip_prolog() {
    for (;;) {
      skip_space();
      if (starts("<?")) {
        skip_past("?>", "processing instruction");
      } else if (starts("<!--")) {
        skip_past("-->", "comment");
      } else if (starts("<!DOCTYPE")) {
        skip_past(">", "DOCTYPE");
      } else {
        return;
      }
    }
  }

  std::string name() {
    const std::size_t start = position_;
    while (!at_end()) {
      const char c = peek();
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != ':' && c != '-' &&
          c != '.')
        break;
      advance();
    }
    if (position_ == start) fail("a tag without a name");
    return std::string(text_.substr(start, position_ - start));
  }

  void skip_attributes() {
    for (;;) {
      skip_space();
      if (at_end()) fail("unterminated tag");
      if (peek() == '>' || starts("/>")) return;
      (void)name();
      skip_space();
      if (at_end() || peek() != '=') fail("an attribute without a value");
      advance();
      skip_space();
      if (at_end() || (peek() != '"' && peek() != '\'')) fail("an attribute value not quoted");
      const char quote = peek();
      advance();
      skip_past(std::string_view(&quote, 1), "attribute value");
    }
  }

  void append_text(std::string& out, std::string_view raw) {
    for (std::size_t i = 0; i < raw.size(); ++i) {
      if (raw[i] != '&') {
        out.push_back(raw[i]);
        continue;
      }
      const std::size_t end = raw.find(';', i);
      if (end == std::string_view::npos) fail("an '&' without ';'");
      const std::string_view entity = raw.substr(i + 1, end - i - 1);
      if (entity == "lt")
        out.push_back('<');
      else if (entity == "gt")
        out.push_back('>');
      else if (entity == "amp")
        out.push_back('&');
      else if (entity == "quot")
        out.push_back('"');
      else if (entity == "apos")
        out.push_back('\'');
      else if (entity.size() > 1 && entity[0] == '#') {
        const bool hex = entity[1] == 'x';
        unsigned long code = 0;
        try {
          code = std::stoul(std::string(entity.substr(hex ? 2 : 1)), nullptr, hex ? 16 : 10);
        } catch (const std::exception&) {
          fail("a bad character reference &" + std::string(entity) + ";");
        }
        if (code == 0 || code > 0x7F) fail("a character reference outside ASCII");
        out.push_back(static_cast<char>(code));
      } else {
        fail("an unknown entity &" + std::string(entity) + ";");
      }
      i = end;
    }
  }

  XmlElement element(int depth) {
    if (depth >= kMaxDepth) fail("elements nested deeper than " + std::to_string(kMaxDepth));
    if (++elements_ > kMaxElements) fail("more than " + std::to_string(kMaxElements) + " elements");
    XmlElement result;
    result.line = line_;
    advance();  // '<'
    result.name = name();
    skip_attributes();
    if (starts("/>")) {
      advance(2);
      return result;
    }
    advance();  // '>'
    for (;;) {
      if (at_end()) fail("<" + result.name + "> is not closed");
      if (starts("</")) {
        advance(2);
        const std::string closing = name();
        if (closing != result.name) fail("</" + closing + "> closes <" + result.name + ">");
        skip_space();
        if (at_end() || peek() != '>') fail("unterminated closing tag");
        advance();
        break;
      }
      if (starts("<!--")) {
        skip_past("-->", "comment");
      } else if (starts("<![CDATA[")) {
        advance(9);
        const std::size_t end = text_.find("]]>", position_);
        if (end == std::string_view::npos) fail("unterminated CDATA");
        result.text += text_.substr(position_, end - position_);
        advance(end + 3 - position_);
      } else if (starts("<?")) {
        skip_past("?>", "processing instruction");
      } else if (peek() == '<') {
        result.children.push_back(element(depth + 1));
      } else {
        const std::size_t end = std::min(text_.find('<', position_), text_.size());
        append_text(result.text, text_.substr(position_, end - position_));
        advance(end - position_);
      }
    }
    const std::size_t first = result.text.find_first_not_of(" \t\r\n");
    const std::size_t last = result.text.find_last_not_of(" \t\r\n");
    result.text = first == std::string::npos ? "" : result.text.substr(first, last - first + 1);
    return result;
  }

  std::string_view text_;
  std::size_t position_ = 0;
  int line_ = 1;
  int elements_ = 0;
};

}  // namespace

const XmlElement* XmlElement::child(std::string_view child_name) const {
  for (const XmlElement& element : children)
    if (element.name == child_name) return &element;
  return nullptr;
}

std::size_t XmlElement::count(std::string_view child_name) const {
  std::size_t n = 0;
  for (const XmlElement& element : children) n += element.name == child_name ? 1 : 0;
  return n;
}

XmlDocument parse_xml(std::string_view text) {
  XmlDocument document;
  try {
    document.root = Parser(text).document();
  } catch (const ParseFailure& failure) {
    document.error = failure.message;
    document.error_line = failure.line;
  }
  return document;
}

}  // namespace icub::datasets::release_check
