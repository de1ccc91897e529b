// Movers too slow or too small for the segmentation of one key-frame pair. A box walking ahead
// at 0.1 m/s moves 2 cm between key frames 5 frames apart, a tenth of its points' depth sigma
// at 4 m: no single point tells it from the ground, so the segmentation keeps it in the static
// cluster. Over a longer baseline (the oldest key frame of the window) and summed over the
// points near each other, the offset is plain. The scan tests, for each static point, whether
// it and its 3D neighbours share one offset from the static motion (a local chi-square test
// of a common shift, each point under its own stereo information), groups the points where
// they do, and keeps the groups whose own rigid motion explains them better than the static
// motion by a BIC margin. Ours: the paper's segmentation sees only consecutive key frames.
#pragma once

#include <map>
#include <span>
#include <string>
#include <vector>

#include "mmvo/segmentation/correspondence.h"

namespace mmvo {

struct MotionScanOptions {
  double neighbour_radius_m = 0.5;       // a point's neighbourhood for the shift test: the
                                         // points within this 3D distance [m]
  double neighbour_radius_per_m = 0.05;  // plus this much per metre of the point's depth,
                                         // which stereo knows less well far away [m/m]
  int min_neighbours = 4;                // fewer points in the neighbourhood (itself included): no
                                         // test for it
  double shift_chi2 = 21.1;    // a neighbourhood shares a shift when its test exceeds this
                               // (chi-square, 3 dof, 99.99 %) [chi-square]
  double inlier_chi2 = 16.27;  // the own motion of a group is refitted to the points within this
                               // of its first fit (chi-square, 3 dof, 99.9 %) [chi-square]
  double residual_cap_chi2 = 100;    // points beyond this (wrong matches, fast movers the
                                     // segmentation finds anyway) are left out [chi-square]
  int min_points = 6;                // a group needs this many points
  double max_extent_m = 2.5;         // and must be object-sized: diagonal of its box [m]
  double penalty_per_parameter = 2;  // its own motion must beat the static one by this
                                     // x 6 x ln(points) (2: twice BIC's margin) [chi-square]
  double min_gain_chi2 = 40;         // and by at least this: stereo biases shared by nearby points
                                     // are not a motion [chi-square]
  int grow_rounds = 3;               // rounds of GrowMover (0: movers do not grow)
  double grow_margin_chi2 = 9;       // a static point next to a mover joins it when the mover's
                                     // motion fits it by this much better than the static one
                                     // [chi-square]
  double shed_margin_chi2 = 9;       // a mover's point that the static motion fits (inlier_chi2) by
                                     // this much better than the mover's own is static (ShedStatic;
                                     // 0: none shed) [chi-square]
  std::string Check() const;         // empty when valid
};

struct ScannedMover {
  std::vector<int> members;  // indices into the correspondences
  Pose3 motion;              // its own rigid motion (to = motion * from)
  double gain_chi2 = 0;      // summed capped residual^2 under the static motion minus its own
};

// Whether the points `members` move apart from `static_motion`: their own motion (fitted
// robustly, FitStaticMotion) beats the static motion's by the options' margins. `gain_chi2`
// (optional) receives the margin found.
bool MovesApart(std::span<const Correspondence> correspondences, std::span<const int> members,
                const Pose3& static_motion, const MotionScanOptions& options, Pose3* own_motion,
                double* gain_chi2 = nullptr);

// The points of `candidates` (normally the static ones) that join a mover: within the scan's
// neighbourhood radius of one of its points (`mover_points`, or of a point that joined in an
// earlier round; grow_rounds rounds), within inlier_chi2 of its motion and fitting that motion
// by grow_margin_chi2 better than the static motion. A mover found by a few of its points
// takes the rest of its body this way: over the long baseline each of them shows the motion on
// its own, though its neighbourhood, mixed with the ground's points, fails the shift test.
// Ascending indices.
std::vector<int> GrowMover(std::span<const Correspondence> correspondences,
                           std::span<const int> mover_points, std::span<const int> candidates,
                           const Pose3& mover_motion, const Pose3& static_motion,
                           const MotionScanOptions& options);

// The points of `mover_points` that move with the static world and not with their mover: within
// inlier_chi2 of `static_motion` and fitting it by shed_margin_chi2 better than `mover_motion`
// (none when shed_margin_chi2 is 0). GrowMover's converse: kNN and the window's votes give a
// mover the floor around it and the background at its silhouette, and such points, fixed in the
// ground, hold the mover's own odometry back (a box turning in place before a robot that stands
// still turns less and less). Near a spinning box's axis both motions fit and the point stays.
// Ascending indices.
std::vector<int> ShedStatic(std::span<const Correspondence> correspondences,
                            std::span<const int> mover_points, const Pose3& mover_motion,
                            const Pose3& static_motion, const MotionScanOptions& options);
// The groups of `candidates` (indices into `correspondences`, normally the points labelled
// static) that move apart from `static_motion`, largest first. Throws std::invalid_argument for
// invalid options or an index out of range.
std::vector<ScannedMover> ScanForMovers(std::span<const Correspondence> correspondences,
                                        std::span<const int> candidates, const Pose3& static_motion,
                                        const MotionScanOptions& options);

// The static motion of a long baseline from the points labelled static, robustly: a fit, then
// refits on the points within `inlier_chi2` of it. False when fewer than 3 points fit.
bool FitStaticMotion(std::span<const Correspondence> correspondences,
                     std::span<const int> static_points, double inlier_chi2, Pose3* motion);

}  // namespace mmvo
