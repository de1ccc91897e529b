#include "sim/motion/smooth_path.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "mmvo/io/check_options.h"
#include "sim/motion/profile.h"

namespace sim::motion {
namespace {

constexpr double kMinSegmentM = 1e-6;  // waypoints closer than this are merged
constexpr double kStraightRad = 1e-9;  // corners turning less than this are left sharp

Vec2 Direction(double yaw) { return Vec2(std::cos(yaw), std::sin(yaw)); }

// Integral of the unit tangent (cos, sin)(turn * smoothstep(x)) over [x0, x1], by 3-point
// Gauss-Legendre on `steps` sub-intervals (the heading changes little over each one).
Vec2 IntegrateHeading(double turn, double x0, double x1, int steps) {
  static constexpr double kNode = 0.7745966692414834;  // sqrt(3/5)
  static constexpr double kWeights[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  static constexpr double kNodes[3] = {-kNode, 0.0, kNode};
  const double h = (x1 - x0) / steps;
  Vec2 sum = Vec2::Zero();
  for (int k = 0; k < steps; ++k) {
    const double mid = x0 + (k + 0.5) * h;
    for (int q = 0; q < 3; ++q) {
      sum += kWeights[q] * Direction(turn * Smoothstep(mid + 0.5 * h * kNodes[q]));
    }
  }
  return 0.5 * h * sum;
}

// Shape of a blend of unit length turning by `turn`: the distance from the corner to where it
// starts (tangent) and the distance of its midpoint from the corner (deviation). Both scale
// linearly with the blend's length. The blend is symmetric, so its chord bisects the corner.
struct BlendShape {
  double tangent = 0;
  double deviation = 0;
};

BlendShape ShapeOf(double turn) {
  const Vec2 chord = IntegrateHeading(turn, 0.0, 1.0, 64);
  BlendShape shape;
  shape.tangent = chord.norm() / (2.0 * std::cos(0.5 * turn));
  const Vec2 middle = IntegrateHeading(turn, 0.0, 0.5, 32);
  shape.deviation = (middle - Vec2(shape.tangent, 0.0)).norm();
  return shape;
}

std::vector<Vec2> MergeDuplicates(const std::vector<Vec2>& waypoints) {
  std::vector<Vec2> points;
  for (const Vec2& p : waypoints) {
    if (!p.allFinite()) throw std::invalid_argument("waypoints must be finite");
    if (points.empty() || (p - points.back()).norm() > kMinSegmentM) points.push_back(p);
  }
  return points;
}

}  // namespace

std::string SmoothPath::Options::Check() const {
  if (!(max_deviation_m > 0)) return "max_deviation_m must be positive";
  if (!(max_tangent_m > 0)) return "max_tangent_m must be positive";
  if (!(pivot_above_rad >= 0 && pivot_above_rad <= M_PI))
    return "pivot_above_rad in [0, pi] expected";
  return "";
}

SmoothPath::SmoothPath(const std::vector<Vec2>& waypoints, const Options& options,
                       const std::string& what) {
  mmvo::CheckOptions(options, what + ": smooth path options");
  std::vector<Vec2> points;
  try {
    points = MergeDuplicates(waypoints);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(what + ": " + e.what());
  }
  if (points.size() < 2) {
    throw std::invalid_argument(what + ": the path needs at least two distinct waypoints");
  }
  const size_t n = points.size();
  std::vector<Vec2> dirs(n - 1);
  std::vector<double> lengths(n - 1);
  for (size_t i = 0; i + 1 < n; ++i) {
    lengths[i] = (points[i + 1] - points[i]).norm();
    dirs[i] = (points[i + 1] - points[i]) / lengths[i];
  }
  // Per waypoint: the turn there, and the tangent distance and length of its blend (0 = none).
  std::vector<double> turns(n, 0.0), tangents(n, 0.0), blend_lengths(n, 0.0);
  for (size_t i = 1; i + 1 < n; ++i) {
    const double turn = std::atan2(dirs[i - 1].x() * dirs[i].y() - dirs[i - 1].y() * dirs[i].x(),
                                   dirs[i - 1].dot(dirs[i]));
    turns[i] = turn;
    if (std::abs(turn) < kStraightRad || std::abs(turn) > options.pivot_above_rad) continue;
    const BlendShape shape = ShapeOf(turn);
    // The first and last legs have no other blend to share their length with.
    const double before = i == 1 ? lengths[0] : 0.5 * lengths[i - 1];
    const double after = i + 2 == n ? lengths[i] : 0.5 * lengths[i];
    const double max_tangent = std::min({options.max_tangent_m, before, after});
    double length = max_tangent / shape.tangent;
    if (shape.deviation > 0) length = std::min(length, options.max_deviation_m / shape.deviation);
    blend_lengths[i] = length;
    tangents[i] = shape.tangent * length;
  }
  double yaw = std::atan2(dirs[0].y(), dirs[0].x());
  for (size_t i = 0; i + 1 < n; ++i) {
    AddLine(points[i] + tangents[i] * dirs[i], points[i + 1] - tangents[i + 1] * dirs[i], yaw);
    const size_t corner = i + 1;
    if (corner + 1 >= n) break;
    if (blend_lengths[corner] > 0) {
      AddBlend(points[corner] - tangents[corner] * dirs[i], yaw, turns[corner],
               blend_lengths[corner]);
    } else if (std::abs(turns[corner]) >= kStraightRad) {
      pivots_.push_back(Pivot{length_, yaw, turns[corner]});
    }
    yaw += turns[corner];
  }
}

void SmoothPath::AddLine(const Vec2& start, const Vec2& end, double yaw) {
  const double length = (end - start).norm();
  if (length < 1e-12) return;  // the blends on either side consumed the whole leg
  Piece piece;
  piece.s0 = length_;
  piece.length = length;
  piece.start = start;
  piece.yaw0 = yaw;
  pieces_.push_back(std::move(piece));
  length_ += length;
}

void SmoothPath::AddBlend(const Vec2& start, double yaw0, double turn, double length) {
  Piece piece;
  piece.s0 = length_;
  piece.length = length;
  piece.start = start;
  piece.yaw0 = yaw0;
  piece.turn = turn;
  // Knots in the blend's own frame (x along the incoming leg), rotated into the world below.
  const Eigen::Rotation2Dd world_from_blend(yaw0);
  piece.knots.reserve(kBlendKnots + 1);
  Vec2 local = Vec2::Zero();
  piece.knots.push_back(start);
  for (int k = 0; k < kBlendKnots; ++k) {
    local +=
        length * IntegrateHeading(turn, double(k) / kBlendKnots, double(k + 1) / kBlendKnots, 1);
    piece.knots.push_back(start + world_from_blend * local);
  }
  pieces_.push_back(std::move(piece));
  length_ += length;
}

PathPoint SmoothPath::BlendAt(const Piece& piece, double u) const {
  const double x = std::clamp(u / piece.length, 0.0, 1.0);
  const int k = std::min(static_cast<int>(x * kBlendKnots), kBlendKnots - 1);
  const double xk = double(k) / kBlendKnots;
  const Eigen::Rotation2Dd world_from_blend(piece.yaw0);
  PathPoint point;
  point.position =
      piece.knots[k] + world_from_blend * (piece.length * IntegrateHeading(piece.turn, xk, x, 1));
  point.yaw = piece.yaw0 + piece.turn * Smoothstep(x);
  point.curvature = piece.turn * SmoothstepSlope(x) / piece.length;
  return point;
}

size_t SmoothPath::PieceIndex(double s) const {
  const auto it = std::upper_bound(pieces_.begin(), pieces_.end(), s,
                                   [](double value, const Piece& p) { return value < p.s0; });
  return it == pieces_.begin() ? 0 : static_cast<size_t>(it - pieces_.begin()) - 1;
}

PathPoint SmoothPath::At(double s) const {
  s = std::clamp(s, 0.0, length_);
  const Piece& piece = pieces_[PieceIndex(s)];
  const double u = std::clamp(s - piece.s0, 0.0, piece.length);
  if (piece.turn != 0.0) return BlendAt(piece, u);
  PathPoint point;
  point.position = piece.start + u * Direction(piece.yaw0);
  point.yaw = piece.yaw0;
  return point;
}

double SmoothPath::MaxCurvature(double s0, double s1) const {
  double result = 0.0;
  for (size_t i = PieceIndex(s0); i < pieces_.size() && pieces_[i].s0 <= s1; ++i) {
    const Piece& piece = pieces_[i];
    if (piece.turn == 0.0) continue;
    const double x0 = std::clamp((s0 - piece.s0) / piece.length, 0.0, 1.0);
    const double x1 = std::clamp((s1 - piece.s0) / piece.length, 0.0, 1.0);
    // The curvature of a blend peaks at its middle and falls off monotonically either side.
    const double x = x1 < 0.5 ? x1 : (x0 > 0.5 ? x0 : 0.5);
    result = std::max(result, std::abs(piece.turn) * SmoothstepSlope(x) / piece.length);
  }
  return result;
}

}  // namespace sim::motion
