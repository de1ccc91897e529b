#include "sim/motion/path_trajectory.h"

#include <algorithm>
#include <cmath>

namespace sim::motion {
namespace {

constexpr double kGridM = 2e-3;  // arc-length step of the speed profile
// Fraction of the turn-rate and lateral-acceleration limits the profile plans for, so the
// discretisation can never push the driven motion over them.
constexpr double kMargin = 0.98;

}  // namespace

PathTrajectory::PathTrajectory(SmoothPath path, const DriveLimits& limits,
                               std::optional<double> start_yaw)
    : path_(std::move(path)), limits_(limits) {
  if (start_yaw) {
    const double path_yaw = path_.At(0.0).yaw;
    const double turn = WrapAngle(path_yaw - *start_yaw);
    if (std::abs(turn) > 1e-9) AddTurn(0.0, path_yaw - turn, turn);
  }
  double s = 0.0;
  auto add_stretch = [&](double s1) {
    if (s1 - s < 1e-9) return;
    stretches_.push_back(PlanStretch(s, s1));
    Phase phase;
    phase.t0 = duration_;
    phase.duration = stretches_.back().time.back();
    phase.stretch = static_cast<int>(stretches_.size()) - 1;
    phases_.push_back(phase);
    duration_ += phase.duration;
    s = s1;
  };
  for (const Pivot& pivot : path_.pivots()) {
    add_stretch(pivot.s);
    AddTurn(pivot.s, pivot.yaw_in, pivot.turn);
  }
  add_stretch(path_.Length());
}

void PathTrajectory::AddTurn(double s, double yaw_in, double turn) {
  Phase phase;
  phase.t0 = duration_;
  phase.s = s;
  phase.yaw_in = yaw_in;
  phase.turn = turn;
  phase.turn_profile =
      TrapezoidProfile(std::abs(turn), limits_.turn_rate_rad_s, limits_.turn_accel_rad_s2);
  phase.duration = phase.turn_profile.Duration();
  phases_.push_back(phase);
  duration_ += phase.duration;
}

PathTrajectory::Stretch PathTrajectory::PlanStretch(double s0, double s1) const {
  Stretch stretch;
  const int n = std::max(8, static_cast<int>(std::ceil((s1 - s0) / kGridM)));
  stretch.s0 = s0;
  stretch.ds = (s1 - s0) / n;
  const double ds = stretch.ds;
  std::vector<double>& v = stretch.speed;
  v.resize(n + 1);
  // Local limit: every node covers the curvature of both neighbouring intervals, so the speed
  // anywhere between two nodes (at most the larger of the two) respects the curve there too.
  for (int i = 0; i <= n; ++i) {
    const double curvature = path_.MaxCurvature(s0 + (i - 1) * ds, s0 + (i + 1) * ds);
    v[i] = limits_.speed_mps;
    if (curvature > 1e-12) {
      v[i] = std::min({v[i], kMargin * limits_.turn_rate_rad_s / curvature,
                       std::sqrt(kMargin * limits_.lateral_accel_mps2 / curvature)});
    }
  }
  v[0] = 0.0;
  v[n] = 0.0;
  // Forward and backward passes: |v dv/ds| <= accel, i.e. |d(v^2)| <= 2 accel ds per interval.
  const double dv2 = 2.0 * limits_.accel_mps2 * ds;
  for (int i = 0; i < n; ++i) v[i + 1] = std::min(v[i + 1], std::sqrt(v[i] * v[i] + dv2));
  for (int i = n; i > 0; --i) v[i - 1] = std::min(v[i - 1], std::sqrt(v[i] * v[i] + dv2));
  stretch.time.resize(n + 1);
  stretch.time[0] = 0.0;
  for (int i = 0; i < n; ++i) stretch.time[i + 1] = stretch.time[i] + 2.0 * ds / (v[i] + v[i + 1]);
  return stretch;
}

PlanarState PathTrajectory::DriveAt(const Stretch& stretch, double t) const {
  const std::vector<double>& times = stretch.time;
  const int last = static_cast<int>(times.size()) - 2;
  const int i = std::clamp(
      static_cast<int>(std::upper_bound(times.begin(), times.end(), t) - times.begin()) - 1, 0,
      last);
  const double tau = std::clamp(t - times[i], 0.0, times[i + 1] - times[i]);
  const double v0 = stretch.speed[i];
  const double v1 = stretch.speed[i + 1];
  const double accel = (v1 * v1 - v0 * v0) / (2.0 * stretch.ds);
  const double node_s = stretch.s0 + i * stretch.ds;
  const double s =
      std::clamp(node_s + v0 * tau + 0.5 * accel * tau * tau, node_s, node_s + stretch.ds);
  const PathPoint point = path_.At(s);
  return PlanarState{point.position, point.yaw, s};
}

PlanarState PathTrajectory::At(double t) const {
  t = std::clamp(t, 0.0, duration_);
  const auto it = std::upper_bound(phases_.begin(), phases_.end(), t,
                                   [](double value, const Phase& p) { return value < p.t0; });
  const Phase& phase = it == phases_.begin() ? phases_.front() : *(it - 1);
  if (phase.stretch >= 0) return DriveAt(stretches_[phase.stretch], t - phase.t0);
  const double turned = phase.turn_profile.Position(t - phase.t0);
  return PlanarState{path_.At(phase.s).position, phase.yaw_in + std::copysign(turned, phase.turn),
                     phase.s};
}

}  // namespace sim::motion
