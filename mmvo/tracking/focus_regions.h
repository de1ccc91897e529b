// Where to look harder for corners in the next frame: the image box of every small object
// label's features (a far mover covers a cell or two of the frame's corner grid and keeps too
// few features to be tracked). Built from the pipeline's own labels of the previous frames;
// the frontend adds corners at a lower threshold inside (DetectFeatures' focus regions).
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

#include "mmvo/frontend/stereo_frame.h"

namespace mmvo {

struct FocusOptions {
  int enabled = 0;                 // 1: small movers' boxes are focus regions; 0: none (off by
                                   // default: docs/tracking.md has its mixed figures)
  int max_features = 60;           // a label with more features than this in a frame needs no
                                   // focus there [count]
  double margin_px = 12;           // the box of its features grows by this on every side: what
                                   // it moves in a frame, and its edge beyond its corners [px]
  double margin_per_frame_px = 8;  // plus this per frame since the label last had features [px]
  int hold_frames = 10;            // a label without features for longer has no region [frames]
  double max_area_px2 = 6000;      // nor one whose features' box is larger than this: a near
                                   // body, or strays [px^2]
  std::string Check() const;       // empty when valid
};

class FocusRegions {
 public:
  // Throws std::invalid_argument for invalid options.
  explicit FocusRegions(const FocusOptions& options);
  // After `frame` is labelled: per feature its label (`labels`), and the live object labels.
  void Update(const StereoFrame& frame, const std::vector<int>& labels, const std::set<int>& live,
              int width, int height);
  // The regions for the frame after the last Update, one per small live label, in label order.
  std::vector<PixelRect> Regions() const;

 private:
  struct Seen {
    double u0, v0, u1, v1;  // the box of the label's features [px]
    int frame;              // the frame that showed them
  };
  FocusOptions options_;
  std::map<int, Seen> seen_;  // per small live label, where it was last seen
  int frame_ = -1, width_ = 0, height_ = 0;
};

}  // namespace mmvo
