// One label, one body: the points a mover's label holds that lie apart, in 3D, from its main
// group. The segmentation may put two far, sparse bodies in one cluster (their few points'
// depth noise hides the difference of their motions), and kNN and the window's votes then
// carry the mix on. A rigid body's own points are linked to each other by short gaps; a
// point that no chain of such gaps joins to the label's main group is another body's.
#pragma once

#include <string>
#include <vector>

#include "mmvo/geometry/pose.h"

namespace mmvo {

struct LabelSplitOptions {
  double link_m = 0.5;        // two points of a label are linked when closer than this, at the
                              // camera [m]; 0: no split
  double link_per_m = 0.05;   // plus this per metre of the nearer point's depth: far points are
                              // sparser [m/m]
  int min_points = 3;         // a smaller group stays: a point whose stereo depth is wrong lies
                              // apart from its body, and it is still the body's
  std::string Check() const;  // empty when valid
};

// Per point (camera frame, z the depth), the index of its linked group (single linkage under
// the options' link distance), groups numbered from 0 in order of their first point.
std::vector<int> LinkedGroups(const std::vector<Vec3>& points_cam, const LabelSplitOptions& o);

// The linked groups other than the label's main one, of at least o.min_points points, each as
// ascending point indices, in the order of their first point. The main group holds the most points
// that carried the label before (`held`, per point), then the most points, then comes first: a
// cluster that brings a large group of other points into a label does not take the label from the
// body it followed. Empty when all points are linked or o.link_m is 0.
std::vector<std::vector<int>> DetachedGroups(const std::vector<Vec3>& points_cam,
                                             const std::vector<bool>& held,
                                             const LabelSplitOptions& o);

}  // namespace mmvo
