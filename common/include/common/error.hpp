// icub::Error — the one error type of the project.
//
// Libraries never print or exit: they throw an Error that says what went wrong and where (a file,
// a line, a field), and the command line turns it into one line on stderr and an exit code
// (2 for bad usage, 1 for any other failure). Build one with the fluent setters:
//
//   throw icub::Error("grid step must be positive").field("DenseSiftOptions.step");
//   throw icub::Error("unknown key").file(path).line(12).field("objects[2].shape");
//
// `what()` renders the context as "file:line: field: message".
#pragma once

#include <optional>
#include <stdexcept>
#include <string>

namespace icub {

class Error : public std::exception {
 public:
  enum class Kind {
    failure,    // the work failed (bad input file, library error, I/O error...): exit code 1
    bad_usage,  // the caller asked for something invalid (bad flag value, bad option): exit code 2
  };

  explicit Error(std::string message, Kind kind = Kind::failure);

  Error& file(std::string path);
  Error& line(int line_number);
  Error& field(std::string name);
  Error& kind(Kind k);

  const std::string& message() const { return message_; }
  const std::optional<std::string>& file() const { return file_; }
  const std::optional<int>& line() const { return line_; }
  const std::optional<std::string>& field() const { return field_; }
  Kind kind() const { return kind_; }

  const char* what() const noexcept override { return rendered_.c_str(); }

 private:
  void render();

  std::string message_;
  std::optional<std::string> file_;
  std::optional<int> line_;
  std::optional<std::string> field_;
  Kind kind_;
  std::string rendered_;
};

// Shorthand for an Error of kind bad_usage naming the offending field.
inline Error usage_error(std::string message, std::string field_name) {
  Error e(std::move(message), Error::Kind::bad_usage);
  e.field(std::move(field_name));
  return e;
}

}  // namespace icub
