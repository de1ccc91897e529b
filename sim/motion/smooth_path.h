// A polyline made smooth for driving: every corner is replaced by a blend whose heading follows a
// smoothstep of arc length, so curvature is continuous (zero where the blend meets the straight
// legs) and the turn rate of anything driving it at a continuous speed has no jumps. Corners too
// sharp to blend (near U-turns) become pivots: zero-length turns on the spot.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "mmvo/geometry/pose.h"

namespace sim::motion {

using mmvo::Vec2;

struct PathPoint {
  Vec2 position = Vec2::Zero();
  double yaw = 0;        // heading of the tangent [rad], unwrapped along the path
  double curvature = 0;  // signed, positive to the left [1/m]
};

// A turn on the spot at arc length s from yaw_in to yaw_in + turn.
struct Pivot {
  double s = 0;
  double yaw_in = 0;
  double turn = 0;  // signed [rad], |turn| <= pi
};

class SmoothPath {
 public:
  struct Options {
    // Largest distance of a blend from the waypoint it rounds [m].
    double max_deviation_m = 0.1;
    // Largest distance from a waypoint to where its blend starts [m].
    double max_tangent_m = std::numeric_limits<double>::infinity();
    // Corners that turn by more than this become pivots [rad], in [0, pi].
    double pivot_above_rad = 0.75 * M_PI;
    std::string Check() const;  // empty when valid
  };

  // Throws std::invalid_argument (prefixed with `what`) unless there are two distinct waypoints
  // and the options pass Check().
  SmoothPath(const std::vector<Vec2>& waypoints, const Options& options, const std::string& what);

  double Length() const { return length_; }
  // The point at arc length s (clamped to [0, Length()]); at a pivot, after the turn.
  PathPoint At(double s) const;
  // Largest |curvature| on [s0, s1].
  double MaxCurvature(double s0, double s1) const;
  const std::vector<Pivot>& pivots() const { return pivots_; }

 private:
  struct Piece {
    double s0 = 0;
    double length = 0;
    Vec2 start = Vec2::Zero();
    double yaw0 = 0;
    double turn = 0;          // 0 for a straight piece
    std::vector<Vec2> knots;  // blend: positions at kBlendKnots + 1 equally spaced arc lengths
  };
  static constexpr int kBlendKnots = 32;

  void AddLine(const Vec2& start, const Vec2& end, double yaw);
  void AddBlend(const Vec2& start, double yaw0, double turn, double length);
  PathPoint BlendAt(const Piece& piece, double u) const;
  size_t PieceIndex(double s) const;

  std::vector<Piece> pieces_;
  std::vector<Pivot> pivots_;
  double length_ = 0;
};

}  // namespace sim::motion
