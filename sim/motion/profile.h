// One-dimensional building blocks of the motions: smooth ramps, a trapezoidal velocity profile
// and a time warp that starts, stops and pauses a motion without velocity jumps.
#pragma once

#include <limits>
#include <string>

namespace sim::motion {

// Cubic smoothstep 3x^2 - 2x^3 on [0, 1] (clamped outside) and its derivative and integral.
// Its derivative vanishes at both ends, so a rate ramped with it has no kink.
double Smoothstep(double x);
double SmoothstepSlope(double x);     // d/dx, 6x(1 - x) inside [0, 1], 0 outside
double SmoothstepIntegral(double x);  // integral from 0 to x, 1/2 at x = 1 (x clamped to [0, 1])

// Wraps an angle to (-pi, pi].
double WrapAngle(double angle_rad);

// Rest-to-rest motion over `distance` with a trapezoidal speed profile: accelerate at `accel`,
// cruise at `max_speed`, decelerate at `accel` (a triangle when the distance is too short).
class TrapezoidProfile {
 public:
  TrapezoidProfile() = default;
  // distance >= 0, max_speed > 0, accel > 0 (checked by the callers, which know the field names).
  TrapezoidProfile(double distance, double max_speed, double accel);
  double Duration() const { return duration_; }
  double Distance() const { return distance_; }
  // Position and speed at time t (clamped to [0, Duration()]).
  double Position(double t) const;
  double Speed(double t) const;

 private:
  double distance_ = 0;
  double accel_ = 1;
  double peak_speed_ = 0;
  double ramp_s_ = 0;    // duration of the acceleration (and of the deceleration) phase
  double cruise_s_ = 0;  // duration at peak speed
  double duration_ = 0;
};

// A local clock tau(t) = integral of a rate r(t) in [0, 1]. r = 0 before start_s, after end_s
// and in stop phases; in go phases it rises from 0 to 1 over ramp_in_s and falls back over
// ramp_out_s with a smoothstep, so a motion evaluated at tau(t) starts and stops with
// continuous velocity and acceleration. Go phases of go_s alternate with stop phases of stop_s
// (go_s = infinity: one go phase from start_s to end_s, which ends with the ramp-out).
class WarpClock {
 public:
  struct Options {
    double start_s = 0;                                      // the clock starts [s]
    double end_s = std::numeric_limits<double>::infinity();  // and stops for good [s]
    double go_s = std::numeric_limits<double>::infinity();   // length of a go phase [s]
    double stop_s = 0;                                       // length of a stop phase [s]
    double ramp_in_s = 0;                                    // rate 0 -> 1 at a go start [s]
    double ramp_out_s = 0;                                   // rate 1 -> 0 at a go end [s]
    std::string Check() const;                               // empty when valid
  };
  WarpClock() = default;
  // Throws std::invalid_argument for options that Check() rejects.
  explicit WarpClock(const Options& options);
  // Local time [s]: 0 up to start_s, then advancing at most as fast as t.
  double Tau(double t) const;
  // The rate d tau / dt at t, in [0, 1].
  double Rate(double t) const;

 private:
  struct Phase {
    double offset_s = 0;  // time since the start of the current go phase
    double go_s = 0;      // length of the current go phase (the last one may be cut by end_s)
    int index = 0;        // number of full cycles before it
  };
  Phase PhaseAt(double t) const;
  double RampIn(double go_s) const;
  double RampOut(double go_s) const;
  double GoTau(double offset_s, double go_s) const;

  Options options_;
};

}  // namespace sim::motion
