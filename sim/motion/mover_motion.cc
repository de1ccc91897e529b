// MakeMoverMotion: every script is a planar motion in local time tau, evaluated at
// tau = WarpClock::Tau(t), which holds it before start_s, ramps it in and out and pauses it for
// stop-go, so velocities never jump. The pose is lifted to the box centre (z = size.z / 2).
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/motion/lead_motion.h"
#include "sim/motion/motion.h"
#include "sim/motion/path_trajectory.h"
#include "sim/motion/profile.h"

namespace sim {
namespace {

using motion::PathTrajectory;
using motion::SmoothPath;
using motion::WarpClock;

constexpr double kAccelMps2 = 0.5;         // along the path, and the ramps' peak acceleration
constexpr double kLateralAccelMps2 = 0.8;  // corners are slowed to this v^2 * curvature
constexpr double kTurnRateRadS = 1.5;      // heading rate limit, also of turns on the spot
constexpr double kDeviationM = 0.3;        // largest distance of a corner blend from its waypoint
constexpr double kTangentM = 1.0;          // corner blends start at most this far before a waypoint
constexpr double kSpinUpS = 1.0;           // kRotate ramp

std::string Where(const Mover& mover) {
  std::string where = "mover '" + mover.name + "' (id " + std::to_string(mover.id) + ")";
  return mover.where.empty() ? where : where + " at " + mover.where;
}

void CheckPositive(double value, const char* field, const std::string& where) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(where + ": " + field + " must be positive and finite");
  }
}

// A smoothstep ramp whose peak acceleration at `speed` is kAccelMps2.
double RampFor(double speed) { return std::max(0.5, 1.5 * speed / kAccelMps2); }

WarpClock::Options ClockOptions(const MoverScript& script, double ramp_in_s, double ramp_out_s) {
  WarpClock::Options options;
  options.start_s = script.start_s;
  options.end_s = script.end_s;
  options.ramp_in_s = ramp_in_s;
  options.ramp_out_s = ramp_out_s;
  return options;
}

class BoxMotion : public Motion {
 public:
  explicit BoxMotion(double height_m) : centre_z_m_(0.5 * height_m) {}

 protected:
  Pose3 Lift(const Vec2& position, double yaw) const {
    return mmvo::PlanarPose(position.x(), position.y(), centre_z_m_, yaw);
  }

 private:
  double centre_z_m_;
};

// kPath and kStopGo: a path trajectory (accelerating from rest, slowing for corners, stopping at
// the end) run on a clock that ends it at end_s and, for stop-go, pauses it.
class PathBox : public BoxMotion {
 public:
  PathBox(PathTrajectory trajectory, const WarpClock& clock, double height_m)
      : BoxMotion(height_m), trajectory_(std::move(trajectory)), clock_(clock) {}
  Pose3 PoseAt(double t) const override {
    const motion::PlanarState state = trajectory_.At(clock_.Tau(t));
    return Lift(state.position, state.yaw);
  }

 private:
  PathTrajectory trajectory_;
  WarpClock clock_;
};

std::unique_ptr<Motion> MakePathBox(const Mover& mover, const std::string& where) {
  const MoverScript& script = mover.script;
  CheckPositive(script.speed_mps, "speed", where);
  SmoothPath::Options options;
  options.max_deviation_m = kDeviationM;
  options.max_tangent_m = kTangentM;
  motion::DriveLimits limits;
  limits.speed_mps = script.speed_mps;
  limits.accel_mps2 = kAccelMps2;
  limits.turn_rate_rad_s = kTurnRateRadS;
  limits.turn_accel_rad_s2 = 2.0 * kTurnRateRadS;
  limits.lateral_accel_mps2 = kLateralAccelMps2;
  PathTrajectory trajectory(SmoothPath(script.waypoints, options, where), limits, std::nullopt);
  const double ramp_s = RampFor(script.speed_mps);
  WarpClock::Options clock = ClockOptions(script, 0.0, ramp_s);
  if (script.type == MoverScript::Type::kStopGo) {
    CheckPositive(script.go_s, "go", where);
    if (!(script.stop_s >= 0.0) || !std::isfinite(script.stop_s)) {
      throw std::invalid_argument(where + ": stop must be >= 0 and finite");
    }
    clock.go_s = script.go_s;
    clock.stop_s = script.stop_s;
    clock.ramp_in_s = ramp_s;
  }
  return std::make_unique<PathBox>(std::move(trajectory), WarpClock(clock), mover.size.z());
}

// kSquare: laps of a square with rounded corners, counter-clockwise from the middle of its
// lower edge (heading +x), at constant speed between the ramps.
class SquareBox : public BoxMotion {
 public:
  SquareBox(const Mover& mover, const std::string& where)
      : BoxMotion(mover.size.z()), track_(MakeTrack(mover.script, where)) {
    speed_mps_ = mover.script.speed_mps;
    const double ramp_s = RampFor(speed_mps_);
    clock_ = WarpClock(ClockOptions(mover.script, ramp_s, ramp_s));
  }
  Pose3 PoseAt(double t) const override {
    const double s = speed_mps_ * clock_.Tau(t);
    const double laps = std::floor(s / track_.Length());
    const motion::PathPoint point = track_.At(s - laps * track_.Length());
    return Lift(point.position, point.yaw + 2.0 * M_PI * laps);
  }

