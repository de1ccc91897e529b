// RobotMotion: the drive is planned (path_trajectory.h or a forward-back leg profile), sampled
// once on a 1 ms grid, and every query interpolates the samples, so the renderer, the ground
// truth and the movers that lead the robot all see exactly the same motion.
#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/motion/motion.h"
#include "sim/motion/path_trajectory.h"
#include "sim/motion/profile.h"

namespace sim {
namespace {

using motion::PlanarState;

constexpr double kSampleS = 1e-3;        // sampling step of the integrated drive
constexpr double kMaxSamples = 2e7;      // about 5.5 hours of motion (0.6 GB of samples)
constexpr double kPathToleranceM = 0.1;  // largest distance of a corner blend from its waypoint

std::string Where(const Robot& robot) {
  return robot.where.empty() ? std::string("robot") : "robot at " + robot.where;
}

void CheckPositive(double value, const char* field, const std::string& where) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(where + ": " + field + " must be positive and finite");
  }
}

void CheckNonNegative(double value, const char* field, const std::string& where) {
  if (!(value >= 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(where + ": " + field + " must be >= 0 and finite");
  }
}

// Drives straight along the start heading and back (reversing, never turning round): legs of
// forward_back_distance_m with trapezoidal speed profiles, pause_s of standstill between legs.
class ForwardBackDrive {
 public:
  ForwardBackDrive(const Robot& robot, const std::string& where) {
    if (robot.path.empty()) throw std::invalid_argument(where + ": path needs a start point");
    CheckPositive(robot.forward_back_distance_m, "forward_back_distance", where);
    CheckNonNegative(robot.pause_s, "pause", where);
    if (robot.forward_back_legs < 1) {
      throw std::invalid_argument(where + ": forward_back_legs must be at least 1");
    }
    start_ = robot.path[0];
    yaw_ = StartYaw(robot, where);
    legs_ = robot.forward_back_legs;
    pause_s_ = robot.pause_s;
    leg_ = motion::TrapezoidProfile(robot.forward_back_distance_m, robot.speed_mps,
                                    robot.max_accel_mps2);
  }

  double Duration() const { return legs_ * leg_.Duration() + (legs_ - 1) * pause_s_; }

  PlanarState At(double t) const {
    t = std::clamp(t, 0.0, Duration());
    const double period = leg_.Duration() + pause_s_;
    const int leg = std::min(static_cast<int>(std::floor(t / period)), legs_ - 1);
    const double along = leg_.Position(t - leg * period);  // the full leg during the pause
    // Even legs drive forward from the start, odd legs reverse from the far end.
    const double offset = leg % 2 == 0 ? along : leg_.Distance() - along;
    return PlanarState{start_ + offset * Vec2(std::cos(yaw_), std::sin(yaw_)), yaw_,
                       leg * leg_.Distance() + along};
  }

 private:
  static double StartYaw(const Robot& robot, const std::string& where) {
    if (robot.start_yaw_given) return robot.start_yaw_rad;
    for (size_t i = 1; i < robot.path.size(); ++i) {
      const Vec2 delta = robot.path[i] - robot.path[0];
      if (delta.norm() > 1e-6) return std::atan2(delta.y(), delta.x());
    }
    throw std::invalid_argument(where +
                                ": forward-back needs start_yaw or a second waypoint to face");
  }

  Vec2 start_ = Vec2::Zero();
  double yaw_ = 0;
  int legs_ = 2;
  double pause_s_ = 0;
  motion::TrapezoidProfile leg_;
};

motion::PathTrajectory MakeFollowPath(const Robot& robot, const std::string& where) {
  CheckPositive(robot.max_turn_rate_rad_s, "max_turn_rate", where);
  motion::SmoothPath::Options options;
  options.max_deviation_m = kPathToleranceM;
  motion::SmoothPath path(robot.path, options, where);
  motion::DriveLimits limits;
  limits.speed_mps = robot.speed_mps;
  limits.accel_mps2 = robot.max_accel_mps2;
  limits.turn_rate_rad_s = robot.max_turn_rate_rad_s;
  // Turns on the spot reach the full turn rate in half a second.
  limits.turn_accel_rad_s2 = 2.0 * robot.max_turn_rate_rad_s;
  std::optional<double> start_yaw;
  if (robot.start_yaw_given) start_yaw = robot.start_yaw_rad;
  return motion::PathTrajectory(std::move(path), limits, start_yaw);
}

PlanarState Lerp(const PlanarState& a, const PlanarState& b, double alpha) {
  // Yaw is unwrapped along the samples, so linear interpolation is the slerp of the two
  // rotations about z (Interpolate in pose.h) without the quaternion round trip.
  return PlanarState{(1.0 - alpha) * a.position + alpha * b.position,
                     (1.0 - alpha) * a.yaw + alpha * b.yaw,
                     (1.0 - alpha) * a.distance + alpha * b.distance};
}

}  // namespace

