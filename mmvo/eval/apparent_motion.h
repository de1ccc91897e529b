// How far a mover's image moves because the mover moves: the judge's measure of when a mover's
// motion shows in the images, from which `frames_to_detect` counts (docs/metrics.md). A body
// that recedes along the optical axis 7 m away, or stands still in view, is visible but shows
// no motion yet; no method can tell it from the ground then.
#pragma once

#include <string>
#include <vector>

#include "mmvo/geometry/camera.h"
#include "mmvo/io/trajectory.h"

namespace mmvo {

struct ApparentMotionOptions {
  double window_s = 0.5;      // the motion over this much time before each frame counts (0.5 s is
                              // the multi-motion pipeline's long baseline at 30 frames/s) [s]
  double min_px = 1.0;        // a mover's motion shows when it moves a corner of its box by at
                              // least this in u, v or disparity over the window: twice the
                              // features' position noise the segmentation assumes (0.5 px) [px]
  std::string Check() const;  // empty when valid
};

// Per pose of `world_from_cam`: the largest change, over the 8 corners of the mover's box
// (`size_m`, centred on its origin) and in any of u, v and disparity, between where camera i
// sees the corner and where it would see it had the mover stood still since window_s before
// (its pose then). 0 where the mover has no pose at either time (matched to within half a
// frame) or a corner is behind the camera. `world_from_object` must be sorted by time.
std::vector<double> ApparentMotionPx(const Trajectory& world_from_cam,
                                     const Trajectory& world_from_object, const Vec3& size_m,
                                     const StereoRig& rig, double window_s);

}  // namespace mmvo
