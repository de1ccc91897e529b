#include "mmvo/conversion/travel_heading.h"

#include <gtest/gtest.h>

#include <cmath>

namespace mmvo {
namespace {

constexpr double kDeg = M_PI / 180;

// A body heading `yaw` at positions along `direction` (both about +z), `step` apart, with the
// n-th position moved `wiggle` x (-1)^n across the path.
Trajectory Straight(double direction, double yaw, int n, double step, double wiggle = 0) {
  Trajectory t;
  const Vec3 along(std::cos(direction), std::sin(direction), 0), across(-along.y(), along.x(), 0);
  for (int i = 0; i < n; ++i) {
    Pose3 pose = Pose3::Identity();
    pose.linear() = AxisAngle(Vec3::UnitZ(), yaw);
    pose.translation() = Vec3(1, 2, 0.5) + i * step * along + (i % 2 ? -wiggle : wiggle) * across;
    t.push_back({0.1 * i, pose});
  }
  return t;
}

TEST(MeasureTravel, AStraightPathGivesItsDirectionLessTheHeadingAndNoScatter) {
  const Trajectory t = Straight(30 * kDeg, 10 * kDeg, 11, 0.05);
  const std::optional<Travel> travel = MeasureTravel(t, 0, 10, Vec3::UnitZ(), 0.1);
  ASSERT_TRUE(travel);
  EXPECT_NEAR(travel->against_heading_rad, 20 * kDeg, 1e-12);
  EXPECT_NEAR(travel->distance_m, 0.5, 1e-12);
  EXPECT_NEAR(travel->sigma_rad, 0, 1e-12);
}

TEST(MeasureTravel, ScatterAcrossThePathGivesTheChordsDirectionError) {
  // Eleven positions 5 cm apart, 1 cm either side of the path in turn: the first and last on
  // the same side, so the chord keeps the path's direction; about the line along it through
  // their mean (1/11 cm off the path) they scatter by sqrt(1 cm^2 - (1/11 cm)^2).
  const Trajectory t = Straight(0, 0, 11, 0.05, 0.01);
  const std::optional<Travel> travel = MeasureTravel(t, 0, 10, Vec3::UnitZ(), 0.1);
  ASSERT_TRUE(travel);
  const double mean = 0.01 / 11, rms = std::sqrt(0.01 * 0.01 - mean * mean);
  EXPECT_NEAR(travel->against_heading_rad, 0, 1e-12);
  EXPECT_NEAR(travel->sigma_rad, std::sqrt(2.0) * rms / 0.5, 1e-12);
}

TEST(MeasureTravel, TooShortAPathGivesNone) {
  const Trajectory t = Straight(0, 0, 11, 0.005);
  EXPECT_FALSE(MeasureTravel(t, 0, 10, Vec3::UnitZ(), 0.1));
}

TEST(OffsetFromTravel, TheTurnThatMakesTheBodyTravelAtItsAngleToThePath) {
  // Heading 10 deg, travelling along 30 deg, at 5 deg to its path where its faces were seen:
  // turned by 15 deg it would travel at 5 deg. Poses 0.1 s apart, a 0.45 s window about entry 5
  // (of entries 2..9): entries 3..7, five of them, 5 cm apart.
  const Trajectory t = Straight(30 * kDeg, 10 * kDeg, 12, 0.05);
  const std::optional<TravelOffset> offset =
      OffsetFromTravel(t, 2, 10, 5, Vec3::UnitZ(), 5 * kDeg, 0.45, 0.1, 1 * kDeg);
  ASSERT_TRUE(offset);
  EXPECT_NEAR(offset->offset_rad, 15 * kDeg, 1e-12);
  EXPECT_NEAR(offset->sigma_rad, 1 * kDeg * std::sqrt(5.0), 1e-12) << "the floor, per window";
  EXPECT_EQ(TravelWindow(t, 2, 10, 5, 0.45), (std::pair<size_t, size_t>(3, 7)));
  EXPECT_EQ(TravelWindow(t, 2, 10, 2, 0.45), (std::pair<size_t, size_t>(2, 4))) << "the start";
  // Up to a quarter turn: 60 deg off the path is 30 deg off one of the body's other axes.
  EXPECT_NEAR(
      OffsetFromTravel(t, 2, 10, 5, Vec3::UnitZ(), -40 * kDeg, 0.45, 0.1, 1 * kDeg)->offset_rad,
      -30 * kDeg, 1e-12);
  EXPECT_FALSE(OffsetFromTravel(t, 2, 10, 5, Vec3::UnitZ(), 0, 0.45, 0.3, 1 * kDeg))
      << "0.2 m travelled, 0.3 m needed";
}

TEST(MeanUpToQuarter, AnglesAQuarterTurnApartShareOneAngle) {
  const QuarterMean m = MeanUpToQuarter({10 * kDeg, 100 * kDeg, -80 * kDeg, 190 * kDeg});
  EXPECT_NEAR(m.angle_rad, 10 * kDeg, 1e-12);
  EXPECT_NEAR(m.spread_rad, 0, 1e-12);
}

TEST(MeanUpToQuarter, SpreadIsTheRmsAboutTheMeanAcrossTheQuarterTurnsEdge) {
  // 44 and -44 deg are 2 deg apart across the edge of the quarter: their mean is 45 deg (or -45).
  const QuarterMean m = MeanUpToQuarter({44 * kDeg, -44 * kDeg});
  EXPECT_NEAR(std::abs(m.angle_rad), 45 * kDeg, 1e-9);
  EXPECT_NEAR(m.spread_rad, 1 * kDeg, 1e-9);
  EXPECT_EQ(MeanUpToQuarter({}).spread_rad, 0);
}

}  // namespace
}  // namespace mmvo
