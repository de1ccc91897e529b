#include "mmvo/tracking/reidentify.h"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

namespace mmvo {
namespace {

std::vector<Descriptor> Random(int count, uint32_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Descriptor> out(count);
  for (Descriptor& d : out) d = {rng(), rng(), rng(), rng()};
  return out;
}

// Flips `bits` random bits of each descriptor (another view of the same surface).
std::vector<Descriptor> Seen(std::vector<Descriptor> look, int bits, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> bit(0, 255);
  for (Descriptor& d : look) {
    for (int b = 0; b < bits; ++b) {
      const int k = bit(rng);
      d[k / 64] ^= uint64_t{1} << (k % 64);
    }
  }
  return look;
}

TEST(Reidentify, AMoverThatComesBackIsRecognised) {
  const std::vector<Descriptor> box = Random(60, 1), crate = Random(60, 2);
  const std::map<int, Appearance> lost = {{4, {10, {box}, {10}}}, {7, {12, {crate}, {12}}}};
  // 40 of the box's old features seen again (20 bits changed each), plus 30 new ones.
  std::vector<Descriptor> now = Seen({box.begin(), box.begin() + 40}, 20, 3);
  for (const Descriptor& d : Random(30, 4)) now.push_back(d);
  EXPECT_EQ(Reidentify(now, lost, {}), 4);
}

TEST(Reidentify, AnUnknownMoverIsNot) {
  const std::map<int, Appearance> lost = {{4, {10, {Random(60, 1)}, {10}}}};
  EXPECT_EQ(Reidentify(Random(70, 5), lost, {}), -1);
  EXPECT_EQ(Reidentify(Random(70, 5), {}, {}), -1);
}

TEST(Reidentify, TooFewMatchesAreNotEnough) {
  const std::vector<Descriptor> box = Random(60, 1);
  ReidOptions o;
  o.min_matches = 12;
  std::vector<Descriptor> now = Seen({box.begin(), box.begin() + 10}, 10, 6);
  EXPECT_EQ(Reidentify(now, {{4, {10, {box}, {10}}}}, o), -1) << "10 matches";
  o.min_share = 0.5;
  o.min_matches = 5;
  for (const Descriptor& d : Random(30, 7)) now.push_back(d);
  EXPECT_EQ(Reidentify(now, {{4, {10, {box}, {10}}}}, o), -1) << "10 of 40 features: below half";
  o.ratio = 0;
  EXPECT_THROW(Reidentify(now, {}, o), std::invalid_argument);
}

TEST(Reidentify, AMoverSeenFromElsewhereMatchesAnOlderLook) {
  const std::vector<Descriptor> near = Random(60, 1), far = Random(60, 2);
  Appearance a;
  AddLook(3, far, {}, &a);
  AddLook(9, near, {}, &a);
  std::vector<Descriptor> now = Seen({far.begin(), far.begin() + 30}, 20, 8);
  EXPECT_EQ(Reidentify(now, {{4, a}}, {}), 4) << "the far look of key frame 3";
}

TEST(Reidentify, LooksAreSpreadOverTheMoversLife) {
  ReidOptions o;
  o.look_spacing_keyframes = 5;
  o.max_looks = 3;
  Appearance a;
  for (int k = 1; k <= 20; ++k) AddLook(k, Random(1, uint32_t(k)), o, &a);
  EXPECT_EQ(a.keyframe, 20);
  EXPECT_EQ(a.look_keyframes, (std::vector<int>{20, 16, 11})) << "newest, then 5 apart";
}

TEST(Reidentify, ByPositionTheNearestWithinItsRadiusAndTheGap) {
  ReidOptions o;
  o.max_position_gap_m = 0.5;
  const std::vector<Sighting> seen = {{3, Vec3(0, 0, 4), 0.4}, {5, Vec3(1.5, 0, 4), 0.4}};
  EXPECT_EQ(ReidentifyByPosition(Vec3(0.3, 0, 4.2), seen, o), 3);
  EXPECT_EQ(ReidentifyByPosition(Vec3(1.2, 0, 4), seen, o), 5) << "0.3 m from 5, 1.2 from 3";
  EXPECT_EQ(ReidentifyByPosition(Vec3(0.75, 0, 6), seen, o), -1) << "2 m from both";
  EXPECT_EQ(ReidentifyByPosition(Vec3(0, 0, 4), {}, o), -1);
}

// A mover lost for a while may have gone on: the gap allowed grows by the speed it may have
// had, and the nearest in units of its reach wins.
TEST(Reidentify, ByPositionTheReachGrowsWithTheTimeLost) {
  ReidOptions o;
  o.max_position_gap_m = 0.5;
  o.max_mover_speed_mps = 1;
  const Vec3 seen_at(0, 0, 4);
  const Vec3 now(2.4, 0, 4);  // 2 m beyond the radius of 0.4 m
  EXPECT_EQ(ReidentifyByPosition(now, {{3, seen_at, 0.4, 1.0}}, o), -1) << "reach 1.5 m";
  EXPECT_EQ(ReidentifyByPosition(now, {{3, seen_at, 0.4, 1.5}}, o), 3) << "reach 2 m";
  // Label 5 is 1 m away and was lost 1 s ago (reach 1.5 m: 0.67 of it); 3 is 2 m away, lost
  // 3 s ago (reach 3.5 m: 0.57 of it).
  const std::vector<Sighting> two = {{3, seen_at, 0.4, 3.0}, {5, Vec3(2.4, 0, 5.4), 0.4, 1.0}};
  EXPECT_EQ(ReidentifyByPosition(now, two, o), 3);
  EXPECT_EQ(ReidentifyByPosition(now, {two[1]}, o), 5) << "within its reach";
  o.max_mover_speed_mps = 0;
  EXPECT_EQ(ReidentifyByPosition(now, {{3, seen_at, 0.4, 10.0}}, o), -1) << "no speed, no reach";
  EXPECT_THROW(ReidentifyByPosition(now, {{3, seen_at, 0.4, -1.0}}, o), std::invalid_argument);
  o.max_mover_speed_mps = -1;
  EXPECT_NE(o.Check(), "");
}

}  // namespace
}  // namespace mmvo
