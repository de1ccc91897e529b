// Known-answer cases for the segmentation metrics.
#include "mmvo/eval/segmentation_metrics.h"

#include <gtest/gtest.h>

namespace mmvo {
namespace {

// 20 frames of 100 features: 60 static, 25 on mover 1, 15 on mover 2, all visible; labels are
// the instance ids renamed by `rename` (instance -> label).
std::vector<LabelledFrame> Frames(const std::map<int, int>& rename) {
  std::vector<LabelledFrame> frames;
  for (int f = 0; f < 20; ++f) {
    LabelledFrame frame;
    frame.frame = f;
    frame.visible = {1, 2};
    for (int k = 0; k < 100; ++k) {
      const int id = k < 60 ? 0 : (k < 85 ? 1 : 2);
      frame.instances.push_back(id);
      frame.labels.push_back(rename.at(id));
    }
    frames.push_back(frame);
  }
  return frames;
}

const std::map<int, int> kRename = {{0, 5}, {1, 7}, {2, 3}};

TEST(Segmentation, PermutedLabelsAreMatchedWithoutError) {
  const SegmentationMetrics m = EvaluateSegmentation(Frames(kRename));
  EXPECT_EQ(m.instance_of_label, (std::map<int, int>{{3, 2}, {5, 0}, {7, 1}}));
  EXPECT_DOUBLE_EQ(m.misclassification, 0.0);
  EXPECT_EQ(m.false_objects, 0);
  EXPECT_EQ(m.missed_objects, 0);
  EXPECT_EQ(m.id_switches, 0);
  EXPECT_EQ(m.frames_to_detect.at(1), 0);
  EXPECT_EQ(m.features, 2000);
}

TEST(Segmentation, FivePercentCorruptedLabelsGiveFivePercent) {
  std::vector<LabelledFrame> frames = Frames(kRename);
  for (auto& f : frames) {
    for (size_t k = 0; k < f.labels.size(); k += 20) f.labels[k] = f.labels[k] == 5 ? 7 : 5;
  }
  const SegmentationMetrics m = EvaluateSegmentation(frames);
  EXPECT_NEAR(m.misclassification, 0.05, 1e-12);
  EXPECT_EQ(m.instance_of_label, (std::map<int, int>{{3, 2}, {5, 0}, {7, 1}}));
}

TEST(Segmentation, ALabelChangeIsOneIdSwitchAndOneFalseObject) {
  std::vector<LabelledFrame> frames = Frames(kRename);
  for (int f = 10; f < 20; ++f) {
    for (int& label : frames[f].labels) label = label == 7 ? 8 : label;
  }
  const SegmentationMetrics m = EvaluateSegmentation(frames);
  EXPECT_EQ(m.id_switches, 1);
  EXPECT_EQ(m.false_objects, 1) << "labels 7 and 8 cannot both be mover 1 over the sequence";
  EXPECT_DOUBLE_EQ(m.misclassification, 0.0) << "per frame, either label matches mover 1";
}

TEST(Segmentation, FramesToDetectCountFromFirstVisibility) {
  std::vector<LabelledFrame> frames = Frames(kRename);
  for (int f = 0; f < 20; ++f) {
    if (f < 3) frames[f].visible = {2};
    if (f < 8) {  // mover 1 visible from frame 3, but labelled static until frame 8
      for (size_t k = 60; k < 85; ++k) frames[f].labels[k] = 5;
    }
  }
  const SegmentationMetrics m = EvaluateSegmentation(frames);
  EXPECT_EQ(m.frames_to_detect.at(1), 5);
  EXPECT_EQ(m.frames_to_detect.at(2), 0);
}

TEST(Segmentation, FramesToDetectCountFromWhenTheMotionShows) {
  std::vector<LabelledFrame> frames = Frames(kRename);
  for (int f = 0; f < 20; ++f) {
    if (f >= 6) frames[f].moving = {1};  // mover 1 visible from frame 0, its motion shows at 6
    if (f >= 2) frames[f].moving.insert(2);
    if (f < 10) {  // mover 1 labelled static until frame 10
      for (size_t k = 60; k < 85; ++k) frames[f].labels[k] = 5;
    }
  }
  const SegmentationMetrics m = EvaluateSegmentation(frames);
  EXPECT_EQ(m.frames_to_detect.at(1), 4);
  EXPECT_EQ(m.frames_to_detect_from_visible.at(1), 10);
  EXPECT_EQ(m.frames_to_detect.at(2), 0) << "labelled before its motion showed: no delay";
  EXPECT_EQ(m.frames_to_detect_from_visible.at(2), 0);
}

TEST(Segmentation, AMoverNeverDetectedIsMinusOneBothWays) {
  std::vector<LabelledFrame> frames = Frames(kRename);
  for (auto& f : frames) {
    f.moving = {1, 2};
    for (size_t k = 60; k < 85; ++k) f.labels[k] = 5;
  }
  const SegmentationMetrics m = EvaluateSegmentation(frames);
  EXPECT_EQ(m.frames_to_detect.at(1), -1);
  EXPECT_EQ(m.frames_to_detect_from_visible.at(1), -1);
}

TEST(Segmentation, BoundaryFeaturesAreLeftOut) {
  Image16 instance(10, 10, 0);
  for (int y = 0; y < 10; ++y) {
    for (int x = 5; x < 10; ++x) instance.at(x, y) = 4;
  }
  const LabelledFrame f =
      AttachInstances(0, {{2.5, 5.5, 0}, {4.5, 5.5, 1}, {5.5, 5.5, 1}, {7.5, 5.5, 1}}, instance);
  EXPECT_EQ(f.instances, (std::vector<int>{0, 4}));  // x = 4 and 5 touch the boundary
  EXPECT_EQ(f.visible, (std::set<int>{4}));
}

// A feature labelled -1 carries no label: it is counted apart, never matched to a mover, never
// a false object, and leaves the figures of the labelled features as they are.
TEST(Segmentation, UnlabelledFeaturesAreCountedApart) {
  Image16 instance(10, 10, 0);
  for (int y = 0; y < 10; ++y) {
    for (int x = 6; x < 10; ++x) instance.at(x, y) = 4;
  }
  const LabelledFrame f = AttachInstances(
      0, {{2.5, 5.5, 0}, {3.5, 5.5, -1}, {7.5, 5.5, 1}, {8.5, 2.5, -1}, {8.5, 7.5, -1}}, instance);
  EXPECT_EQ(f.labels, (std::vector<int>{0, 1}));
  EXPECT_EQ(f.unlabelled, (std::vector<int>{0, 4, 4}));
  std::vector<LabelledFrame> frames = Frames(kRename);
  for (LabelledFrame& frame : frames) {
    // Mover 2's features lose their label in every frame: the mover is missed, and nothing of
    // it is misclassified or false.
    for (size_t k = 0; k < frame.labels.size(); ++k) {
      if (frame.instances[k] == 2) frame.unlabelled.push_back(2);
    }
    std::vector<int> labels, instances;
    for (size_t k = 0; k < frame.labels.size(); ++k) {
      if (frame.instances[k] == 2) continue;
      labels.push_back(frame.labels[k]);
      instances.push_back(frame.instances[k]);
    }
    frame.labels = labels, frame.instances = instances;
  }
  const SegmentationMetrics m = EvaluateSegmentation(frames);
  EXPECT_DOUBLE_EQ(m.misclassification, 0.0);
  EXPECT_EQ(m.false_objects, 0);
  EXPECT_EQ(m.missed_objects, 1) << "mover 2, whose features all lack a label";
  EXPECT_EQ(m.features, 1700);
  EXPECT_EQ(m.unlabelled, 300);
  EXPECT_DOUBLE_EQ(m.UnlabelledShare(), 0.15);
}

}  // namespace
}  // namespace mmvo
