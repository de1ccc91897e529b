// The heading a body's path gives. A box carried, pushed or driven over the floor mostly moves
// along one of its axes, or at a constant angle to them: the direction its origin travels, less
// that angle, is its heading up to a quarter turn, with no drift. Where a frame's points are
// too few to show the faces (a far box), the path still shows where it went.
#pragma once

#include <optional>
#include <utility>
#include <vector>

#include "mmvo/geometry/pose.h"
#include "mmvo/io/trajectory.h"

namespace mmvo {

// The direction of `v` about `up` (unit), from up.unitOrthogonal() [rad].
double DirectionAbout(const Vec3& v, const Vec3& up);

// The turn about `up` of a pose's x axis [rad].
double YawAbout(const Pose3& pose, const Vec3& up);

// How a body's origin moved over trajectory entries [from, to].
struct Travel {
  double against_heading_rad = 0;  // the direction of the chord from the first origin to the
                                   // last, about up, less the mean heading over them [rad]
  // The chord's direction error: sqrt(2) x the RMS distance of the origins from the line along
  // the chord through their mean, over the chord's length (a path that bends widens it) [rad].
  double sigma_rad = 0;
  double distance_m = 0;  // the chord's length along the floor [m]
};

// None where the origin travelled less than `min_m` along the floor.
std::optional<Travel> MeasureTravel(const Trajectory& trajectory, size_t from, size_t to,
                                    const Vec3& up, double min_m);

// The entries [from, to] of a segment's entries [first, end) within half of `window_s` of
// entry i's time [s].
std::pair<size_t, size_t> TravelWindow(const Trajectory& trajectory, size_t first, size_t end,
                                       size_t i, double window_s);

// The turn about `up` of entry i's pose (of a segment's entries [first, end)) that makes the
// body travel at `crab_rad` to its heading over the travel window about it (up to a quarter
// turn, in [-pi/4, pi/4)), with its standard deviation: the chord's, never below
// `min_sigma_rad`, times the root of the window's poses (each pose's window shares its poses
// with its neighbours', so one window's worth counts once). None where the body travelled less
// than `min_m` over the window.
struct TravelOffset {
  double offset_rad = 0;
  double sigma_rad = 0;
};
std::optional<TravelOffset> OffsetFromTravel(const Trajectory& trajectory, size_t first, size_t end,
                                             size_t i, const Vec3& up, double crab_rad,
                                             double window_s, double min_m, double min_sigma_rad);

// The one angle that `angles` share up to quarter turns (the circular mean of four times each),
// and the RMS of their differences from it, each wrapped to a quarter turn [rad]. For none,
// both are 0.
struct QuarterMean {
  double angle_rad = 0;   // in [-pi/4, pi/4)
  double spread_rad = 0;  // RMS
};
QuarterMean MeanUpToQuarter(const std::vector<double>& angles);

}  // namespace mmvo
