// Arc-length parametrised 2D polyline (corridor centre lines).
#pragma once

#include <vector>

#include "sim/scenario/scenario.h"

namespace sim {

class Polyline {
 public:
  explicit Polyline(std::vector<Vec2> points);
  double Length() const { return cumulative_.back(); }
  const std::vector<Vec2>& points() const { return points_; }
  // Segment index holding arc length s (clamped to the polyline).
  int SegmentAt(double s) const;
  Vec2 PointAt(double s) const;
  // Unit direction of the segment holding s.
  Vec2 TangentAt(double s) const;
  // Arc length at the start of segment i.
  double SegmentStart(int i) const { return cumulative_[i]; }
  double SegmentLength(int i) const { return cumulative_[i + 1] - cumulative_[i]; }
  int SegmentCount() const { return static_cast<int>(points_.size()) - 1; }
  // Distance from a point to the polyline [m].
  double Distance(const Vec2& p) const;

 private:
  std::vector<Vec2> points_;
  std::vector<double> cumulative_;
};

// Left normal of a direction (rotated +90 degrees).
inline Vec2 LeftNormal(const Vec2& d) { return Vec2(-d.y(), d.x()); }

}  // namespace sim
