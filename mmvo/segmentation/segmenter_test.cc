#include "mmvo/segmentation/segmenter.h"

#include <gtest/gtest.h>

#include "mmvo/io/input_error.h"
#include "mmvo/segmentation/synthetic_correspondences.h"

namespace mmvo {
namespace {

// Every method, by name: degenerate input gives a clear result, never a crash.
class EveryMethod : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryMethod, DegenerateInputGivesAClearResult) {
  const auto segmenter = MakeSegmenter(GetParam());
  EXPECT_EQ(segmenter->name(), GetParam());
  EXPECT_TRUE(segmenter->Segment({}).motions.empty());
  const std::vector<Correspondence> two{{Vec3(0, 0, 1), Vec3(0, 0, 1)},
                                        {Vec3(1, 0, 1), Vec3(1, 0, 1)}};
  const Segmentation s2 = segmenter->Segment(two);
  EXPECT_TRUE(s2.motions.empty());
  EXPECT_EQ(s2.labels, (std::vector<int>{-1, -1}));
  std::vector<Correspondence> line;
  for (int i = 0; i < 30; ++i) line.push_back({Vec3(0.1 * i, 0, 2), Vec3(0.1 * i, 0, 2.2)});
  const Segmentation s3 = segmenter->Segment(line);
  EXPECT_TRUE(s3.motions.empty()) << "collinear points fix no rotation";
  EXPECT_EQ(s3.labels, std::vector<int>(30, -1));
  SyntheticSegmentationOptions one;
  one.motions = {{100, Vec3(0, 0, 3), 1.0, Vec3(0, 0, -0.1), Vec3(0, 0.02, 0)}};
  one.sigma_at_1m = 0.003;
  const auto c = MakeSyntheticCase(one);
  const Segmentation s1 = segmenter->Segment(c.correspondences);
  ASSERT_EQ(s1.motions.size(), 1u) << "all points on one motion";
  EXPECT_GE(std::count(s1.labels.begin(), s1.labels.end(), 0), 95);
}

INSTANTIATE_TEST_SUITE_P(Segmenters, EveryMethod, ::testing::ValuesIn(SegmenterNames()));

TEST(MakeSegmenter, AnUnknownNameListsTheKnownOnes) {
  try {
    MakeSegmenter("spectral");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("permutation, sequential_ransac, j_linkage, t_linkage"),
              std::string::npos)
        << e.what();
  }
}

TEST(SamePartition, RenamingIsTheSamePartitionMergingIsNot) {
  EXPECT_TRUE(SamePartition(std::vector<int>{0, 0, 1, -1}, std::vector<int>{3, 3, 0, -1}));
  EXPECT_FALSE(SamePartition(std::vector<int>{0, 0, 1, -1}, std::vector<int>{0, 0, 0, -1}));
  EXPECT_FALSE(SamePartition(std::vector<int>{0, 1}, std::vector<int>{0, 0}));
  EXPECT_FALSE(SamePartition(std::vector<int>{0, -1}, std::vector<int>{0, 1}));
}

}  // namespace
}  // namespace mmvo
