#include "mmvo/tracking/label_registry.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace mmvo {
namespace {

TEST(LabelRegistry, NewLabelsCountUpAndAreNeverReused) {
  LabelRegistry r(2);
  EXPECT_EQ(r.Live(), (std::vector<int>{0}));
  EXPECT_EQ(r.Create(1), 1);
  EXPECT_EQ(r.Create(1), 2);
  r.RetireUnseen(3);  // 3 - 1 >= 2: both retire
  EXPECT_EQ(r.Live(), (std::vector<int>{0}));
  EXPECT_EQ(r.Create(3), 3) << "the ids of retired labels stay taken";
}

TEST(LabelRegistry, ALabelRetiresAfterItsKeyFramesAndTheStaticOneNever) {
  LabelRegistry r(3);
  const int box = r.Create(0);
  r.ObserveFrame(10, {0, 0, box, -1}, 2);  // key frame 2 carries the box
  r.ObserveFrame(11, {0, 0, 0}, -1);
  r.RetireUnseen(4);
  EXPECT_TRUE(r.IsLive(box)) << "unseen for 2 key frames only";
  r.RetireUnseen(5);
  EXPECT_FALSE(r.IsLive(box)) << "unseen for 3 key frames";
  r.RetireUnseen(100);
  EXPECT_TRUE(r.IsLive(LabelRegistry::kStatic));
  EXPECT_THROW(r.ObserveFrame(12, {box}, -1), std::logic_error);
}

TEST(LabelRegistry, NewLabelsAreCandidatesUntilConfirmed) {
  LabelRegistry r(5);
  EXPECT_FALSE(r.IsCandidate(0)) << "the static label is confirmed";
  const int a = r.Create(2), b = r.Create(2), c = r.Create(3);
  EXPECT_TRUE(r.IsCandidate(a));
  EXPECT_EQ(r.CandidatesBefore(3), (std::vector<int>{a, b})) << "c started in key frame 3";
  r.Confirm(a);
  r.Reject(b);
  EXPECT_FALSE(r.IsCandidate(a));
  EXPECT_TRUE(r.IsLive(a));
  EXPECT_FALSE(r.IsLive(b)) << "a rejected candidate retires";
  EXPECT_EQ(r.CandidatesBefore(4), (std::vector<int>{c}));
  EXPECT_THROW(r.Reject(a), std::logic_error) << "a confirmed label is not rejected";
  EXPECT_THROW(r.Confirm(b), std::logic_error);
  EXPECT_THROW(r.Revive(b), std::logic_error) << "a rejected candidate never comes back";
  r.RetireUnseen(100);
  EXPECT_FALSE(r.IsLive(a));
  r.Revive(a);
  EXPECT_TRUE(r.IsLive(a)) << "a confirmed label recognised again";
}

TEST(LabelRegistry, StatisticsPerLabel) {
  LabelRegistry r(5);
  const int box = r.Create(0);
  r.ObserveFrame(0, {0, 0, 0}, 0);
  r.ObserveFrame(1, {0, box, box, -1}, -1);
  r.ObserveFrame(5, {0, box}, 1);
  const LabelStats& s = r.stats().at(box);
  EXPECT_EQ(s.first_frame, 1);
  EXPECT_EQ(s.last_frame, 5);
  EXPECT_EQ(s.points, 3);
  EXPECT_EQ(s.keyframes, 1);
  EXPECT_EQ(r.stats().at(0).points, 5);
  EXPECT_EQ(r.stats().at(0).keyframes, 2);
  EXPECT_THROW(LabelRegistry(0), std::invalid_argument);
}

}  // namespace
}  // namespace mmvo
