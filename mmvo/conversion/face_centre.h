// The position of a box's centre, measured in each frame, against the path its odometry
// accumulated. A far body's odometry carries its position along the viewing ray from key frame
// to key frame, each triangulated from a few pixels of disparity, so it drifts by decimetres.
// But each frame's stereo points lie on the faces of a box whose extents and heading are known
// by then: they place its centre anew, without drift, along the normals of the faces they
// show. A smoother of the differences over the frames moves the odometry's poses onto them.
#pragma once

#include <optional>
#include <vector>

#include "mmvo/geometry/ground_plane.h"
#include "mmvo/geometry/pose.h"

namespace mmvo {

using Mat2 = Eigen::Matrix2d;

// One stereo point of a frame, in the ground frame.
struct RayPoint {
  Vec3 point_world = Vec3::Zero();
  double sigma_z_m = 0;  // its standard deviation along the ray from the camera [m]
};

struct CentreMeasureOptions {
  int min_points = 20;            // fewer points give no measurement [count]
  double surface_sigma_m = 0.02;  // a face's points lie this far about its plane besides their
                                  // depth noise (the box is not a perfect box, its extents not
                                  // exact) [m]
  double huber_sigmas = 2;        // a point farther from its face than this many sigmas pulls no
                                  // harder [sigmas]
  double gate_m = 0.3;            // a point farther than this from the predicted box, where its
                                  // depth may be off by two sigmas plus this, is not the box's
                                  // (the body's inliers hold static points where it stands
                                  // still) [m]
};

// A frame's measured centre on the floor, in the floor basis of `FloorBasis` (ground_plane.h).
struct CentreMeasurement {
  Vec2 centre = Vec2::Zero();       // [m]
  Mat2 information = Mat2::Zero();  // its inverse covariance; along a face's normal only
                                    // where one face is seen [1/m^2]
  int points = 0;
};

// The centre of a box with half extents `half_extent` (along its x and y axes) and x axis
// `x_world` (on the floor), whose faces facing `camera_world` carry `points`, starting from
// `predicted` (the odometry's centre, ground frame): each point on the face seen that its ray
// from the camera enters, by weighted least squares along the faces' normals, reweighted
// (Huber). Points off the predicted box (gate_m) are left out. None for too few points.
std::optional<CentreMeasurement> MeasureBoxCentre(const std::vector<RayPoint>& points,
                                                  const Vec3& camera_world, const Vec3& up,
                                                  const Vec3& x_world, const Vec2& half_extent,
                                                  const Vec3& predicted,
                                                  const CentreMeasureOptions& options);

// One frame of a segment: its odometry's centre and, where measured, the faces' one.
struct CentreSample {
  double time_s = 0;
  Vec2 odometry = Vec2::Zero();  // floor coordinates [m]
  std::optional<CentreMeasurement> measured;
  bool jumped = false;  // the odometry may have jumped since the sample before
  // The odometry's own centre is a measurement too, good to this much [m]. Without it, faces
  // seen from one side fix the offset along their normal only, and the slightly different
  // normals of successive frames would fix it across too, by their noise.
  double odometry_sigma_m = 0.05;
};

struct CentreModel {
  double drift_m_per_sqrt_s = 0.05;  // the odometry's centre drifts off the true one as a random
                                     // walk of this [m/sqrt(s)]
  double jump_m = 0.1;               // plus a jump of this before a sample marked so [m]
  double huber_sigmas = 3;           // a measurement farther than this many sigmas (its
                                     // Mahalanobis distance) from the estimate pulls no harder
};

// The offset (true minus odometry centre, floor coordinates) per sample: the batch least
// squares over the measurements' residuals (Huber, by iterated reweighting), the odometry's
// own (no offset, within odometry_sigma_m) and the random walk's steps, so a pose draws on the
// frames before and after it. All zero for a series without a measurement.
std::vector<Vec2> SmoothCentreOffsets(const std::vector<CentreSample>& samples,
                                      const CentreModel& model);

}  // namespace mmvo
