#include "common/error.hpp"

#include <sstream>

namespace icub {

Error::Error(std::string message, Kind kind) : message_(std::move(message)), kind_(kind) {
  render();
}

Error& Error::file(std::string path) {
  file_ = std::move(path);
  render();
  return *this;
}

Error& Error::line(int line_number) {
  line_ = line_number;
  render();
  return *this;
}

Error& Error::field(std::string name) {
  field_ = std::move(name);
  render();
  return *this;
}

Error& Error::kind(Kind k) {
  kind_ = k;
  return *this;
}

// Built with a stream: gcc 12 reports a false -Wrestrict on chained std::string appends here.
void Error::render() {
  std::ostringstream text;
  if (file_) {
    text << *file_;
    if (line_) text << ':' << *line_;
    text << ": ";
  } else if (line_) {
    text << "line " << *line_ << ": ";
  }
  if (field_) text << *field_ << ": ";
  text << message_;
  rendered_ = text.str();
}

}  // namespace icub
