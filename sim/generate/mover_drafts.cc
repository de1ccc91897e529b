#include "sim/generate/mover_drafts.h"

#include <algorithm>
#include <cmath>

namespace sim {
namespace {

constexpr double kDeg = M_PI / 180;
constexpr double kRobotHalfWidthM = 0.2;

double TimeAtDistance(const RobotMotion& robot, double s) {
  double lo = 0, hi = robot.EndTime();
  if (robot.DistanceAt(hi) <= s) return hi;
  for (int i = 0; i < 60; ++i) {
    const double mid = (lo + hi) / 2;
    (robot.DistanceAt(mid) < s ? lo : hi) = mid;
  }
  return hi;
}

// Draws are sequenced (braced lists, one draw per statement elsewhere): the order of function
// arguments is the compiler's, and the same seed must give the same bytes from every build.

// A point of the path at arc length s, its heading and its leg's width.
struct PathPoint {
  Vec2 point, along, left;
  double width = 0;
  int leg = 0;
};

PathPoint AtArc(const Site& site, double s) {
  PathPoint p;
  p.leg = site.path.SegmentAt(s);
  p.point = site.path.PointAt(s);
  p.along = site.path.TangentAt(s);
  p.left = LeftNormal(p.along);
  p.width = site.layout.width[size_t(p.leg)];
  return p;
}

// An arc length on the path at least `margin` from its leg's ends and `ahead` past the start.
std::optional<double> ArcOnALeg(const Site& site, double margin, double ahead, Draw& draw) {
  const int leg = draw.Index(size_t(site.path.SegmentCount()));
  const double lo = site.path.SegmentStart(leg) + std::max(margin, leg == 0 ? ahead : 0.0);
  const double hi = site.path.SegmentStart(leg) + site.path.SegmentLength(leg) - margin;
  if (!(hi > lo)) return std::nullopt;
  return draw.Uniform(lo, hi);
}

// The outermost lane beside the robot for a box of half width `half` (from the centre line,
// on `side`), or none when the box and the robot do not fit side by side.
std::optional<double> SideLane(const PathPoint& p, double half, const GenerateOptions& o) {
  const double lane = p.width / 2 - o.clearance_m - half - 0.05;
  if (lane - half < kRobotHalfWidthM + 2 * o.clearance_m) return std::nullopt;
  return lane;
}

// A point of a random leg (ArcOnALeg) and its arc length.
std::optional<std::pair<double, PathPoint>> SpotOnALeg(const Site& site, double margin,
                                                       double ahead, Draw& draw) {
  const auto s = ArcOnALeg(site, margin, ahead, draw);
  if (!s) return std::nullopt;
  return std::make_pair(*s, AtArc(site, *s));
}

Candidate Lead(const Site& site, int nth, Draw& draw) {
  Mover m;
  m.size = Vec3{draw.Uniform(0.5, 0.8), draw.Uniform(0.6, 1.0), draw.Uniform(1.2, 1.8)};
  m.script.type = MoverScript::Type::kLead;
  const double stagger = 3.5 * nth;  // leads after the first walk farther ahead
  m.script.gap_min_m = draw.Uniform(1.2, 2.0) + stagger;
  m.script.gap_max_m = draw.Uniform(3.0, 4.5) + stagger;
  m.script.gap_period_s = draw.Uniform(14, 22);
  return std::make_pair(m, Format("walks the robot's path %.1f-%.1f m ahead of it",
                                  m.script.gap_min_m, m.script.gap_max_m));
}

Candidate Crossing(const Site& site, Draw& draw) {
  const auto spot = SpotOnALeg(site, 1.5, 5, draw);
  if (!spot) return std::nullopt;
  const auto& [s, p] = *spot;
  Mover m;
  m.size = Vec3{draw.Uniform(0.4, 0.7), draw.Uniform(0.3, 0.6), draw.Uniform(0.5, 1.5)};
  const double reach = p.width / 2 - site.options.clearance_m - m.size.x() / 2 - 0.05;
  if (reach <= 0) return std::nullopt;
  const int side = draw.Coin() ? 1 : -1;
  m.script.type = MoverScript::Type::kPath;
  m.script.waypoints = {p.point + side * reach * p.left, p.point - side * reach * p.left};
  m.script.speed_mps = draw.Uniform(0.4, 0.9);
  // Done crossing 0.5-3 s before the robot reaches it, so the robot sees it go by.
  const double crossing_s = 2 * reach / m.script.speed_mps + 2.0;
  const double arrive_s = TimeAtDistance(site.robot, s - 1.5);
  m.script.start_s = std::max(0.0, arrive_s - crossing_s - draw.Uniform(0.5, 3.0));
  return std::make_pair(
      m, Format("crosses the corridor at %.1f m of the path, %.2f m/s", s, m.script.speed_mps));
}

// A box on the lane beside the robot along one leg of at least 6 m: its size, the leg's start
// and length on the path, and its lane's offset from the centre line.
struct LaneBox {
  Mover mover;
  int leg = 0;
  double start = 0, length = 0;
  Vec2 offset = Vec2::Zero();
};

std::optional<LaneBox> DrawLaneBox(const Site& site, Draw& draw) {
  LaneBox b;
  b.leg = draw.Index(size_t(site.path.SegmentCount()));
  b.start = site.path.SegmentStart(b.leg);
  b.length = site.path.SegmentLength(b.leg);
  if (b.length < 6) return std::nullopt;
  b.mover.size = Vec3{draw.Uniform(0.4, 0.8), draw.Uniform(0.3, 0.5), draw.Uniform(0.6, 1.6)};
  const PathPoint p = AtArc(site, b.start + b.length / 2);
  const auto lane = SideLane(p, b.mover.size.y() / 2, site.options);
  if (!lane) return std::nullopt;
  b.offset = (draw.Coin() ? 1 : -1) * *lane * p.left;
  return b;
}

Candidate Oncoming(const Site& site, Draw& draw) {
  const auto box = DrawLaneBox(site, draw);
  if (!box) return std::nullopt;
  Mover m = box->mover;
  const double start = box->start, length = box->length;
  const Vec2 offset = box->offset;
  const int leg = box->leg;
  const double far = start + length - m.size.x() / 2 - 0.3, near = start + 1.0;
  m.script.type = MoverScript::Type::kPath;
  m.script.waypoints = {site.path.PointAt(far) + offset, site.path.PointAt(near) + offset};
  m.script.speed_mps = draw.Uniform(0.3, 0.8);
  m.script.start_s = TimeAtDistance(site.robot, std::max(0.0, start - 2)) + draw.Uniform(0, 3);
  return std::make_pair(m, Format("comes down leg %.0f towards the robot, %.2f m/s",
                                  double(leg + 1), m.script.speed_mps));
}

Candidate Square(const Site& site, Draw& draw) {
  if (!site.layout.hall) return std::nullopt;
  const OpenArea& hall = *site.layout.hall;
  const Vec2 along(std::cos(hall.yaw_rad), std::sin(hall.yaw_rad));
  const Vec2 edge = hall.centre - along * (hall.size.x() / 2);
  Mover m;
  const double edge_m = draw.Uniform(0.4, 0.7);
  m.size = Vec3(edge_m, edge_m, draw.Uniform(0.6, 1.2));
  m.script.type = MoverScript::Type::kSquare;
  m.script.side_m = draw.Uniform(1.2, 2.2);
  m.script.corner_radius_m = draw.Uniform(0.2, 0.4);
  m.script.speed_mps = draw.Uniform(0.3, 0.6);
  const double ahead = kIntoHallM + m.script.side_m / 2 + draw.Uniform(1.0, 3.0);
  const double across = draw.Uniform(-hall.size.y() / 2 + 1.5, hall.size.y() / 2 - 1.5);
  m.script.centre = edge + ahead * along + across * LeftNormal(along);
  m.script.start_s = draw.Uniform(0, 3);
  return std::make_pair(m, Format("goes round a %.1f m square track in the hall, %.2f m/s",
                                  m.script.side_m, m.script.speed_mps));
}

Candidate Rotate(const Site& site, Draw& draw) {
  const auto spot = SpotOnALeg(site, 1.5, 4, draw);
  if (!spot) return std::nullopt;
  const auto& [s, p] = *spot;
  // A box spinning beside the robot's lane sweeps the circle of its half diagonal.
  const double most = (p.width / 2 - kRobotHalfWidthM - 2 * site.options.clearance_m - 0.05) / 2;
  if (most < 0.2) return std::nullopt;
  const double radius = draw.Uniform(0.2, std::min(most, 0.5));
  const double aspect = draw.Uniform(0.5, 1.0);  // y over x
  Mover m;
  const double x = 2 * radius / std::sqrt(1 + aspect * aspect);
  m.size = Vec3(x, aspect * x, draw.Uniform(0.5, 1.3));
  const double lane = p.width / 2 - site.options.clearance_m - radius - 0.02;
  m.script.type = MoverScript::Type::kRotate;
  m.script.centre = p.point + (draw.Coin() ? 1 : -1) * lane * p.left;
  const int spin_sign = draw.Coin() ? 1 : -1;
  m.script.yaw_rate_rad_s = spin_sign * draw.Uniform(15, 40) * kDeg;
  m.script.start_yaw_rad = draw.Uniform(-M_PI, M_PI);
  m.script.start_s = draw.Uniform(0, 2);
  return std::make_pair(m, Format("spins in place beside the path at %.1f m, %.0f deg/s", s,
                                  m.script.yaw_rate_rad_s / kDeg));
}

Candidate StopAndGo(const Site& site, Draw& draw) {
  const auto box = DrawLaneBox(site, draw);
  if (!box) return std::nullopt;
  Mover m = box->mover;
  const double start = box->start, length = box->length;
  const Vec2 offset = box->offset;
  const int leg = box->leg;
  const double from = start + draw.Uniform(2, 4), to = start + length - m.size.x() / 2 - 0.3;
  m.script.type = MoverScript::Type::kStopGo;
  m.script.waypoints = {site.path.PointAt(from) + offset, site.path.PointAt(to) + offset};
  m.script.speed_mps = draw.Uniform(0.3, 0.7);
  m.script.go_s = draw.Uniform(1.5, 3);
  m.script.stop_s = draw.Uniform(1, 2.5);
  // It sets off as the robot comes within 2-4 m behind it.
  m.script.start_s = TimeAtDistance(site.robot, std::max(0.0, from - draw.Uniform(2, 4)));
  return std::make_pair(m, Format("goes and stops along leg %.0f ahead of the robot, %.2f m/s",
                                  double(leg + 1), m.script.speed_mps));
}

Candidate Physics(const Site& site, Draw& draw) {
  const auto spot = SpotOnALeg(site, 2.5, 5, draw);
  if (!spot) return std::nullopt;
  const auto& [s, p] = *spot;
  Mover m;
  const double edge = draw.Uniform(0.3, 0.5);
  // Not taller than wide: with friction below its width over its height it slides, not tips.
  m.size = Vec3{edge, edge * draw.Uniform(0.7, 1.0), edge * draw.Uniform(0.6, 1.0)};
  // Beside the robot's lane however it turns (its half diagonal), with a margin for settling.
  const auto lane = SideLane(p, m.size.head<2>().norm() / 2 + 0.05, site.options);
  if (!lane) return std::nullopt;
  m.script.type = MoverScript::Type::kPhysics;
  m.script.centre = p.point + (draw.Coin() ? 1 : -1) * *lane * p.left;
  m.script.start_yaw_rad = draw.Uniform(-M_PI, M_PI);
  m.script.friction = draw.Uniform(0.2, 0.4);
  m.script.mass_kg = draw.Uniform(10, 30);
  // Pushed along the corridor, away from the robot or towards it, to slide 0.5-1.5 m
  // (v^2 = 2 mu g d), spinning.
  const double slide = draw.Uniform(0.5, 1.5);
  const double speed = std::sqrt(2 * m.script.friction * 9.81 * slide);
  m.script.velocity = (draw.Coin() ? 1 : -1) * speed * p.along;
  m.script.spin_rad_s = draw.Uniform(-60, 60) * kDeg;
  m.script.start_s = TimeAtDistance(site.robot, std::max(0.0, s - draw.Uniform(3, 5)));
  return std::make_pair(
      m, Format("a loose box pushed along the corridor at %.1f m, %.1f m/s", s, speed));
}

}  // namespace

Candidate Draft(MoverKind kind, const Site& site, int nth, Draw& draw) {
  switch (kind) {
    case MoverKind::kLead:
      return Lead(site, nth, draw);
    case MoverKind::kCrossing:
      return Crossing(site, draw);
    case MoverKind::kOncoming:
      return Oncoming(site, draw);
    case MoverKind::kSquare:
      return Square(site, draw);
    case MoverKind::kRotate:
      return Rotate(site, draw);
    case MoverKind::kStopAndGo:
      return StopAndGo(site, draw);
    case MoverKind::kPhysics:
      return Physics(site, draw);
  }
  return std::nullopt;
}

ExpectedSlide::ExpectedSlide(const MoverScript& script) : script_(script) {
  decel_ = script.friction * 9.81;
  stop_s_ = decel_ > 0 ? script.velocity.norm() / decel_ : 0;
}

Pose3 ExpectedSlide::PoseAt(double t) const {
  const double tau = std::clamp(t - script_.start_s, 0.0, stop_s_);
  const double v0 = script_.velocity.norm();
  const double along = v0 * tau - decel_ * tau * tau / 2;
  const Vec2 direction = v0 > 0 ? Vec2(script_.velocity / v0) : Vec2(Vec2::Zero());
  const Vec2 at = script_.centre + direction * along;
  Pose3 pose = Pose3::Identity();
  pose.linear() =
      Eigen::AngleAxisd(script_.start_yaw_rad + script_.spin_rad_s * tau, Vec3::UnitZ()).matrix();
  pose.translation() = Vec3(at.x(), at.y(), 0);
  return pose;
}

}  // namespace sim
