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
  double trim_share = 0.01;        // box_centre: this share of the points at each end of an axis
                                   // is left out of its extent (outliers, noise) [share]
  double min_seen_extent_m = 0.2;  // box_centre: a horizontal extent below this is one face seen
                                   // from the front: its depth was never seen [m]
  int min_side_views = 3;          // box_centre: nor was it unless at least this many viewpoints
                           // stood beyond a side face (could see a face spanning it) [views]
  double yaw_step_deg = 1;          // box_centre: the search step of the box's heading [deg]
  double side_tolerance_m = 0.05;   // box_centre: the spread of the points about the box's sides
                                    // when its heading is chosen (depth noise) [m]
  double core_factor = 5;           // points farther (across the floor) from the points' median
                                    // than this many times their median distance to it are
                                    // strays (mislabelled background), left out; a box seen from
                                    // one face has its far corners up to 4.5 times away [ratio]
  double core_min_radius_m = 0.3;   // but points within this of the median always count [m]
  double floor_clearance_m = 0.03;  // box_centre: points this close to the floor are left out
                                    // (floor points taken for the body) [m]
  double face_band_m = 0.2;    // box_centre: a face seen from the front piles its points up within
                               // this along its normal (its depth noise): the pile's median is
                               // the face, not the pile's noisy ends [m]
  double face_share = 0.3;     // box_centre: a pile holding at least this share of the points
                               // of an axis is a face [share]
  double surface_gap_m = 0.1;  // box_centre: outward from a face (or from the median), the points
                               // along an axis end at the first gap wider than this (a body's
                               // surface is contiguous; farther points are strays) [m]
  double stray_share = 0.1;    // box_centre: but only a gap with at most this share of the
                               // side's points beyond it (a sparse body has gaps too) [share]
  std::string Check() const;   // empty when valid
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

// The heading (about up) at which footprint points lie closest to the sides of their box (a
// Gaussian form of the closeness criterion of L-shape fitting, Zhang et al. 2017, with spread
// side_tolerance_m, searched in yaw_step_deg steps): a box shows its faces, so its points line
// its sides.
struct HeadingFit {
  double heading_rad = 0;  // from the footprint's first axis, in [0, pi/2) [rad]
  double fit = 0;          // the points' mean closeness to the sides (1: all on them) [0..1]
};
// Throws std::invalid_argument for no points.
HeadingFit BoxHeading(const std::vector<Vec2>& footprint, const OriginOptions& options);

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
