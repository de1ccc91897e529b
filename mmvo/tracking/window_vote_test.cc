#include "mmvo/tracking/window_vote.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace mmvo {
namespace {

// Weights 1, 0.8, 0.6, 0.4 sum to 2.8: a label passed by the newest key frame alone has
// 1 / 2.8 = 0.357, by the two oldest (0.6 + 0.4) / 2.8 = 0.357, by all four 1.
TEST(VoteLabels, WeightsFallWithAgeAndTheLargestCoefficientWins) {
  const WindowVoteOptions o;
  const std::vector<PassedLabels> window = {
      {3, 3, -1, 5}, {5, 3, -1, 5}, {5, 3, -1, 5}, {5, 3, -1, -1}};
  const std::vector<LabelVote> v = VoteLabels(4, window, o);
  ASSERT_EQ(v.size(), 4u);
  EXPECT_EQ(v[0].best, 5) << "three older key frames outweigh the newest";
  EXPECT_NEAR(v[0].best_coefficient, 1.8 / 2.8, 1e-12);
  EXPECT_NEAR(v[0].coefficients.at(3), 1.0 / 2.8, 1e-12);
  EXPECT_EQ(v[1].best, 3);
  EXPECT_NEAR(v[1].best_coefficient, 1.0, 1e-12);
  EXPECT_EQ(v[2].best, -1) << "matched nowhere: no label";
  EXPECT_FALSE(v[2].Continues(o));
  EXPECT_NEAR(v[3].best_coefficient, 2.4 / 2.8, 1e-12);
  EXPECT_TRUE(v[3].Continues(o));
}

TEST(VoteLabels, BelowTheThresholdTheFeatureContinuesNoLabel) {
  WindowVoteOptions o;
  o.weights = {1.0, 1.0, 1.0, 1.0};
  o.min_coefficient = 0.3;
  // A quarter of the window for label 2 and a quarter for label 4: neither reaches 0.3.
  const std::vector<LabelVote> v = VoteLabels(1, {{2}, {4}, {-1}, {-1}}, o);
  EXPECT_NEAR(v[0].best_coefficient, 0.25, 1e-12);
  EXPECT_EQ(v[0].best, 2) << "a tie goes to the lower label";
  EXPECT_FALSE(v[0].Continues(o));
}

TEST(VoteLabels, AShortWindowUsesTheNewestWeights) {
  const WindowVoteOptions o;  // 1, 0.8, ...
  const std::vector<LabelVote> v = VoteLabels(1, {{7}, {-1}}, o);
  EXPECT_NEAR(v[0].best_coefficient, 1.0 / 1.8, 1e-12);
  EXPECT_TRUE(VoteLabels(1, {}, o)[0].coefficients.empty());
}

TEST(VoteLabels, RefusesAWindowThatDoesNotFit) {
  const WindowVoteOptions o;
  EXPECT_THROW(VoteLabels(2, {{1}}, o), std::invalid_argument);
  EXPECT_THROW(VoteLabels(1, {{1}, {1}, {1}, {1}, {1}}, o), std::invalid_argument);
  WindowVoteOptions rising;
  rising.weights = {0.5, 1.0};
  EXPECT_NE(rising.Check(), "");
  WindowVoteOptions zero;
  zero.weights = {1.0, 0.0};
  EXPECT_NE(zero.Check(), "");
  WindowVoteOptions threshold;
  threshold.min_coefficient = 1.5;
  EXPECT_THROW(VoteLabels(1, {{1}}, threshold), std::invalid_argument);
}

}  // namespace
}  // namespace mmvo
