// The rehearsal's prompt: libedit (BSD-licensed, readline-compatible) on a terminal, with
// completion of the words the session knows; plain lines from a pipe or a file.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace icub::cli {

class LineReader {
 public:
  explicit LineReader(std::string prompt);
  ~LineReader();
  LineReader(const LineReader&) = delete;
  LineReader& operator=(const LineReader&) = delete;

  // The next line without its newline; nullopt at the end of input (Ctrl-D).
  std::optional<std::string> read();
  // The words Tab completes (commands, objects, labels); safe to call from another thread.
  void set_completions(std::vector<std::string> words);
  bool interactive() const { return interactive_; }

 private:
  std::string prompt_;
  bool interactive_ = false;
};

}  // namespace icub::cli
