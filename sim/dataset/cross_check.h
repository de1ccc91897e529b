// Embree against OSMesa: how far the ray caster's ground truth (z-depth, instance ids) and an
// independent rasterisation of the same world and camera agree.
#pragma once

#include <string>
#include <vector>

#include "sim/raster/osmesa_view.h"
#include "sim/render/stereo_renderer.h"
#include "sim/scenario/scenario.h"

namespace sim {

struct ViewAgreement {
  int frame = 0;
  int surface_pixels = 0;                 // a surface in either view
  int agreeing_pixels = 0;                // a surface in both, with the same instance id
  int mover_pixels = 0;                   // agreeing pixels on a mover
  double median_depth_difference_mm = 0;  // over the agreeing pixels
  double AgreeingShare() const {
    return surface_pixels ? double(agreeing_pixels) / surface_pixels : 1.0;
  }
};

// Compares the left-camera ground truth of one frame (depth in mm, rounded) with the
// rasterised view of the same frame.
ViewAgreement CompareViews(const StereoFrame& embree, const RasterTruth& raster);

// Renders `views` frames with both renderers and compares them: frames spread evenly over those
// where a mover's centre is in front of the camera and inside the image (over all frames when
// there is none).
std::vector<ViewAgreement> CrossCheckScenario(const Scenario& scenario, int views);

}  // namespace sim
