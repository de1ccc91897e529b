// The movers of a generated scenario (scenario_generator.h): one candidate of a kind, drawn
// where the robot will see it, with a line saying where it goes; the generator keeps it when
// its sweep is clear.
#pragma once

#include <optional>
#include <string>
#include <utility>

#include "sim/generate/corridor_layout.h"
#include "sim/motion/motion.h"
#include "sim/world/polyline.h"

namespace sim {

// Where a candidate mover goes: the robot's path and its legs' widths, the drawn sizes and the
// robot's timing.
struct Site {
  const Layout& layout;
  const Polyline& path;
  const RobotMotion& robot;
  const GenerateOptions& options;
};

// A mover (id, name and texture left to the caller) and what it does, or none when this draw
// does not fit (a leg too short, a corridor too narrow).
using Candidate = std::optional<std::pair<Mover, std::string>>;

// The nth mover of `kind` (0 for the first).
Candidate Draft(MoverKind kind, const Site& site, int nth, Draw& draw);

// Where a pushed physics box is expected to go: at rest until start_s, then sliding along its
// velocity, slowed by friction (mu g) to a stop, turning at its spin rate as long. A cheap
// first test of a candidate; Bullet gives the motion that counts.
class ExpectedSlide : public Motion {
 public:
  explicit ExpectedSlide(const MoverScript& script);
  Pose3 PoseAt(double t) const override;

 private:
  MoverScript script_;
  double decel_ = 1, stop_s_ = 0;  // [m/s^2], [s] after start_s
};

}  // namespace sim
