#include "scenarios/answer_voting.hpp"

#include <cmath>

namespace icub::scenarios {

AnswerVoter::AnswerVoter(VotingOptions options) : options_(options) {
  options_.check();
  // A small tolerance so that 0.75 · 16 = 12 needs 12 votes, not 13 from rounding.
  needed_ = std::max(1, static_cast<int>(std::ceil(options_.share * options_.buffer - 1e-9)));
}

std::optional<std::string> AnswerVoter::push(const std::string& vote) {
  votes_.push_back(vote);
  ++counts_[vote];
  if (static_cast<int>(votes_.size()) > options_.buffer) {
    const std::string& oldest = votes_.front();
    if (--counts_[oldest] == 0) counts_.erase(oldest);
    votes_.pop_front();
  }
  return current();
}

std::optional<std::string> AnswerVoter::current() const {
  // With share > 0.5 at most one label qualifies; below that, the one with the most votes (ties:
  // the alphabetically first) is said.
  std::optional<std::string> best;
  int best_count = 0;
  for (const auto& [label, count] : counts_) {
    if (!label.empty() && count >= needed_ && count > best_count) {
      best = label;
      best_count = count;
    }
  }
  return best;
}

void AnswerVoter::reset() {
  votes_.clear();
  counts_.clear();
}

}  // namespace icub::scenarios