 private:
  static SmoothPath MakeTrack(const MoverScript& script, const std::string& where) {
    CheckPositive(script.speed_mps, "speed", where);
    CheckPositive(script.side_m, "side", where);
    CheckPositive(script.corner_radius_m, "corner_radius", where);
    if (script.corner_radius_m > 0.5 * script.side_m) {
      throw std::invalid_argument(where + ": corner_radius must be at most half the side");
    }
    const double h = 0.5 * script.side_m;
    const Vec2& c = script.centre;
    const std::vector<Vec2> corners = {c + Vec2(0, -h), c + Vec2(h, -h),  c + Vec2(h, h),
                                       c + Vec2(-h, h), c + Vec2(-h, -h), c + Vec2(0, -h)};
    SmoothPath::Options options;
    options.max_deviation_m = std::numeric_limits<double>::infinity();
    options.max_tangent_m = script.corner_radius_m;  // the blend spans what an arc would
    return SmoothPath(corners, options, where);
  }

  SmoothPath track_;
  double speed_mps_ = 0;
  WarpClock clock_;
};

// kRotate: spins on the spot, reaching yaw_rate after a smoothstep spin-up of kSpinUpS.
class RotateBox : public BoxMotion {
 public:
  explicit RotateBox(const Mover& mover)
      : BoxMotion(mover.size.z()),
        script_(mover.script),
        clock_(ClockOptions(mover.script, kSpinUpS, kSpinUpS)) {}
  Pose3 PoseAt(double t) const override {
    return Lift(script_.centre, script_.start_yaw_rad + script_.yaw_rate_rad_s * clock_.Tau(t));
  }

 private:
  MoverScript script_;
  WarpClock clock_;
};

// kBackForth: rest-to-rest trapezoidal legs between the two waypoints, facing the second one
// throughout (the box slides back without turning round).
class BackForthBox : public BoxMotion {
 public:
  BackForthBox(const Mover& mover, const std::string& where) : BoxMotion(mover.size.z()) {
    const MoverScript& script = mover.script;
    CheckPositive(script.speed_mps, "speed", where);
    if (script.waypoints.size() != 2) {
      throw std::invalid_argument(where + ": back-forth needs exactly two waypoints");
    }
    start_ = script.waypoints[0];
    const Vec2 delta = script.waypoints[1] - start_;
    if (!(delta.norm() > 1e-6) || !delta.allFinite()) {
      throw std::invalid_argument(where + ": back-forth waypoints must be distinct and finite");
    }
    direction_ = delta.normalized();
    leg_ = motion::TrapezoidProfile(delta.norm(), script.speed_mps, kAccelMps2);
    clock_ = WarpClock(ClockOptions(script, 0.0, RampFor(script.speed_mps)));
  }
  Pose3 PoseAt(double t) const override {
    const double tau = clock_.Tau(t);
    const double leg = std::floor(tau / leg_.Duration());
    const double along = leg_.Position(tau - leg * leg_.Duration());
    const bool returning = std::fmod(leg, 2.0) == 1.0;
    const double offset = returning ? leg_.Distance() - along : along;
    return Lift(start_ + offset * direction_, std::atan2(direction_.y(), direction_.x()));
  }

 private:
  Vec2 start_ = Vec2::Zero();
  Vec2 direction_ = Vec2::UnitX();
  motion::TrapezoidProfile leg_;
  WarpClock clock_;
};

}  // namespace

std::unique_ptr<Motion> MakeMoverMotion(const Mover& mover, const RobotMotion& robot) {
  const std::string where = Where(mover);
  const MoverScript& script = mover.script;
  if (!std::isfinite(script.start_s) || !(script.end_s >= script.start_s)) {
    throw std::invalid_argument(where + ": needs a finite start and end >= start");
  }
  CheckPositive(mover.size.z(), "size z", where);
  switch (script.type) {
    case MoverScript::Type::kPath:
    case MoverScript::Type::kStopGo:
      return MakePathBox(mover, where);
    case MoverScript::Type::kLead:
      return motion::MakeLeadMotion(mover, robot, where);
    case MoverScript::Type::kSquare:
      return std::make_unique<SquareBox>(mover, where);
    case MoverScript::Type::kRotate:
      return std::make_unique<RotateBox>(mover);
    case MoverScript::Type::kBackForth:
      return std::make_unique<BackForthBox>(mover, where);
    case MoverScript::Type::kPhysics:
      throw std::invalid_argument(where +
                                  ": a physics mover is simulated with its world "
                                  "(sim/physics/physics_movers.h), not scripted");
  }
  throw std::invalid_argument(where + ": unknown script type");
}

}  // namespace sim