struct RobotMotion::Impl {
  std::vector<PlanarState> samples;  // at t = k * kSampleS
  double end_time_s = 0;

  PlanarState StateAt(double t) const {
    const double u = std::max(t, 0.0) / kSampleS;
    const size_t k = static_cast<size_t>(std::floor(u));
    if (k + 1 >= samples.size()) return samples.back();
    return Lerp(samples[k], samples[k + 1], u - static_cast<double>(k));
  }
};

RobotMotion::RobotMotion(const Robot& robot, double duration_s) : impl_(std::make_unique<Impl>()) {
  const std::string where = Where(robot);
  CheckNonNegative(duration_s, "duration", where);
  CheckPositive(robot.speed_mps, "speed", where);
  CheckPositive(robot.max_accel_mps2, "max_accel", where);
  CheckNonNegative(robot.start_delay_s, "start_delay", where);
  std::function<PlanarState(double)> drive;
  double drive_s = 0;
  if (robot.mode == Robot::Mode::kForwardBack) {
    auto forward_back = std::make_shared<ForwardBackDrive>(robot, where);
    drive = [forward_back](double t) { return forward_back->At(t); };
    drive_s = forward_back->Duration();
  } else {
    auto follow = std::make_shared<motion::PathTrajectory>(MakeFollowPath(robot, where));
    drive = [follow](double t) { return follow->At(t); };
    drive_s = follow->Duration();
  }
  impl_->end_time_s = robot.start_delay_s + drive_s;
  const double count = std::ceil(std::max(duration_s, impl_->end_time_s) / kSampleS) + 2;
  if (count > kMaxSamples) {
    throw std::invalid_argument(where + ": the motion is too long to sample (" +
                                std::to_string(impl_->end_time_s) + " s)");
  }
  impl_->samples.resize(static_cast<size_t>(count));
  for (size_t k = 0; k < impl_->samples.size(); ++k) {
    impl_->samples[k] = drive(k * kSampleS - robot.start_delay_s);
  }
}

RobotMotion::~RobotMotion() = default;

Pose3 RobotMotion::PoseAt(double t) const {
  const PlanarState state = impl_->StateAt(t);
  return mmvo::PlanarPose(state.position.x(), state.position.y(), 0.0, state.yaw);
}

double RobotMotion::DistanceAt(double t) const { return impl_->StateAt(t).distance; }

Pose3 RobotMotion::PoseAtDistance(double s) const {
  const std::vector<PlanarState>& samples = impl_->samples;
  // The last sample at or before s; the next one is strictly further along.
  const auto next =
      std::upper_bound(samples.begin(), samples.end(), s,
                       [](double value, const PlanarState& p) { return value < p.distance; });
  PlanarState state = next == samples.begin() ? samples.front() : *(next - 1);
  if (next != samples.begin() && next != samples.end()) {
    const double alpha = (s - state.distance) / (next->distance - state.distance);
    state = Lerp(state, *next, alpha);
  }
  return mmvo::PlanarPose(state.position.x(), state.position.y(), 0.0, state.yaw);
}

double RobotMotion::EndTime() const { return impl_->end_time_s; }

}  // namespace sim
