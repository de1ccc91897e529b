#include "mmvo/geometry/assignment.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

namespace mmvo {
namespace {

double Total(const std::vector<std::vector<double>>& score, const std::vector<int>& a) {
  double sum = 0;
  for (size_t r = 0; r < a.size(); ++r) sum += a[r] >= 0 ? score[r][a[r]] : 0;
  return sum;
}

// Exhaustive best over all injective assignments of rows to columns (small cases).
double BruteForce(const std::vector<std::vector<double>>& score) {
  const int rows = int(score.size()), cols = int(score[0].size());
  std::vector<int> columns(std::max(rows, cols));
  std::iota(columns.begin(), columns.end(), 0);
  double best = 0;
  do {
    double sum = 0;
    for (int r = 0; r < rows; ++r) sum += columns[r] < cols ? score[r][columns[r]] : 0;
    best = std::max(best, sum);
  } while (std::next_permutation(columns.begin(), columns.end()));
  return best;
}

TEST(Hungarian, PermutedDiagonalIsRecovered) {
  const std::vector<std::vector<double>> score = {{0, 9, 1}, {8, 0, 0}, {1, 2, 7}};
  EXPECT_EQ(MaximumAssignment(score), (std::vector<int>{1, 0, 2}));
}

TEST(Hungarian, MatchesBruteForceOnRectangularMatrices) {
  uint32_t state = 12345;
  auto next = [&] { return (state = state * 1664525u + 1013904223u) >> 24; };
  for (int trial = 0; trial < 200; ++trial) {
    const int rows = 1 + next() % 5, cols = 1 + next() % 5;
    std::vector<std::vector<double>> score(rows, std::vector<double>(cols));
    for (auto& row : score) {
      for (double& s : row) s = double(next() % 50);
    }
    const std::vector<int> a = MaximumAssignment(score);
    EXPECT_DOUBLE_EQ(Total(score, a), BruteForce(score)) << "trial " << trial;
    std::vector<int> used;
    for (int c : a) {
      if (c < 0) continue;
      EXPECT_EQ(std::count(used.begin(), used.end(), c), 0) << "column used twice";
      used.push_back(c);
    }
    EXPECT_EQ(int(used.size()), std::min(rows, cols));
  }
}

TEST(Hungarian, EmptyAndRagged) {
  EXPECT_TRUE(MaximumAssignment({}).empty());
  EXPECT_THROW(MaximumAssignment({{1, 2}, {3}}), std::invalid_argument);
}

}  // namespace
}  // namespace mmvo
