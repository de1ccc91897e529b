#include "mmvo/bench/segmentation_benchmark.h"

#include <gtest/gtest.h>

#include <set>

#include "mmvo/segmentation/sequential_ransac.h"

namespace mmvo {
namespace {

TEST(MisclassificationPercent, CountsPointsOutsideTheBestMatching) {
  const std::vector<int> truth{0, 0, 0, 0, 1, 1, 1, 1, -1, -1};
  EXPECT_DOUBLE_EQ(MisclassificationPercent(truth, truth), 0.0);
  EXPECT_DOUBLE_EQ(
      MisclassificationPercent(truth, std::vector<int>{5, 5, 5, 5, 2, 2, 2, 2, -1, -1}), 0.0)
      << "names do not matter";
  EXPECT_DOUBLE_EQ(
      MisclassificationPercent(truth, std::vector<int>{0, 0, 0, 0, 0, 0, 0, 0, -1, -1}), 40.0)
      << "one motion for two: one of them is all wrong";
  EXPECT_DOUBLE_EQ(MisclassificationPercent(truth, std::vector<int>{0, 0, 0, 0, 1, 1, 1, 1, 1, 0}),
                   20.0)
      << "outliers given to a motion";
  EXPECT_DOUBLE_EQ(MisclassificationPercent(truth, std::vector<int>(10, -1)), 80.0);
  EXPECT_DOUBLE_EQ(
      MisclassificationPercent(truth, std::vector<int>{0, 0, 2, 2, 1, 1, 1, 1, -1, -1}), 20.0)
      << "a split: the smaller piece is wrong";
  EXPECT_THROW(MisclassificationPercent(truth, std::vector<int>{0, 1}), std::invalid_argument);
}

TEST(SyntheticSegmentationCases, AreSeededAndCoverEveryKind) {
  const auto a = SyntheticSegmentationCases(2, {});
  const auto b = SyntheticSegmentationCases(2, {});
  ASSERT_EQ(a.size(), 26u) << "13 kinds, 2 seeds";
  std::set<int> motion_counts;
  for (size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].name, b[k].name);
    ASSERT_EQ(a[k].correspondences.size(), b[k].correspondences.size());
    EXPECT_EQ(a[k].correspondences.back().to, b[k].correspondences.back().to) << a[k].name;
    EXPECT_EQ(a[k].labels.size(), a[k].correspondences.size());
    motion_counts.insert(a[k].motions);
  }
  EXPECT_EQ(motion_counts, (std::set<int>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(a[0].name, "motions_1/seed_1");
}

TEST(ScoreMethod, FillsEveryFigureAndTheJsonKeys) {
  std::vector<SegmentationCase> cases = SyntheticSegmentationCases(1, {});
  cases.resize(3);
  const SequentialRansac ransac;
  MethodScore score = ScoreMethod(ransac, cases);
  score.ms_1000_points = MillisecondsFor1000Points(ransac, 1);
  EXPECT_EQ(score.cases, 3);
  EXPECT_EQ(score.per_case.size(), 3u);
  EXPECT_GE(score.worst_misclassification, score.mean_misclassification);
  EXPECT_GT(score.ms_1000_points, 0);
  const nlohmann::json json = SegmentationBenchmarkJson({score});
  for (const char* key : {"mean_misclassification", "worst_misclassification", "right_count_share",
                          "ms_1000_points"}) {
    EXPECT_TRUE(json["methods"]["sequential_ransac"].contains(key)) << key;
  }
}

}  // namespace
}  // namespace mmvo
