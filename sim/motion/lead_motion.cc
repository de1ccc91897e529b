#include "sim/motion/lead_motion.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "sim/motion/profile.h"

namespace sim::motion {
namespace {

constexpr double kStepS = 1e-3;    // time step of the copied robot distance
constexpr double kGridM = 2e-3;    // arc-length step of the copied robot path
constexpr double kWindowM = 0.25;  // half the chord whose direction is the box's heading
constexpr double kRampS = 1.5;     // ramp-out before end_s (and ramp-in if the robot moves)

double YawOf(const Pose3& pose) { return std::atan2(pose.linear()(1, 0), pose.linear()(0, 0)); }

Vec2 Direction(double yaw) { return Vec2(std::cos(yaw), std::sin(yaw)); }

// Linear interpolation in a table sampled every `step` from 0 (clamped at both ends).
template <typename T>
T Lookup(const std::vector<T>& table, double step, double x) {
  const double u = std::max(x, 0.0) / step;
  const size_t k = static_cast<size_t>(std::floor(u));
  if (k + 1 >= table.size()) return table.back();
  const double alpha = u - static_cast<double>(k);
  return (1.0 - alpha) * table[k] + alpha * table[k + 1];
}

void CheckGaps(const MoverScript& script, const std::string& where) {
  if (!(script.gap_min_m >= 0.0) || !(script.gap_max_m >= script.gap_min_m) ||
      !std::isfinite(script.gap_max_m)) {
    throw std::invalid_argument(where + ": lead needs 0 <= gap_min <= gap_max (finite)");
  }
  if (script.gap_max_m > script.gap_min_m &&
      (!(script.gap_period_s > 0.0) || !std::isfinite(script.gap_period_s))) {
    throw std::invalid_argument(where + ": lead needs a positive, finite gap_period");
  }
}

class LeadBox : public Motion {
 public:
  LeadBox(const Mover& mover, const RobotMotion& robot, const std::string& where)
      : script_(mover.script), centre_z_m_(0.5 * mover.size.z()) {
    CopyRobot(robot, where);
    // The gap starts at its maximum with zero rate, so the box starts at rest if the robot does;
    // if the robot is already moving at start_s, the box needs a ramp to pick up speed.
    const double start = script_.start_s;
    const double robot_speed = (RobotDistance(start + kStepS) - RobotDistance(start)) / kStepS;
    WarpClock::Options clock;
    clock.start_s = start;
    clock.end_s = script_.end_s;
    clock.ramp_in_s = robot_speed > 0.01 ? kRampS : 0.0;
    clock.ramp_out_s = kRampS;
    clock_ = WarpClock(clock);
  }

  Pose3 PoseAt(double t) const override {
    const double robot_t = script_.start_s + clock_.Tau(t);
    const double s = RobotDistance(robot_t) + Gap(robot_t - script_.start_s);
    const Vec2 position = PathPosition(s);
    // Heading along the chord of the path around s rather than the robot's heading at s: the
    // chord turns continuously even where the robot turned on the spot. It is oriented like the
    // robot's base, which only differs from the direction of travel for a reversing robot.
    Vec2 chord = PathPosition(s + kWindowM) - PathPosition(s - kWindowM);
    const double base_yaw = Lookup(yaws_, grid_m_, std::clamp(s, 0.0, length_m_));
    double yaw = base_yaw;
    if (chord.norm() > 1e-9) {
      if (chord.dot(Direction(base_yaw)) < 0.0) chord = -chord;
      yaw = std::atan2(chord.y(), chord.x());
    }
    return mmvo::PlanarPose(position.x(), position.y(), centre_z_m_, yaw);
  }

 private:
  void CopyRobot(const RobotMotion& robot, const std::string& where) {
    const double end_s = robot.EndTime();
    distances_.resize(static_cast<size_t>(std::ceil(end_s / kStepS)) + 2);
    for (size_t k = 0; k < distances_.size(); ++k) distances_[k] = robot.DistanceAt(k * kStepS);
    length_m_ = distances_.back();
    if (!(length_m_ > 1e-6)) throw std::invalid_argument(where + ": lead needs a robot that moves");
    const size_t cells = static_cast<size_t>(std::ceil(length_m_ / kGridM));
    grid_m_ = length_m_ / cells;
    positions_.resize(cells + 1);
    yaws_.resize(cells + 1);
    for (size_t j = 0; j <= cells; ++j) {
      const Pose3 world_from_base = robot.PoseAtDistance(j * grid_m_);
      positions_[j] = world_from_base.translation().head<2>();
      const double yaw = YawOf(world_from_base);
      yaws_[j] = j == 0 ? yaw : yaws_[j - 1] + WrapAngle(yaw - yaws_[j - 1]);  // unwrapped
    }
    const double probe = std::min(0.05, length_m_);
    start_dir_ = Towards(positions_.front(), PathPosition(probe), yaws_.front());
    end_dir_ = Towards(PathPosition(length_m_ - probe), positions_.back(), yaws_.back());
  }

  static Vec2 Towards(const Vec2& from, const Vec2& to, double fallback_yaw) {
    const Vec2 delta = to - from;
    return delta.norm() > 1e-9 ? Vec2(delta.normalized()) : Direction(fallback_yaw);
  }

  double RobotDistance(double t) const { return Lookup(distances_, kStepS, t); }

  double Gap(double tau) const {
    const double middle = 0.5 * (script_.gap_min_m + script_.gap_max_m);
    const double amplitude = 0.5 * (script_.gap_max_m - script_.gap_min_m);
    if (amplitude == 0.0) return middle;
    return middle + amplitude * std::cos(2.0 * M_PI * tau / script_.gap_period_s);
  }

  // The robot's path at arc length s, continued straight beyond both ends (the box may walk on
  // past the robot's goal).
  Vec2 PathPosition(double s) const {
    if (s < 0.0) return positions_.front() + s * start_dir_;
    if (s > length_m_) return positions_.back() + (s - length_m_) * end_dir_;
    return Lookup(positions_, grid_m_, s);
  }

  MoverScript script_;
  double centre_z_m_;
  std::vector<double> distances_;  // robot distance travelled at k * kStepS until it stops
  std::vector<Vec2> positions_;    // robot path at arc lengths j * grid_m_
  std::vector<double> yaws_;       // robot heading there, unwrapped
  double grid_m_ = kGridM;
  double length_m_ = 0;
  Vec2 start_dir_ = Vec2::UnitX();
  Vec2 end_dir_ = Vec2::UnitX();
  WarpClock clock_;
};

}  // namespace

std::unique_ptr<Motion> MakeLeadMotion(const Mover& mover, const RobotMotion& robot,
                                       const std::string& where) {
  CheckGaps(mover.script, where);
  return std::make_unique<LeadBox>(mover, robot, where);
}

}  // namespace sim::motion
