// Where an object's frame sits on the body (the paper's coordinate conversion, section III-B):
// its odometry tracks the camera against the body's reference frame (the camera at the first
// observation), and the points it accumulates there give the body frame T_init
// (ref_from_object). Two ways:
// - surface_centroid (the paper): the centroid of the occupied cells of a voxel grid over the
//   points, i.e. of the surface seen so far;
// - box_centre (ours): the centre of an upright box fitted to the points on the floor (its
//   heading the one that puts the points closest to its sides), so the
//   origin is the body's centre and not that of the faces seen.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "mmvo/geometry/ground_plane.h"

namespace mmvo {

enum class OriginMethod { kBoxCentre, kSurfaceCentroid };

const std::string& OriginMethodName(OriginMethod method);  // "box_centre", "surface_centroid"
// Throws std::invalid_argument naming the methods for any other name.
OriginMethod ParseOriginMethod(const std::string& name);

struct OriginOptions {
  double voxel_m = 0.05;           // surface_centroid: the voxel grid's cell [m]
  double trim_share = 0.02;        // box_centre: this share of the points at each end of an axis
                                   // is left out of its extent (outliers, depth noise) [share]
  double min_seen_extent_m = 0.2;  // box_centre: a horizontal extent below this is one face seen
                                   // from the front: its depth was never seen [m]
  int min_side_views = 3;          // box_centre: nor was it unless at least this many viewpoints
                           // stood beyond a side face (could see a face spanning it) [views]
  double yaw_step_deg = 1;          // box_centre: the search step of the box's heading [deg]
  double side_tolerance_m = 0.05;   // box_centre: the spread of the points about the box's sides
                                    // when its heading is chosen (depth noise) [m]
  double core_factor = 3;           // points farther (across the floor) from the points' median
                                    // than this many times their median distance to it are
                                    // strays (mislabelled background), left out [ratio]
  double core_min_radius_m = 0.3;   // but points within this of the median always count [m]
  double floor_clearance_m = 0.03;  // box_centre: points this close to the floor are left out
                                    // (floor points taken for the body) [m]
  std::string Check() const;        // empty when valid
};

// The body frame found: ref_from_object, and for box_centre the box.
struct ObjectShape {
  Pose3 ref_from_object = Pose3::Identity();
  Vec3 extent_m = Vec3::Zero();  // box_centre: the box's size along the object's axes [m]
  // box_centre, per horizontal axis (x, y): whether its extent was seen (false: assumed equal to
  // the other horizontal one, the box square); z is always known when the floor is.
  bool seen_x = false, seen_y = false;
  int points = 0;  // points used
};

// The q-quantile (0..1) of `values` (not empty), reordering them partly (nth_element).
double QuantileInPlace(std::vector<double>& values, double q);

// Both methods first keep the points' core: those within max(core_factor x the median distance,
// core_min_radius_m) of the median, measured across `up` (the floor's up, else the camera's).
std::vector<Vec3> CorePoints(const std::vector<Vec3>& points_ref, const Vec3& up,
                             const OriginOptions& options);

// The centroid of the occupied voxels of the core; the object's axes are the reference frame's.
// Throws std::invalid_argument for no points.
ObjectShape SurfaceCentroid(const std::vector<Vec3>& points_ref,
                            const std::optional<GroundPlane>& floor, const OriginOptions& options);

// An upright box (z along the floor's up, its heading the one whose sides the points line) over the
// points, standing on the floor when `floor` (in the reference frame) is given, else spanning
// the points' heights. `viewpoints_ref`: the camera centres the points were seen from (none:
// the reference camera); a face whose depth was never seen (too thin, or no viewpoint could
// see a side) is taken as the near face of a square box, which lies beyond it from the
// viewpoints. Throws std::invalid_argument for no points.
ObjectShape BoxCentre(const std::vector<Vec3>& points_ref, const std::vector<Vec3>& viewpoints_ref,
                      const std::optional<GroundPlane>& floor, const OriginOptions& options);

ObjectShape EstimateOrigin(OriginMethod method, const std::vector<Vec3>& points_ref,
                           const std::vector<Vec3>& viewpoints_ref,
                           const std::optional<GroundPlane>& floor, const OriginOptions& options);

}  // namespace mmvo
