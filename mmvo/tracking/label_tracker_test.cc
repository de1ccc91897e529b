// The label tracker on synthetic stereo frames: a corridor of random points seen by a camera
// driving forward, and a box of points that moves on its own. Features are turned straight
// into StereoFrames (odometry's synthetic_frames.h), so every feature's body is known.
#include "mmvo/tracking/label_tracker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "mmvo/odometry/synthetic_frames.h"

namespace mmvo {
namespace {

constexpr double kPixelNoise = 0.2;  // [px]

struct Scene {
  testing::SyntheticWorld corridor = testing::MakeCorridor(2500, 40.0, 3);
  testing::SyntheticWorld box;  // points in the box's own frame
  // The box's pose in the world at a frame (optical world frame: x right, y down, z ahead).
  std::function<Pose3(int)> world_from_box;
  Pose3 WorldFromCam(int frame) const {
    return MakePose(Mat3::Identity(), Vec3(0, 0, 0.02 * frame));  // 0.6 m/s forward
  }
};

// 300 points on the faces of a 0.8 m box.
testing::SyntheticWorld MakeBox(uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  std::uniform_int_distribution<uint64_t> bits;
  testing::SyntheticWorld box;
  for (int i = 0; i < 300; ++i) {
    Vec3 p(u(rng), u(rng), u(rng));
    p[i % 3] = (i / 3) % 2 ? 0.4 : -0.4;
    box.points_world.push_back(p);
    box.descriptors.push_back({bits(rng), bits(rng), bits(rng), bits(rng)});
  }
  return box;
}

struct Observed {
  StereoFrame frame;
  std::vector<int> body;  // per feature: 0 corridor, 1 box
};

Observed Observe(const Scene& scene, const StereoRig& rig, int index) {
  testing::SyntheticWorld moved = scene.box;
  if (!moved.points_world.empty()) {
    const Pose3 world_from_box = scene.world_from_box(index);
    for (Vec3& p : moved.points_world) p = world_from_box * p;
  }
  const Pose3 world_from_cam = scene.WorldFromCam(index);
  Observed o;
  o.frame = testing::ObserveWorld(scene.corridor, rig, world_from_cam, index, kPixelNoise, 11);
  o.body.assign(o.frame.features.size(), 0);
  const StereoFrame box = testing::ObserveWorld(moved, rig, world_from_cam, index, kPixelNoise, 13);
  for (const FrameFeature& f : box.features) o.frame.features.push_back(f), o.body.push_back(1);
  // Stereo depth noise grows with depth squared: z^2 / (fx b) times the disparity noise.
  for (FrameFeature& f : o.frame.features) {
    f.sigma_z_m =
        f.point_cam.z() * f.point_cam.z() / (rig.left.fx * rig.baseline_m) * kPixelNoise * 1.5;
  }
  o.frame.grid = FeatureGrid(o.frame.features, rig.left.width, rig.left.height, 16);
  return o;
}

// Per body, how often each label was given over the frames (label -> count).
using LabelCounts = std::map<int, std::map<int, int>>;

LabelCounts RunTracker(const Scene& scene, int frames, int first_counted, LabelTracker* tracker) {
  const StereoRig rig;
  LabelCounts counts;
  for (int i = 0; i < frames; ++i) {
    const Observed o = Observe(scene, rig, i);
    const FrameLabels labels = tracker->Process(o.frame);
    EXPECT_EQ(labels.labels.size(), o.frame.features.size());
    if (i < first_counted) continue;
    for (size_t f = 0; f < o.body.size(); ++f) ++counts[o.body[f]][labels.labels[f]];
  }
  return counts;
}

// The label a body got most often, and the share of its features that got it.
std::pair<int, double> Dominant(const std::map<int, int>& counts) {
  int best = -2, total = 0, most = 0;
  for (const auto& [label, n] : counts) {
    total += n;
    if (n > most) best = label, most = n;
  }
  return {best, total ? double(most) / total : 0.0};
}

TEST(LabelTracker, AStaticSceneStaysOneLabel) {
  Scene scene;
  LabelTracker tracker(StereoRig{}, {});
  const LabelCounts counts = RunTracker(scene, 40, 0, &tracker);
  const auto [label, share] = Dominant(counts.at(0));
  EXPECT_EQ(label, 0);
  // The rest has no label: points coming into view far from any labelled point (the corridor's
  // points are sparse), which the kNN leaves alone.
  EXPECT_GT(share, 0.98);
  for (const auto& [l, n] : counts.at(0)) EXPECT_LE(l, 0) << n << " features of label " << l;
  EXPECT_EQ(tracker.registry().Live(), (std::vector<int>{0})) << "no false motion";
  EXPECT_EQ(tracker.keyframes(), 7) << "a key frame every 5 frames after frame 0";
}

TEST(LabelTracker, AMovingBoxGetsItsOwnLabelAndKeepsIt) {
  Scene scene;
  scene.box = MakeBox(5);
  // 3 m ahead of the camera and crossing from right to left at 0.6 m/s, while the camera
  // drives forward: the box keeps its distance.
  scene.world_from_box = [](int frame) {
    return MakePose(Mat3::Identity(), Vec3(0.6 - 0.02 * frame, 0.2, 3.0 + 0.02 * frame));
  };
  LabelTracker tracker(StereoRig{}, {});
  // The first segmentation (frame 5) starts the box's label as a candidate, the next key frame
  // (frame 10) confirms it: count from frame 10.
  const LabelCounts counts = RunTracker(scene, 45, 10, &tracker);
  const auto [corridor, corridor_share] = Dominant(counts.at(0));
  const auto [box, box_share] = Dominant(counts.at(1));
  EXPECT_EQ(corridor, 0) << "the widest cluster is the static world";
  EXPECT_GT(corridor_share, 0.97);
  EXPECT_GT(box, 0) << "the box is a motion of its own";
  EXPECT_GT(box_share, 0.9);
  // One label for the box over the whole run: no ID switch, no second motion.
  EXPECT_EQ(tracker.registry().stats().size(), 2u);
  EXPECT_EQ(tracker.registry().stats().at(box).first_frame, 5);
}

TEST(LabelTracker, WithLabelSplitsABoxStaysOneLabel) {
  // The box's faces are linked by their points: the split leaves the label whole.
  Scene scene;
  scene.box = MakeBox(5);
  scene.world_from_box = [](int frame) {
    return MakePose(Mat3::Identity(), Vec3(0.6 - 0.02 * frame, 0.2, 3.0 + 0.02 * frame));
  };
  LabelTrackerOptions options;
  options.split_labels = 1;
  LabelTracker tracker(StereoRig{}, options);
  const LabelCounts counts = RunTracker(scene, 45, 10, &tracker);
  const auto [box, box_share] = Dominant(counts.at(1));
  EXPECT_GT(box, 0);
  EXPECT_GT(box_share, 0.9);
  EXPECT_EQ(tracker.registry().stats().size(), 2u);
}

TEST(LabelTracker, ABoxThatStartsMovingLeavesTheStaticLabel) {
  Scene scene;
  scene.box = MakeBox(8);
  // Still (in the world) for 20 frames, then moving away to the left.
  scene.world_from_box = [](int frame) {
    const double moving = std::max(0, frame - 20) * 0.025;
    return MakePose(Mat3::Identity(), Vec3(0.3 - moving, 0.2, 4.5));
  };
  LabelTracker tracker(StereoRig{}, {});
  const StereoRig rig;
  int first_box_label_frame = -1, box_label = -1;
  for (int i = 0; i < 45; ++i) {
    const Observed o = Observe(scene, rig, i);
    const FrameLabels labels = tracker.Process(o.frame);
    std::map<int, int> on_box;
    for (size_t f = 0; f < o.body.size(); ++f) {
      if (o.body[f] == 1) ++on_box[labels.labels[f]];
    }
    const auto [label, share] = Dominant(on_box);
    if (i < 20) {
      EXPECT_EQ(label, 0) << "frame " << i << ": a still box is the static world";
    }
    if (i >= 20 && label > 0 && first_box_label_frame < 0) {
      first_box_label_frame = i, box_label = label;
    }
  }
  EXPECT_GE(first_box_label_frame, 20);
  EXPECT_LE(first_box_label_frame, 30) << "found within two key frames of starting to move";
  EXPECT_GT(box_label, 0);
}

TEST(LabelTracker, AMoverThatStopsKeepsItsLabelAndStaysOutOfTheOdometry) {
  Scene scene;
  scene.box = MakeBox(9);
  // Crossing from right to left at 0.75 m/s for 24 frames, then standing still in the world.
  scene.world_from_box = [](int frame) {
    return MakePose(Mat3::Identity(), Vec3(0.6 - 0.025 * std::min(frame, 24), 0.2, 4.5));
  };
  LabelTracker tracker(StereoRig{}, {});
  const StereoRig rig;
  int box_features = 0, kept = 0, usable = 0;
  for (int i = 0; i < 60; ++i) {
    const Observed o = Observe(scene, rig, i);
    const FrameLabels labels = tracker.Process(o.frame);
    if (i < 40) continue;  // three key frames after it stopped
    for (size_t f = 0; f < o.body.size(); ++f) {
      if (o.body[f] != 1) continue;
      ++box_features;
      if (labels.labels[f] > 0) kept += 1, usable += labels.static_usable[f];
    }
  }
  ASSERT_GT(box_features, 0);
  EXPECT_GT(double(kept) / box_features, 0.9) << "a box that stops is still a body of its own";
  // Its points kept their label by their motion before it stopped (verified): the odometry
  // must not take them for the static world, it may move again.
  EXPECT_LT(double(usable) / std::max(kept, 1), 0.05);
  EXPECT_EQ(tracker.registry().stats().size(), 2u) << "no second label for the box";
}

// The floor prior relabels only what no motion backed: the box's face that lies on the floor
// plane moved with the box, and keeps its label.
TEST(LabelTracker, ABoxFaceOnTheFloorKeepsTheLabelItsMotionGave) {
  Scene scene;
  scene.box = MakeBox(5);
  scene.world_from_box = [](int frame) {
    return MakePose(Mat3::Identity(), Vec3(0.6 - 0.02 * frame, 0.2, 3.0 + 0.02 * frame));
  };
  // The box's lower face (y = 0.2 + 0.4, y pointing down) on the floor: height 0.6 - y.
  const GroundPlane floor{Vec3(0, -1, 0), 0.6};
  EXPECT_DOUBLE_EQ(floor.Height(Vec3(1, 0.6, 5)), 0);
  EXPECT_DOUBLE_EQ(floor.Height(Vec3(1, -0.4, 5)), 1);
  LabelTracker tracker(StereoRig{}, {});
  const StereoRig rig;
  int on_floor = 0, kept = 0;
  for (int i = 0; i < 45; ++i) {
    const Observed o = Observe(scene, rig, i);
    const FrameLabels labels = tracker.Process(o.frame, {}, floor);
    if (i < 10) continue;
    for (size_t f = 0; f < o.body.size(); ++f) {
      if (o.body[f] != 1 || !o.frame.features[f].HasStereo()) continue;
      if (std::abs(floor.Height(o.frame.features[f].point_cam)) > 0.02) continue;
      ++on_floor, kept += labels.labels[f] > 0;
    }
  }
  ASSERT_GT(on_floor, 50);
  EXPECT_GT(double(kept) / on_floor, 0.9);
}

TEST(LabelTracker, RefusesInvalidOptions) {
  LabelTrackerOptions o;
  o.keyframe_interval = 0;
  EXPECT_THROW(LabelTracker(StereoRig{}, o), std::invalid_argument);
  o = {};
  o.vote.weights.clear();
  EXPECT_NE(o.Check().find("vote: weights"), std::string::npos) << o.Check();
  o = {};
  o.ground_band_m = -1;
  EXPECT_NE(o.Check(), "");
  o = {};
  o.split_labels = 2;
  EXPECT_NE(o.Check().find("split_labels"), std::string::npos) << o.Check();
  o = {};
  o.rescan_confirms = 2;
  EXPECT_NE(o.Check().find("rescan_confirms"), std::string::npos) << o.Check();
  o = {};
  o.rescan_min_share = 0;
  EXPECT_NE(o.Check().find("rescan_min_share"), std::string::npos) << o.Check();
  o = {};
  o.split.link_m = -1;
  EXPECT_NE(o.Check().find("split: link_m"), std::string::npos) << o.Check();
}

// A mover that stops loses points to the static label; the robot must not use those (they
// move when it goes on). The box of a mover's points (5-95 % per axis, grown by the margin)
// leaves them out: analytic cases on hand-made features.
TEST(LeaveOutMoverBoxes, StaticPointsInsideAMoversBoxAreNotUsable) {
  StereoFrame frame;
  FrameLabels labels;
  const auto add = [&](const Vec3& point, int label, bool stereo) {
    FrameFeature feature;
    feature.point_cam = point;
    feature.u_right = stereo ? 100 : -1;
    frame.features.push_back(feature);
    labels.labels.push_back(label);
    labels.static_usable.push_back(label <= 0 ? 1 : 0);
  };
  // The mover's points span x, y in [-0.5, 0.5] and z in [3, 4] (eleven on a diagonal).
  for (int i = 0; i <= 10; ++i) add(Vec3(-0.5 + 0.1 * i, -0.5 + 0.1 * i, 3 + 0.1 * i), 2, true);
  add(Vec3(0.55, 0, 3.5), 0, true);  // static, within the 0.1 m margin: left out
  add(Vec3(0, 0, 4.05), -1, true);   // unlabelled, within the margin: left out
  add(Vec3(0.65, 0, 3.5), 0, true);  // static, beyond the margin: kept
  add(Vec3(0, 0, 2.5), 0, true);     // static, in front of the box: kept
  add(Vec3(0, 0, 3.5), 0, false);    // no stereo point to place: kept
  LeaveOutMoverBoxes(frame, 0.1, &labels);
  const std::vector<uint8_t> expected_tail = {0, 0, 1, 1, 1};
  EXPECT_EQ(std::vector<uint8_t>(labels.static_usable.end() - 5, labels.static_usable.end()),
            expected_tail);
  // With four points the mover says too little of its box: nothing is left out.
  FrameLabels few = labels;
  for (size_t f = 4; f <= 10; ++f) few.labels[f] = 3 + int(f);  // seven labels of one point
  std::fill(few.static_usable.end() - 5, few.static_usable.end(), 1);
  LeaveOutMoverBoxes(frame, 0.1, &few);
  EXPECT_EQ(std::count(few.static_usable.end() - 5, few.static_usable.end(), 1), 5);
}

}  // namespace
}  // namespace mmvo
