#include "mmvo/tracking/label_split.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace mmvo {
namespace {

using Groups = std::vector<std::vector<int>>;

// Points on a line across the view at depth z, `spacing` apart, starting at x0.
std::vector<Vec3> Row(double x0, double z, double spacing, int n) {
  std::vector<Vec3> out;
  for (int i = 0; i < n; ++i) out.emplace_back(x0 + spacing * i, 0, z);
  return out;
}

std::vector<Vec3> Join(std::vector<Vec3> a, const std::vector<Vec3>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

std::vector<bool> NoneHeld(const std::vector<Vec3>& points) {
  return std::vector<bool>(points.size(), false);
}

// Any group, even of one point, unless the test says otherwise.
LabelSplitOptions AnyGroup() {
  LabelSplitOptions o;
  o.min_points = 1;
  return o;
}

Groups Detached(const std::vector<Vec3>& points, const LabelSplitOptions& o = AnyGroup()) {
  return DetachedGroups(points, NoneHeld(points), o);
}

TEST(LabelSplit, TwoBodiesThreeMetresApartAreTwoGroups) {
  const std::vector<Vec3> points = Join(Row(0, 6, 0.1, 5), Row(3, 6, 0.1, 3));
  EXPECT_EQ(LinkedGroups(points, {}), (std::vector<int>{0, 0, 0, 0, 0, 1, 1, 1}));
  EXPECT_EQ(Detached(points), (Groups{{5, 6, 7}}));
}

TEST(LabelSplit, EachDetachedBodyIsAGroupOfItsOwn) {
  const std::vector<Vec3> points =
      Join(Join(Row(-3, 6, 0.1, 2), Row(0, 6, 0.1, 5)), Row(3, 6, 0.1, 3));
  EXPECT_EQ(Detached(points), (Groups{{0, 1}, {7, 8, 9}}));
}

TEST(LabelSplit, TheLinkGrowsWithDepth) {
  // 0.7 m gaps: beyond 0.5 m at the camera, within 0.5 + 0.05 x 6 = 0.8 m at 6 m.
  EXPECT_EQ(Detached(Row(0, 6, 0.7, 6)), Groups{});
  EXPECT_EQ(Detached(Row(0, 1, 0.7, 2)), (Groups{{1}}));
  // The nearer point's depth sets the link: 0.5 + 0.05 x 2 = 0.6 m.
  const std::vector<Vec3> near_far{{0, 0, 2}, {0, 0, 2.65}};
  EXPECT_EQ(LinkedGroups(near_far, {}), (std::vector<int>{0, 1}));
}

TEST(LabelSplit, AChainLinksAFarSparseBody) {
  // A far box's two faces: each point is near the next, the ends 1.6 m apart.
  std::vector<Vec3> points = Row(0, 8, 0.4, 5);
  points.emplace_back(1.6, 0, 8.6);
  EXPECT_EQ(Detached(points), Groups{});
}

TEST(LabelSplit, TheLargerGroupStaysAndATieKeepsTheFirst) {
  EXPECT_EQ(Detached(Join(Row(3, 5, 0.1, 2), Row(0, 5, 0.1, 4))), (Groups{{0, 1}}));
  EXPECT_EQ(Detached({{0, 0, 5}, {3, 0, 5}}), (Groups{{1}}));
}

TEST(LabelSplit, TheGroupThatHeldTheLabelStaysAgainstALargerNewcomer) {
  // Two points of three followed the label; a cluster brought ten others 3 m away, one of
  // which held the label too: two held points outweigh it.
  const std::vector<Vec3> points = Join(Row(3, 5, 0.1, 10), Row(0, 5, 0.1, 3));
  std::vector<bool> held(points.size(), false);
  held[10] = held[12] = held[0] = true;
  EXPECT_EQ(DetachedGroups(points, held, AnyGroup()), (Groups{{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}}));
  EXPECT_THROW(DetachedGroups(points, std::vector<bool>(3, false), {}), std::invalid_argument);
}

TEST(LabelSplit, GroupsSmallerThanMinPointsStay) {
  // A point with a wrong stereo depth lies apart from its body: by default (3) it stays.
  const std::vector<Vec3> points =
      Join(Join(Row(-3, 6, 0.1, 2), Row(0, 6, 0.1, 5)), Row(3, 6, 0.1, 3));
  EXPECT_EQ(Detached(points, LabelSplitOptions{}), (Groups{{7, 8, 9}}));
}

TEST(LabelSplit, ZeroLinkIsOffAndBadOptionsAreNamed) {
  LabelSplitOptions o = AnyGroup();
  o.link_m = 0;
  EXPECT_EQ(Detached(Row(0, 5, 3, 3), o), Groups{});
  EXPECT_EQ(Detached({}), Groups{});
  o = {};
  o.link_m = -1;
  EXPECT_NE(o.Check().find("link_m"), std::string::npos);
  o = {};
  o.link_per_m = -0.1;
  EXPECT_NE(o.Check().find("link_per_m"), std::string::npos);
  o = {};
  o.min_points = 0;
  EXPECT_NE(o.Check().find("min_points"), std::string::npos);
  EXPECT_EQ(LabelSplitOptions{}.Check(), "");
}

}  // namespace
}  // namespace mmvo
