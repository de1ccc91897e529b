#include "mmvo/conversion/travel_heading.h"

#include <algorithm>
#include <cmath>
#include <complex>

#include "mmvo/conversion/face_heading.h"
#include "mmvo/geometry/ground_plane.h"

namespace mmvo {

double DirectionAbout(const Vec3& v, const Vec3& up) {
  const auto [e1, e2] = FloorBasis(up);
  return std::atan2(e2.dot(v), e1.dot(v));
}

double YawAbout(const Pose3& pose, const Vec3& up) {
  return DirectionAbout(pose.linear().col(0), up);
}

std::optional<Travel> MeasureTravel(const Trajectory& trajectory, size_t from, size_t to,
                                    const Vec3& up, double min_m) {
  const auto on_floor = [&](const Vec3& v) -> Vec3 { return v - up * up.dot(v); };
  const Vec3 chord =
      on_floor(trajectory[to].pose.translation() - trajectory[from].pose.translation());
  if (chord.norm() < min_m) return std::nullopt;
  const double n = double(to - from + 1);
  const double first_yaw = YawAbout(trajectory[from].pose, up);
  double yaw_sum = 0;  // of the yaws unwrapped about the first
  Vec3 mean = Vec3::Zero();
  for (size_t i = from; i <= to; ++i) {
    yaw_sum += std::remainder(YawAbout(trajectory[i].pose, up) - first_yaw, 2 * M_PI);
    mean += on_floor(trajectory[i].pose.translation()) / n;
  }
  const Vec3 across = up.cross(chord).normalized();
  double across_sq = 0;
  for (size_t i = from; i <= to; ++i) {
    const double d = across.dot(on_floor(trajectory[i].pose.translation()) - mean);
    across_sq += d * d / n;
  }
  Travel travel;
  travel.distance_m = chord.norm();
  travel.against_heading_rad = DirectionAbout(chord, up) - (first_yaw + yaw_sum / n);
  // The chord's ends are two of the origins: each off the line by about their RMS.
  travel.sigma_rad = std::sqrt(2 * across_sq) / travel.distance_m;
  return travel;
}

std::pair<size_t, size_t> TravelWindow(const Trajectory& trajectory, size_t first, size_t end,
                                       size_t i, double window_s) {
  size_t from = i, to = i;
  while (from > first && trajectory[i].time_s - trajectory[from - 1].time_s <= window_s / 2) {
    --from;
  }
  while (to + 1 < end && trajectory[to + 1].time_s - trajectory[i].time_s <= window_s / 2) ++to;
  return {from, to};
}

std::optional<TravelOffset> OffsetFromTravel(const Trajectory& trajectory, size_t first, size_t end,
                                             size_t i, const Vec3& up, double crab_rad,
                                             double window_s, double min_m, double min_sigma_rad) {
  const auto [from, to] = TravelWindow(trajectory, first, end, i, window_s);
  const std::optional<Travel> travel = MeasureTravel(trajectory, from, to, up, min_m);
  if (!travel) return std::nullopt;
  TravelOffset offset;
  offset.offset_rad = WrapQuarter(travel->against_heading_rad - crab_rad);
  offset.sigma_rad = std::max(travel->sigma_rad, min_sigma_rad) * std::sqrt(double(to - from + 1));
  return offset;
}

QuarterMean MeanUpToQuarter(const std::vector<double>& angles) {
  QuarterMean mean;
  if (angles.empty()) return mean;
  std::complex<double> sum = 0;
  for (double a : angles) sum += std::polar(1.0, 4 * a);
  mean.angle_rad = WrapQuarter(std::arg(sum) / 4);
  double sq = 0;
  for (double a : angles) {
    const double d = WrapQuarter(a - mean.angle_rad);
    sq += d * d;
  }
  mean.spread_rad = std::sqrt(sq / double(angles.size()));
  return mean;
}

}  // namespace mmvo
