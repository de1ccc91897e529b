// The heading of a box's faces, measured in each frame, against the turn its odometry
// accumulated. A body's odometry carries its turn about up from frame to frame, and the yaw of
// a face seen from the front is weak (depth differences across it alone carry it), so that
// turn drifts by degrees. But the stereo points of each frame, in the ground frame, line the
// box's sides: their heading (box_centre's L-shape fit, up to a quarter turn) has no drift.
// A smoother of their differences over the frames turns the odometry's poses onto it.
#pragma once

#include <optional>
#include <vector>

#include "mmvo/conversion/object_origin.h"

namespace mmvo {

// One frame's faces, in the ground frame.
struct FaceHeading {
  Vec3 direction_world = Vec3::UnitX();  // along one pair of the box's sides, on the floor
  Vec3 centroid_world = Vec3::Zero();    // of the frame's points
  double fit = 0;                        // BoxHeading's fit [0..1]
  int points = 0;
  // The heading's standard deviation: a face's heading rests on depth differences across it,
  // sigma_z / (sqrt(points) x their spread along the floor about the centroid) [rad].
  double sigma_rad = 0;
};

// The faces of the points (ground frame) about `up` (unit), whose depths have the median
// standard deviation `sigma_z_m`; none for fewer than `min_points` or a fit below `min_fit`
// (the points do not line a box's sides).
std::optional<FaceHeading> MeasureFaceHeading(const std::vector<Vec3>& points_world,
                                              double sigma_z_m, const Vec3& up,
                                              const OriginOptions& options, int min_points,
                                              double min_fit);

// The turn about `up` that brings the body's x axis (of world_R_object, projected on the floor)
// onto the faces' direction, up to a quarter turn: in [-pi/4, pi/4) [rad].
double HeadingOffset(const Mat3& world_R_object, const FaceHeading& faces, const Vec3& up);

// `angle` wrapped to [-pi/4, pi/4): a box's heading is known up to a quarter turn [rad].
double WrapQuarter(double angle);

// `angle` plus the multiple of a quarter turn that brings it nearest `reference` [rad]: a
// sequence of offsets is continued past a quarter turn's ambiguity.
double NearestQuarter(double angle, double reference);

// A series of offsets continued past a quarter turn's ambiguity, one at a time: each is
// brought by a multiple of a quarter turn nearest the median of the last kWindow continued
// ones. With the last offset alone as the reference, one stray offset near an eighth of a turn
// flips every offset after it by a quarter turn; the median follows a drift of the odometry
// and ignores a stray.
class QuarterContinuation {
 public:
  static constexpr size_t kWindow = 5;
  // `angle` continued (the first is kept as it is) [rad].
  double Continue(double angle);

 private:
  std::vector<double> recent_;  // the last kWindow continued offsets, oldest first
};

// One frame's offset: its time, and the offset with its standard deviation where measured.
struct OffsetSample {
  double time_s = 0;
  std::optional<double> offset_rad;
  double sigma_rad = 0;
  bool jumped = false;          // the offset may have jumped since the sample before
  double odometry_yaw_rad = 0;  // the pose's turn about up before the offset (unwrapped) [rad]
};

// How the offset and the body's turn behave.
struct OffsetModel {
  double drift_rad_per_sqrt_s = 0;     // the offset is a random walk of this [rad/sqrt(s)]
  double jump_rad = 0;                 // plus a jump of this before each sample marked so [rad]
  double huber_sigmas = 3;             // an offset farther than this from the estimate pulls no
                                       // harder than one at the bound [sigmas]
  double cauchy_sigmas = 0;            // offline: an offset r sigmas from the estimate weighs
                                       // 1 / (1 + (r / this)^2) instead (Cauchy), so that a stray
                                       // pulls less the farther it is (0: Huber as online) [sigmas]
  double step_huber_sigmas = 0;        // offline: a step of the walk farther than this from none
                                       // costs no more than linearly (0: quadratic) [sigmas]
  double turn_accel_rad_s2 = 0;        // offline: the body's turn rate changes by about this much
                                       // per second (0: no such term) [rad/s^2]
  double turn_accel_huber_sigmas = 0;  // offline: a change of the turn rate beyond this many
                                       // sigmas costs linearly: a body holds its turn rate, and
                                       // now and then turns a corner (0: quadratic) [sigmas]
};

// The offset per sample, seen through the samples' noisy offsets. Offline, the batch solution:
// least squares over the faces' residuals (Huber or Cauchy, by iterated reweighting), the random
// walk's steps and, where turn_accel_rad_s2 > 0, the changes of the body's turn rate (the
// odometry's turn plus the offset); so a pose draws on the frames before and after it, and the
// first pose of a segment on the smooth turn of the next ones. Online, the Kalman filter of the
// random walk (causal). None before the first offset (online) or for a series without one.
std::vector<std::optional<double>> SmoothOffsets(const std::vector<OffsetSample>& samples,
                                                 const OffsetModel& model, bool online);

// `pose` turned by `angle_rad` about the axis `up` through `pivot` (ground frame).
Pose3 TurnAbout(const Pose3& pose, const Vec3& up, double angle_rad, const Vec3& pivot);

}  // namespace mmvo
