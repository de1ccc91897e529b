#include "sim/dataset/cross_check.h"

#include <algorithm>
#include <cmath>

#include "sim/dataset/simulate.h"
#include "sim/source/frame_source.h"

namespace sim {

ViewAgreement CompareViews(const StereoFrame& embree, const RasterTruth& raster) {
  ViewAgreement a;
  std::vector<double> difference_mm;
  for (int y = 0; y < embree.depth_mm.height; ++y) {
    for (int x = 0; x < embree.depth_mm.width; ++x) {
      const bool ray_hit = embree.depth_mm.at(x, y) > 0, raster_hit = raster.depth_m.at(x, y) > 0;
      if (!ray_hit && !raster_hit) continue;
      ++a.surface_pixels;
      if (!ray_hit || !raster_hit || embree.instance.at(x, y) != raster.instance.at(x, y)) {
        continue;
      }
      ++a.agreeing_pixels;
      a.mover_pixels += raster.instance.at(x, y) != 0;
      difference_mm.push_back(
          std::abs(double(raster.depth_m.at(x, y)) * 1000.0 - embree.depth_mm.at(x, y)));
    }
  }
  if (!difference_mm.empty()) {
    std::nth_element(difference_mm.begin(), difference_mm.begin() + difference_mm.size() / 2,
                     difference_mm.end());
    a.median_depth_difference_mm = difference_mm[difference_mm.size() / 2];
  }
  return a;
}

std::vector<ViewAgreement> CrossCheckScenario(const Scenario& scenario, int views) {
  FrameSource source(scenario, true);
  const mmvo::PinholeCamera camera = source.rig().left;
  std::vector<int> ids;
  for (const Mover& mover : scenario.movers) ids.push_back(mover.id);
  OsmesaView raster(source.world(), ids, camera.width, camera.height);
  std::vector<int> candidates;
  for (int frame = 0; frame < FrameCount(scenario); ++frame) {
    const FrameTruth truth = source.Truth(frame);
    for (const Pose3& world_from_object : truth.world_from_objects) {
      const Vec3 centre = truth.world_from_cam0.inverse() * world_from_object.translation();
      const Vec2 pixel = camera.Project(centre);
      if (centre.z() > 0.5 && pixel.x() > 0 && pixel.x() < camera.width && pixel.y() > 0 &&
          pixel.y() < camera.height) {
        candidates.push_back(frame);
        break;
      }
    }
  }
  if (candidates.empty()) {
    for (int frame = 0; frame < FrameCount(scenario); ++frame) candidates.push_back(frame);
  }
  std::vector<ViewAgreement> result;
  for (int v = 0; v < views; ++v) {
    const int frame = candidates[size_t((v + 0.5) * double(candidates.size()) / views)];
    const FrameTruth truth = source.Truth(frame);
    ViewAgreement a =
        CompareViews(source.Render(frame),
                     raster.Render(camera, truth.world_from_cam0, truth.world_from_objects));
    a.frame = frame;
    result.push_back(a);
  }
  return result;
}

}  // namespace sim
