// Segmentation quality of the per-feature motion labels against the ground-truth instance ids
// under the features (docs/metrics.md, section 'Segmentation').
#pragma once

#include <map>
#include <set>
#include <vector>

#include "mmvo/io/estimate_folder.h"
#include "mmvo/io/image.h"

namespace mmvo {

// One frame: each kept feature's estimated label and ground-truth instance (0 = static), and the
// movers visible in the frame (any instance pixel).
struct LabelledFrame {
  int frame = 0;
  std::vector<int> labels;
  std::vector<int> instances;
  std::set<int> visible;
  std::set<int> moving;         // movers whose motion shows in the images (ApparentMotionPx, judged
                                // by the caller): frames_to_detect counts from the first frame a
                                // mover is both visible and moving
  std::vector<int> unlabelled;  // instances under the features left without a label (-1)
};

// Looks up the instance under each feature; features outside the image or on an instance
// boundary (a different id within one pixel) are left out: their truth is ambiguous. Features
// labelled -1 (no label) are kept apart: a label that is not given is not matched to a mover
// nor counted as a false object, their share is reported, and a mover whose features all lack
// a label is missed.
LabelledFrame AttachInstances(int frame, const std::vector<LabelledFeature>& features,
                              const Image16& instance);

struct SegmentationMetrics {
  // Over the sequence: Hungarian matching of labels to instances (0 included) on their
  // co-occurrence; label -> instance for labels matched with a positive overlap.
  std::map<int, int> instance_of_label;
  int false_objects = 0;   // non-zero labels matched to nothing (the static label excepted)
  int missed_objects = 0;  // movers seen in the features but matched to no label
  // Per frame: matched again by Hungarian on that frame's co-occurrence; the share of features
  // whose (label, instance) is not a matched pair, over all features of the sequence.
  double misclassification = 0;
  int id_switches = 0;  // CLEAR-MOT: a mover's per-frame label differs from its last one
  // Per mover: frames from the first frame it is visible while its motion shows (`moving`) to
  // the first frame a non-zero label is matched to it; 0 when a label was matched earlier (a
  // mover known by its look); from its first visibility when its motion never shows while it
  // is visible; -1 = never detected.
  std::map<int, int> frames_to_detect;
  // The same from its first visibility, moving or not.
  std::map<int, int> frames_to_detect_from_visible;
  int features = 0;    // features evaluated (with a label)
  int unlabelled = 0;  // features left without a label (-1), off instance boundaries
  double UnlabelledShare() const {
    return features + unlabelled > 0 ? double(unlabelled) / (features + unlabelled) : 0;
  }
};

SegmentationMetrics EvaluateSegmentation(const std::vector<LabelledFrame>& frames);

}  // namespace mmvo
