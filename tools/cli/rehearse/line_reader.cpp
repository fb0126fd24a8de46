#include "cli/rehearse/line_reader.hpp"

#include <editline/readline.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <iostream>
#include <mutex>

namespace icub::cli {
namespace {

// libedit's completion callbacks are plain functions: the words live here.
std::mutex words_mutex;
std::vector<std::string> completion_words;

char* next_match(const char* text, int state) {
  static size_t index = 0;
  if (state == 0) index = 0;
  const std::lock_guard lock(words_mutex);
  const size_t length = std::strlen(text);
  while (index < completion_words.size()) {
    const std::string& word = completion_words[index++];
    if (word.compare(0, length, text) == 0) return strdup(word.c_str());
  }
  return nullptr;
}

char** complete(const char* text, int /*start*/, int /*end*/) {
  rl_attempted_completion_over = 1;  // no file-name completion
  return rl_completion_matches(text, next_match);
}

}  // namespace

LineReader::LineReader(std::string prompt)
    : prompt_(std::move(prompt)), interactive_(isatty(STDIN_FILENO) == 1) {
  if (interactive_) {
    rl_readline_name = "icub-twin";
    rl_attempted_completion_function = complete;
    using_history();
  }
}

LineReader::~LineReader() {
  if (interactive_) clear_history();
}

std::optional<std::string> LineReader::read() {
  if (!interactive_) {
    std::string line;
    if (!std::getline(std::cin, line)) return std::nullopt;
    return line;
  }
  char* raw = readline(prompt_.c_str());
  if (raw == nullptr) return std::nullopt;
  std::string line(raw);
  std::free(raw);
  if (!line.empty()) add_history(line.c_str());
  return line;
}

void LineReader::set_completions(std::vector<std::string> words) {
  const std::lock_guard lock(words_mutex);
  completion_words = std::move(words);
}

}  // namespace icub::cli
