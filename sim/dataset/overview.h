// Bird's-eye overview pictures of a scenario, drawn with OSMesa for reports and docs: the floor
// (light grey) inside its walls (dark outline), the robot's path (blue) with its footprint at
// a few times (the first one green), and each mover's path and box at a few times, each mover
// in its own colour. North (+y) is up, +x to the right.
#pragma once

#include <string>

#include "mmvo/io/image.h"
#include "sim/scenario/scenario.h"
#include "sim/source/frame_source.h"

namespace sim {

struct OverviewOptions {
  double pixels_per_m = 40;   // scale [px/m]
  double margin_m = 1.0;      // around the floor outline [m]
  int snapshots = 6;          // robot footprints and mover boxes drawn at this many times
  int max_side_px = 4096;     // the scale shrinks to keep both sides within this [px]
  std::string Check() const;  // empty when valid
};

// Draws the whole scenario (every frame's poses). Throws ScenarioError for a scenario whose
// geometry is invalid, std::runtime_error when OSMesa fails.
mmvo::ImageRgb RenderOverview(const Scenario& scenario, const OverviewOptions& options = {});
// The same from a FrameSource already built for `scenario` (no second world build or physics
// run).
mmvo::ImageRgb RenderOverview(const Scenario& scenario, const FrameSource& source,
                              const OverviewOptions& options = {});

}  // namespace sim
