// The real app's answer rule (scenarios/answer_voting.hpp): 15 frames, share ≥ 0.75.
#include "scenarios/answer_voting.hpp"

#include <gtest/gtest.h>

#include "common/error.hpp"

namespace icub::scenarios {
namespace {

TEST(AnswerVoter, NeedsTwelveOfFifteenVotes) {
  AnswerVoter voter(VotingOptions{});
  EXPECT_EQ(voter.votes_needed(), 12);
  for (int i = 0; i < 11; ++i) EXPECT_FALSE(voter.push("mug").has_value()) << i;
  EXPECT_EQ(voter.push("mug").value_or(""), "mug");  // the 12th vote
}

TEST(AnswerVoter, OldVotesLeaveTheBuffer) {
  AnswerVoter voter(VotingOptions{.buffer = 4, .share = 0.75});  // 3 of 4
  voter.push("car");
  voter.push("car");
  EXPECT_EQ(voter.push("car").value_or(""), "car");
  EXPECT_EQ(voter.push("mug").value_or(""), "car");  // car car car mug
  EXPECT_FALSE(voter.push("mug").has_value());       // car car mug mug
  EXPECT_EQ(voter.push("mug").value_or(""), "mug");  // car mug mug mug
  EXPECT_EQ(voter.size(), 4);
}

TEST(AnswerVoter, EmptyVotesCountAgainstEveryLabel) {
  AnswerVoter voter(VotingOptions{.buffer = 4, .share = 0.75});
  voter.push("mug");
  voter.push("");
  voter.push("mug");
  EXPECT_FALSE(voter.push("").has_value());
  EXPECT_FALSE(voter.push("mug").has_value());  // "" mug "" mug
  EXPECT_EQ(voter.push("mug").value_or(""), "mug");
  voter.reset();
  EXPECT_EQ(voter.size(), 0);
  EXPECT_FALSE(voter.current().has_value());
}

TEST(AnswerVoter, LowShareTakesTheMostVoted) {
  AnswerVoter voter(VotingOptions{.buffer = 5, .share = 0.2});
  voter.push("b");
  voter.push("a");
  voter.push("a");
  EXPECT_EQ(voter.current().value_or(""), "a");
}

TEST(AnswerVoter, BadOptionsNameTheField) {
  try {
    AnswerVoter voter(VotingOptions{.buffer = 0, .share = 0.75});
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.field().value_or(""), "buffer");
  }
}

}  // namespace
}  // namespace icub::scenarios
