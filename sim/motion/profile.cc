#include "sim/motion/profile.h"

#include <algorithm>
#include <cmath>

#include "mmvo/io/check_options.h"

namespace sim::motion {

double Smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

double SmoothstepSlope(double x) {
  if (x <= 0.0 || x >= 1.0) return 0.0;
  return 6.0 * x * (1.0 - x);
}

double SmoothstepIntegral(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * x * (1.0 - 0.5 * x);
}

double WrapAngle(double angle_rad) {
  double wrapped = std::remainder(angle_rad, 2.0 * M_PI);  // in [-pi, pi]
  if (wrapped <= -M_PI) wrapped += 2.0 * M_PI;
  return wrapped;
}

TrapezoidProfile::TrapezoidProfile(double distance, double max_speed, double accel)
    : distance_(distance), accel_(accel) {
  peak_speed_ = std::min(max_speed, std::sqrt(distance * accel));
  if (peak_speed_ <= 0.0) return;  // zero distance: a motion of zero duration
  ramp_s_ = peak_speed_ / accel;
  cruise_s_ = std::max(0.0, (distance - peak_speed_ * ramp_s_) / peak_speed_);
  duration_ = 2.0 * ramp_s_ + cruise_s_;
}

double TrapezoidProfile::Position(double t) const {
  t = std::clamp(t, 0.0, duration_);
  if (t < ramp_s_) return 0.5 * accel_ * t * t;
  if (t < ramp_s_ + cruise_s_) return 0.5 * peak_speed_ * ramp_s_ + peak_speed_ * (t - ramp_s_);
  const double to_go = duration_ - t;
  return distance_ - 0.5 * accel_ * to_go * to_go;
}

double TrapezoidProfile::Speed(double t) const {
  if (t <= 0.0 || t >= duration_) return 0.0;
  if (t < ramp_s_) return accel_ * t;
  if (t < ramp_s_ + cruise_s_) return peak_speed_;
  return accel_ * (duration_ - t);
}

std::string WarpClock::Options::Check() const {
  if (!std::isfinite(start_s)) return "start_s must be finite";
  if (std::isnan(end_s)) return "end_s must be a number (infinity: never)";
  if (!(go_s > 0)) return "go_s must be positive (infinity: one go phase)";
  if (!(stop_s >= 0) || !std::isfinite(stop_s)) return "stop_s must be >= 0 and finite";
  if (!(ramp_in_s >= 0 && ramp_out_s >= 0) || !std::isfinite(ramp_in_s + ramp_out_s)) {
    return "ramp_in_s and ramp_out_s must be >= 0 and finite";
  }
  return "";
}

WarpClock::WarpClock(const Options& options) : options_(options) {
  mmvo::CheckOptions(options, "warp clock options");
}

WarpClock::Phase WarpClock::PhaseAt(double t) const {
  const double total = options_.end_s - options_.start_s;
  const double u = std::clamp(t - options_.start_s, 0.0, total);
  Phase phase;
  if (std::isfinite(options_.go_s)) {
    const double period = options_.go_s + options_.stop_s;
    phase.index = static_cast<int>(std::floor(u / period));
    phase.offset_s = u - phase.index * period;
    phase.go_s = std::min(options_.go_s, total - phase.index * period);
  } else {
    phase.offset_s = u;
    phase.go_s = total;
  }
  return phase;
}

double WarpClock::RampIn(double go_s) const { return std::min(options_.ramp_in_s, 0.5 * go_s); }

double WarpClock::RampOut(double go_s) const { return std::min(options_.ramp_out_s, 0.5 * go_s); }

// Local time gained `offset_s` into a go phase of length go_s (offset_s <= go_s).
double WarpClock::GoTau(double offset_s, double go_s) const {
  const double in = RampIn(go_s);
  const double out = RampOut(go_s);
  if (in > 0.0 && offset_s < in) return in * SmoothstepIntegral(offset_s / in);
  if (offset_s <= go_s - out) return 0.5 * in + (offset_s - in);
  const double remaining = (go_s - offset_s) / out;
  return 0.5 * in + (go_s - in - out) + out * (0.5 - SmoothstepIntegral(remaining));
}

double WarpClock::Tau(double t) const {
  if (t <= options_.start_s || options_.end_s <= options_.start_s) return 0.0;
  const Phase phase = PhaseAt(t);
  double tau = GoTau(std::min(phase.offset_s, phase.go_s), phase.go_s);
  if (phase.index > 0) tau += phase.index * GoTau(options_.go_s, options_.go_s);
  return tau;
}

double WarpClock::Rate(double t) const {
  if (t <= options_.start_s || t >= options_.end_s) return 0.0;
  const Phase phase = PhaseAt(t);
  if (phase.offset_s >= phase.go_s) return 0.0;
  const double in = RampIn(phase.go_s);
  const double out = RampOut(phase.go_s);
  if (phase.offset_s < in) return Smoothstep(phase.offset_s / in);
  if (phase.offset_s > phase.go_s - out) return Smoothstep((phase.go_s - phase.offset_s) / out);
  return 1.0;
}

}  // namespace sim::motion
