// AnswerVoter — the real on-the-fly app's answer rule
// (docs/robot.md#the-robots-own-recognition-apps): the frame-level predictions go into a buffer of
// the last `buffer` frames (default 15), and a label is announced only while its votes are at least
// `share` (default 0.75) of the buffer's *capacity*, so a label needs ceil(share · buffer) votes
// (12 of 15) before it is said, also while the buffer is filling up. A frame without a prediction
// (no object detected, no crop) pushes an empty vote, which counts against every label.
//
//   AnswerVoter voter(VotingOptions{});        // 15 frames, 0.75
//   for (...) { std::optional<std::string> said = voter.push(prediction.name); }
//   voter.reset();                             // a new request starts with an empty buffer
#pragma once

#include <deque>
#include <map>
#include <optional>
#include <string>

#include "scenarios/scenario_spec.hpp"

namespace icub::scenarios {

class AnswerVoter {
 public:
  explicit AnswerVoter(VotingOptions options);

  // Adds one frame's vote ("" = none); returns the announced label, if one has enough votes.
  std::optional<std::string> push(const std::string& vote);
  std::optional<std::string> current() const;  // the announced label for the buffer as it is
  void reset();
  int votes_needed() const { return needed_; }
  int size() const { return static_cast<int>(votes_.size()); }

 private:
  VotingOptions options_;
  int needed_ = 1;
  std::deque<std::string> votes_;
  std::map<std::string, int> counts_;
};

}  // namespace icub::scenarios
