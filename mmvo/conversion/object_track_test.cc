// The per-object odometry on synthetic frames: a corridor (static) and boxes moving in it, seen
// by a moving stereo camera with exact pixels, labelled by construction.
#include "mmvo/conversion/object_track.h"

#include <gtest/gtest.h>

#include "mmvo/conversion/floor_motion.h"
#include "mmvo/conversion/object_tracker.h"
#include "mmvo/odometry/synthetic_frames.h"

namespace mmvo {
namespace {

using testing::SyntheticWorld;

// Points on the four sides and the top of a box (size along the body's x, y and z; optical
// convention: y down, so the top is at y = -height/2), centred on the body origin.
SyntheticWorld MakeBox(const Vec3& size, int per_face, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  std::uniform_int_distribution<uint64_t> bits;
  SyntheticWorld box;
  for (int face = 0; face < 5; ++face) {
    for (int i = 0; i < per_face; ++i) {
      Vec3 p(u(rng) * size.x(), u(rng) * size.y(), u(rng) * size.z());
      if (face == 0) p.z() = -size.z() / 2;
      if (face == 1) p.z() = size.z() / 2;
      if (face == 2) p.x() = -size.x() / 2;
      if (face == 3) p.x() = size.x() / 2;
      if (face == 4) p.y() = -size.y() / 2;
      box.points_world.push_back(p);
      box.descriptors.push_back({bits(rng), bits(rng), bits(rng), bits(rng)});
    }
  }
  return box;
}

SyntheticWorld Moved(const SyntheticWorld& body, const Pose3& world_from_body) {
  SyntheticWorld moved = body;
  for (Vec3& p : moved.points_world) p = world_from_body * p;
  return moved;
}

// The options for the boxes above: the synthetic frames have no occlusion, so a box's far faces
// show through its near ones, which the centre from the faces (face_centre) would take for
// points on the near faces. Its own test below hides them.
ObjectTrackOptions SeeThrough() {
  ObjectTrackOptions options;
  options.face_centre = false;
  return options;
}

ObjectTrackerOptions SeeThroughTracker() {
  ObjectTrackerOptions options;
  options.track = SeeThrough();
  return options;
}

// The camera walks down the corridor (world = optical axes at the start, floor at y = 1).
Pose3 CameraPose(int frame) { return MakePose(Mat3::Identity(), Vec3(0, 0, 0.02 * frame)); }

// A 0.6 x 1.0 x 0.6 box standing on the floor ahead, spinning about the vertical as it recedes,
// so that every side shows; `side` shifts it across the corridor.
Pose3 BoxPose(int frame, double side) {
  return MakePose(AxisAngle(Vec3(0, -1, 0), 0.04 * frame), Vec3(side, 0.5, 3.0 + 0.015 * frame));
}

struct Scene {
  StereoFrame frame;
  std::vector<int> labels;  // 0 corridor, 1 + b for box b
};

// Tumbling instead: turning about the corridor's cross axis (x), so that it does not keep to the
// floor.
Pose3 TumblingBoxPose(int frame, double side) {
  return MakePose(AxisAngle(Vec3(1, 0, 0), 0.02 * frame), Vec3(side, 0.5, 3.0 + 0.015 * frame));
}

Scene Observe(const SyntheticWorld& corridor, const std::vector<SyntheticWorld>& boxes,
              const std::vector<double>& sides, int index, const std::set<int>& hidden = {},
              Pose3 (*box_pose)(int, double) = BoxPose) {
  const StereoRig rig;
  Scene s;
  s.frame = testing::ObserveWorld(corridor, rig, CameraPose(index), index, 0, 3);
  s.labels.assign(s.frame.features.size(), 0);
  for (size_t b = 0; b < boxes.size(); ++b) {
    if (hidden.count(int(b) + 1)) continue;
    const StereoFrame box = testing::ObserveWorld(Moved(boxes[b], box_pose(index, sides[b])), rig,
                                                  CameraPose(index), index, 0, 5 + uint32_t(b));
    s.frame.features.insert(s.frame.features.end(), box.features.begin(), box.features.end());
    s.labels.resize(s.frame.features.size(), int(b) + 1);
  }
  s.frame.grid = FeatureGrid(s.frame.features, rig.left.width, rig.left.height, 16);
  return s;
}

GroundPlane FloorInCam(int frame) {
  return GroundPlane{Vec3(0, -1, 0), 1.0}.In(CameraPose(frame).inverse());
}

// The largest position and rotation error of a trajectory against a box's truth.
std::pair<double, double> WorstError(const Trajectory& estimate, double side, int first_frame,
                                     Pose3 (*box_pose)(int, double) = BoxPose) {
  double position = 0, rotation = 0;
  for (size_t k = 0; k < estimate.size(); ++k) {
    const int frame = int(std::lround(estimate[k].time_s * 30));
    const Pose3 truth = box_pose(frame, side);
    const Pose3 truth0 = box_pose(first_frame, side), est0 = estimate.front().pose;
    position = std::max(position, (estimate[k].pose.translation() - truth.translation()).norm());
    const Mat3 error = truth.linear().transpose() * estimate[k].pose.linear() *
                       est0.linear().transpose() * truth0.linear();
    rotation = std::max(rotation, RotationAngle(error));
  }
  return {position, rotation};
}

TEST(ObjectTracker, TwoBoxesGetTheirOwnTrajectoriesAndCentres) {
  const SyntheticWorld corridor = testing::MakeCorridor(1500, 12, 1);
  const std::vector<SyntheticWorld> boxes = {MakeBox(Vec3(0.6, 1.0, 0.6), 40, 2),
                                             MakeBox(Vec3(0.6, 1.0, 0.6), 40, 4)};
  const std::vector<double> sides = {-0.6, 0.6};
  ObjectTracker tracker(StereoRig{}, SeeThroughTracker());
  const int frames = 90;
  for (int i = 0; i < frames; ++i) {
    const Scene s = Observe(corridor, boxes, sides, i);
    tracker.Process(s.frame, s.labels, {1, 2}, CameraPose(i), FloorInCam(i));
  }
  const ObjectTrackerOptions defaults;
  const auto trajectories = tracker.Trajectories(defaults.Method(), defaults.Online());
  ASSERT_EQ(trajectories.size(), 2u);
  for (int label : {1, 2}) {
    const Trajectory& t = trajectories.at(label);
    EXPECT_EQ(int(t.size()), frames) << "label " << label << ": a pose in every frame";
    // Exact pixels: every side seen over 3.6 rad of spin gives the box centre.
    const auto [position, rotation] = WorstError(t, sides[size_t(label - 1)], 0);
    EXPECT_LT(position, 0.02) << "label " << label;
    EXPECT_LT(rotation, 1e-3) << "label " << label;
    EXPECT_EQ(tracker.tracks().at(label)->stats().gaps, 0);
    // Every body frame turns with the box (online: from the first pose with points on).
    for (OriginMethod method : {OriginMethod::kBoxCentre, OriginMethod::kSurfaceCentroid}) {
      for (bool online : {false, true}) {
        const Trajectory variant = tracker.Trajectories(method, online).at(label);
        const int first = int(std::lround(variant.front().time_s * 30));
        EXPECT_LT(WorstError(variant, sides[size_t(label - 1)], first).second, 1e-3)
            << OriginMethodName(method) << (online ? " online" : " offline");
      }
    }
  }
}

TEST(ObjectTracker, BeyondMaxLiveObjectsALabelIsDroppedNotTracked) {
  const SyntheticWorld corridor = testing::MakeCorridor(1500, 12, 1);
  const std::vector<SyntheticWorld> boxes = {MakeBox(Vec3(0.6, 1.0, 0.6), 40, 2),
                                             MakeBox(Vec3(0.6, 1.0, 0.6), 40, 4)};
  ObjectTrackerOptions options;
  options.max_live_objects = 1;
  ObjectTracker tracker(StereoRig{}, options);
  for (int i = 0; i < 20; ++i) {
    const Scene s = Observe(corridor, boxes, {-0.6, 0.6}, i);
    // Label 1 retires after frame 9: its slot frees, but label 2 stays dropped.
    tracker.Process(s.frame, s.labels, i < 10 ? std::set<int>{1, 2} : std::set<int>{2},
                    CameraPose(i), FloorInCam(i));
  }
  EXPECT_EQ(tracker.tracks().size(), 1u);
  EXPECT_EQ(tracker.tracks().count(1), 1u);
  EXPECT_EQ(tracker.dropped(), (std::map<int, int>{{2, 0}}));
  EXPECT_EQ(tracker.Trajectories(OriginMethod::kBoxCentre, false).at(1).size(), 10u);
  options.max_live_objects = 0;
  EXPECT_NE(options.Check().find("max_live_objects"), std::string::npos);
}

TEST(ObjectTrack, ABodyOnTheFloorKeepsToItAndATumblingOneDoesNot) {
  const SyntheticWorld corridor = testing::MakeCorridor(1500, 12, 1);
  const std::vector<SyntheticWorld> boxes = {MakeBox(Vec3(0.6, 1.0, 0.6), 60, 2)};
  for (bool tumbling : {false, true}) {
    ObjectTrack track(StereoRig{}, SeeThrough());
    Pose3 (*box_pose)(int, double) = tumbling ? TumblingBoxPose : BoxPose;
    for (int i = 0; i < 60; ++i) {
      const Scene s = Observe(corridor, boxes, {0.0}, i, {}, box_pose);
      std::vector<uint8_t> usable(s.labels.size());
      for (size_t f = 0; f < usable.size(); ++f) usable[f] = s.labels[f] == 1;
      track.Track(s.frame, usable, CameraPose(i), FloorInCam(i));
    }
    // 1.2 rad of tumble is far beyond on_floor_max_tilt_deg: six degrees of freedom are kept.
    EXPECT_EQ(track.OnFloorSegments(), std::vector<bool>{!tumbling}) << "tumbling " << tumbling;
    const Trajectory poses = track.Poses(OriginMethod::kSurfaceCentroid, false);
    EXPECT_EQ(poses.size(), 60u);
    EXPECT_LT(WorstError(poses, 0.0, 0, box_pose).second, 1e-3) << "tumbling " << tumbling;
  }
  ObjectTrackOptions free = SeeThrough();
  free.on_floor = false;
  ObjectTrack track(StereoRig{}, free);
  const Scene s = Observe(corridor, boxes, {0.0}, 0);
  std::vector<uint8_t> usable(s.labels.size());
  for (size_t f = 0; f < usable.size(); ++f) usable[f] = s.labels[f] == 1;
  track.Track(s.frame, usable, CameraPose(0), FloorInCam(0));
  EXPECT_EQ(track.OnFloorSegments(), std::vector<bool>{false}) << "on_floor off";
}

// Tracks box 1 of `boxes` (at no lateral offset) over 60 frames; each must give a pose.
void TrackEveryFrame(const SyntheticWorld& corridor, const std::vector<SyntheticWorld>& boxes,
                     ObjectTrack* track) {
  for (int i = 0; i < 60; ++i) {
    const Scene s = Observe(corridor, boxes, {0.0}, i);
    std::vector<uint8_t> usable(s.labels.size());
    for (size_t f = 0; f < usable.size(); ++f) usable[f] = s.labels[f] == 1;
    ASSERT_TRUE(track->Track(s.frame, usable, CameraPose(i), FloorInCam(i))) << i;
  }
}

TEST(ObjectTrack, TheMotionPriorKeepsABodyOfConstantVelocityExact) {
  // The box spins and recedes at constant rates in the ground frame: the prior's expectation
  // is its true pose (up to the centre estimate), so the exact pixels still give it.
  const SyntheticWorld corridor = testing::MakeCorridor(1500, 12, 1);
  const std::vector<SyntheticWorld> boxes = {MakeBox(Vec3(0.6, 1.0, 0.6), 60, 2)};
  ObjectTrackOptions options = SeeThrough();
  options.motion_prior_rotation_deg = 0.05;
  options.motion_prior_position_m = 0.002;
  options.on_floor = false;
  ObjectTrack track(StereoRig{}, options);
  TrackEveryFrame(corridor, boxes, &track);
  const auto [position, rotation] =
      WorstError(track.Poses(OriginMethod::kBoxCentre, false), 0.0, 0);
  EXPECT_LT(position, 0.02);
  EXPECT_LT(rotation, 1e-3);
  options.motion_prior_window = 0;
  EXPECT_NE(options.Check(), "");
  options = {};
  options.motion_prior_rotation_deg = 0.3;
  EXPECT_NE(options.Check(), "") << "one spread without the other";
}

TEST(ObjectTrack, TheFloorPriorKeepsABodyOnTheFloorExact) {
  // The box turns about up and slides along the floor: the floor prior's expectation (upright,
  // at the start's height) is true, so tight spreads still give the exact pose; its tilt and
  // height would pull a wrong expectation off by degrees.
  const SyntheticWorld corridor = testing::MakeCorridor(1500, 12, 1);
  const std::vector<SyntheticWorld> boxes = {MakeBox(Vec3(0.6, 1.0, 0.6), 60, 2)};
  ObjectTrackOptions options = SeeThrough();
  options.on_floor_prior_tilt_deg = 1e-4;  // tight enough to outweigh the pixels
  options.on_floor_prior_height_m = 1e-5;
  ASSERT_EQ(options.Check(), "");
  ObjectTrack track(StereoRig{}, options);
  TrackEveryFrame(corridor, boxes, &track);
  const Vec3 up = CameraPose(0).linear() * FloorInCam(0).up;  // the world's
  for (const ObjectPose& pose : track.poses()) {
    EXPECT_LT(TiltChange(pose.world_from_ref, track.poses().front().world_from_ref, up), 1e-3);
  }
  const auto [position, rotation] =
      WorstError(track.Poses(OriginMethod::kBoxCentre, false), 0.0, 0);
  EXPECT_LT(position, 0.02);
  EXPECT_LT(rotation, 1e-3);
  options.on_floor_prior_height_m = 0;
  EXPECT_NE(options.Check().find("on_floor_prior_height_m"), std::string::npos);
}

TEST(ObjectTrack, AnotherMoverUnderTheLabelIsLeftOut) {
  // Two boxes 3 m apart; from frame 20 on, the far one's features carry the near one's label
  // too (as a segmentation that merged them would give). The gate leaves them out, and the
  // near box keeps its trajectory; without it, the box's odometry takes the other's points.
  const SyntheticWorld corridor = testing::MakeCorridor(1500, 12, 1);
  const std::vector<SyntheticWorld> boxes = {MakeBox(Vec3(0.6, 1.0, 0.6), 60, 2),
                                             MakeBox(Vec3(0.6, 1.0, 0.6), 60, 4)};
  for (double margin : {1.5, 0.0}) {
    ObjectTrackOptions options = SeeThrough();
    options.gate_margin_m = margin;
    ObjectTrack track(StereoRig{}, options);
    for (int i = 0; i < 60; ++i) {
      // The second box stands still 3 m across, so its points do not follow the first.
      Scene s = Observe(corridor, boxes, {-1.5, 1.5}, i);
      std::vector<uint8_t> usable(s.labels.size());
      for (size_t f = 0; f < usable.size(); ++f) {
        usable[f] = s.labels[f] == 1 || (i >= 20 && s.labels[f] == 2);
      }
      track.Track(s.frame, usable, CameraPose(i), FloorInCam(i));
    }
    if (margin > 0) {
      EXPECT_GT(track.stats().gated_features, 40 * 60) << "the other box's, in each of 40 frames";
      const auto [position, rotation] =
          WorstError(track.Poses(OriginMethod::kSurfaceCentroid, false), -1.5, 0);
      EXPECT_LT(rotation, 1e-3);
      EXPECT_EQ(track.stats().gaps, 0);
    } else {
      EXPECT_EQ(track.stats().gated_features, 0);
      const auto [position, rotation] =
          WorstError(track.Poses(OriginMethod::kSurfaceCentroid, false), -1.5, 0);
      EXPECT_GT(rotation, 0.1) << "without the gate the other box's points pull the pose";
    }
  }
}

TEST(ObjectTrack, RecentringOnTheTurnedPosesKeepsAnExactBoxInPlace) {
  // Exact pixels: the map and the poses agree, so the box refitted to the points as the final
  // poses place them is the box the map gave (a wrong chain of frames would move it).
  const SyntheticWorld corridor = testing::MakeCorridor(1500, 12, 1);
  const std::vector<SyntheticWorld> boxes = {MakeBox(Vec3(0.6, 1.0, 0.6), 60, 2)};
  ObjectTrackOptions fixed = SeeThrough();
  fixed.face_heading_recentre = false;
  ObjectTrack track(StereoRig{}, SeeThrough()), kept(StereoRig{}, fixed);
  for (int i = 0; i < 90; ++i) {
    const Scene s = Observe(corridor, boxes, {0.0}, i);
    std::vector<uint8_t> usable(s.labels.size());
    for (size_t f = 0; f < usable.size(); ++f) usable[f] = s.labels[f] == 1;
    track.Track(s.frame, usable, CameraPose(i), FloorInCam(i));
    kept.Track(s.frame, usable, CameraPose(i), FloorInCam(i));
  }
  const Trajectory recentred = track.Poses(OriginMethod::kBoxCentre, false);
  const Trajectory fitted = kept.Poses(OriginMethod::kBoxCentre, false);
  ASSERT_EQ(recentred.size(), fitted.size());
  for (size_t k = 0; k < recentred.size(); ++k) {
    ASSERT_LT((recentred[k].pose.translation() - fitted[k].pose.translation()).norm(), 2e-3);
  }
  EXPECT_LT(WorstError(recentred, 0.0, 0).first, 0.01);
  // The box as the output placed it: its extents along the body's axes.
  const ObjectShape shape = track.OutputShape(0);
  const ObjectShape final_shape = kept.FinalShape(0, OriginMethod::kBoxCentre);
  EXPECT_LT((shape.extent_m - final_shape.extent_m).norm(), 0.01);
  EXPECT_NEAR(shape.extent_m.z(), 1.0, 0.01);
  EXPECT_NEAR(shape.extent_m.x(), 0.6, 0.01);
  EXPECT_NEAR(shape.extent_m.y(), 0.6, 0.01);
}

TEST(DistanceBeyondBody, TheDepthMaySlideAlongTheRayOnly) {
  const Vec3 centre(0, 0, 6);  // a body 6 m ahead, 0.5 m in radius
  // 1.5 m beyond it along the ray, with a depth sigma of 0.3 m: 0.6 m of it may be noise.
  EXPECT_NEAR(DistanceBeyondBody(Vec3(0, 0, 7.5), 0.3, centre, 0.5), 1.0 - 0.6, 1e-12);
  EXPECT_NEAR(DistanceBeyondBody(Vec3(0, 0, 4.5), 0.3, centre, 0.5), 1.0 - 0.6, 1e-12);
  // Within two sigmas: on the body's centre.
  EXPECT_NEAR(DistanceBeyondBody(Vec3(0, 0, 6.4), 0.3, centre, 0.5), -0.5, 1e-12);
  // 1.5 m across the ray: no depth error brings it nearer than the ray passes the centre.
  const Vec3 across(1.5, 0, 6);
  const double passes = (centre - centre.dot(across.normalized()) * across.normalized()).norm();
  EXPECT_NEAR(DistanceBeyondBody(across, 0.3, centre, 0.5), passes - 0.5, 1e-12);
  EXPECT_GT(DistanceBeyondBody(across, 0.3, centre, 0.5), 0.9);
}

// A box tracked for 30 frames, hidden for 15 (behind something for half a second), then back
// for 35 frames; each track of `tracks` is given every frame. The frames the first one posed.
std::vector<int> TrackThroughAGap(const std::vector<ObjectTrack*>& tracks) {
  const SyntheticWorld corridor = testing::MakeCorridor(1500, 12, 1);
  const std::vector<SyntheticWorld> boxes = {MakeBox(Vec3(0.6, 1.0, 0.6), 60, 2)};
  std::vector<int> with_pose;
  for (int i = 0; i < 80; ++i) {
    const bool hidden = i >= 30 && i < 45;
    const Scene s = Observe(corridor, boxes, {0.0}, i, hidden ? std::set<int>{1} : std::set<int>{});
    std::vector<uint8_t> usable(s.labels.size());
    for (size_t f = 0; f < usable.size(); ++f) usable[f] = s.labels[f] == 1;
    for (ObjectTrack* track : tracks) {
      const bool posed = track->Track(s.frame, usable, CameraPose(i), FloorInCam(i));
      if (posed && track == tracks.front()) with_pose.push_back(i);
    }
  }
  return with_pose;
}

// The box's points on the faces a camera at `camera_body` (body frame) sees, as a rendered box
// shows them: a point's face is the axis where it lies at the box's extent.
SyntheticWorld FacesSeen(const SyntheticWorld& box, const Vec3& camera_body) {
  Vec3 half = Vec3::Zero();
  for (const Vec3& p : box.points_world) half = half.cwiseMax(p.cwiseAbs());
  SyntheticWorld seen;
  for (size_t i = 0; i < box.points_world.size(); ++i) {
    const Vec3& p = box.points_world[i];
    bool visible = false;
    for (int axis = 0; axis < 3; ++axis) {
      if (std::abs(std::abs(p[axis]) - half[axis]) > 1e-9) continue;
      visible = visible ||
                (p[axis] > 0 ? camera_body[axis] > half[axis] : camera_body[axis] < -half[axis]);
    }
    if (!visible) continue;
    seen.points_world.push_back(p);
    seen.descriptors.push_back(box.descriptors[i]);
  }
  return seen;
}

TEST(ObjectTrack, TheCentreFromTheFacesKeepsAnExactBoxInPlace) {
  // Exact pixels, the hidden faces hidden: each frame's points place the centre where the
  // odometry has it, so moving the poses onto those centres leaves them within a centimetre.
  const SyntheticWorld corridor = testing::MakeCorridor(1500, 12, 1);
  const SyntheticWorld box = MakeBox(Vec3(0.6, 1.0, 0.6), 120, 2);
  const StereoRig rig;
  ObjectTrackOptions without = SeeThrough();
  ObjectTrack with_centre(rig, ObjectTrackOptions{}), plain(rig, without);
  for (int i = 0; i < 90; ++i) {
    StereoFrame frame = testing::ObserveWorld(corridor, rig, CameraPose(i), i, 0, 3);
    std::vector<uint8_t> usable(frame.features.size(), 0);
    const Pose3 world_from_body = BoxPose(i, 0.0);
    const Vec3 camera_body = world_from_body.inverse() * CameraPose(i).translation();
    const StereoFrame seen = testing::ObserveWorld(
        Moved(FacesSeen(box, camera_body), world_from_body), rig, CameraPose(i), i, 0, 5);
    frame.features.insert(frame.features.end(), seen.features.begin(), seen.features.end());
    usable.resize(frame.features.size(), 1);
    frame.grid = FeatureGrid(frame.features, rig.left.width, rig.left.height, 16);
    with_centre.Track(frame, usable, CameraPose(i), FloorInCam(i));
    plain.Track(frame, usable, CameraPose(i), FloorInCam(i));
  }
  const Trajectory moved = with_centre.Poses(OriginMethod::kBoxCentre, false);
  const Trajectory kept = plain.Poses(OriginMethod::kBoxCentre, false);
  ASSERT_EQ(moved.size(), kept.size());
  ASSERT_GT(moved.size(), 80u);
  EXPECT_LT(WorstError(moved, 0.0, 0).first, 0.01);
  double largest_move = 0;
  for (size_t k = 0; k < moved.size(); ++k) {
    largest_move =
        std::max(largest_move, (moved[k].pose.translation() - kept[k].pose.translation()).norm());
    EXPECT_LT(RotationAngle(moved[k].pose.linear().transpose() * kept[k].pose.linear()), 1e-9)
        << "the centre moves, the rotation stays";
  }
  EXPECT_LT(largest_move, 0.01);
}

TEST(ObjectTrack, AGapHasNoPoseAndTheBodyIsFoundAgain) {
  // The odometry's chain across the gap, exact: without the faces' heading, whose few points
  // per frame give headings to a tenth of a degree (checked below).
  ObjectTrackOptions options = SeeThrough();
  options.face_heading = false;
  ObjectTrack track(StereoRig{}, options);
  ObjectTrackOptions with_faces = SeeThrough();
  ObjectTrack faces_track(StereoRig{}, with_faces);
  const std::vector<int> with_pose = TrackThroughAGap({&track, &faces_track});
  EXPECT_EQ(track.stats().gaps, 15);
  EXPECT_EQ(track.stats().relocalisations, 1);
  EXPECT_EQ(track.stats().segments, 1) << "found again, not started over";
  EXPECT_EQ(int(with_pose.size()), 65);
  EXPECT_EQ(
      std::count_if(with_pose.begin(), with_pose.end(), [](int i) { return i >= 30 && i < 45; }),
      0);
  const auto [position, rotation] =
      WorstError(track.Poses(OriginMethod::kBoxCentre, false), 0.0, 0);
  EXPECT_LT(position, 0.02);
  EXPECT_LT(rotation, 1e-3);
  const auto [faces_position, faces_rotation] =
      WorstError(faces_track.Poses(OriginMethod::kBoxCentre, false), 0.0, 0);
  EXPECT_LT(faces_position, 0.02);
  EXPECT_LT(faces_rotation, 0.3 * M_PI / 180) << "the heading's floor sigma";
}

TEST(ObjectTrack, ASegmentTooShortToKeepIsNotFoundAgainByItsFewPoints) {
  ObjectTrackOptions options = SeeThrough();
  options.min_segment_poses = 31;  // the 30 poses before the gap are too few to keep
  ObjectTrack track(StereoRig{}, options);
  EXPECT_EQ(TrackThroughAGap({&track}).size(), 65u);
  EXPECT_EQ(track.stats().relocalisations, 0);
  EXPECT_EQ(track.stats().segments, 2) << "started over at once, without failed attempts";
  EXPECT_EQ(track.stats().gaps, 15);
}

// A box tracked for 20 frames, hidden for 10, then back with new looks for 30 frames.
void TrackHiddenThenNewLooks(ObjectTrack& track) {
  const SyntheticWorld corridor = testing::MakeCorridor(1500, 12, 1);
  const std::vector<SyntheticWorld> before = {MakeBox(Vec3(0.6, 1.0, 0.6), 60, 2)};
  const std::vector<SyntheticWorld> after = {MakeBox(Vec3(0.6, 1.0, 0.6), 60, 9)};  // new looks
  for (int i = 0; i < 60; ++i) {
    const bool hidden = i >= 20 && i < 30;
    const Scene s = Observe(corridor, i < 30 ? before : after, {0.0}, i,
                            hidden ? std::set<int>{1} : std::set<int>{});
    std::vector<uint8_t> usable(s.labels.size());
    for (size_t f = 0; f < usable.size(); ++f) usable[f] = s.labels[f] == 1;
    track.Track(s.frame, usable, CameraPose(i), FloorInCam(i));
  }
}

TEST(ObjectTrack, ABodyNotFoundAgainStartsANewSegment) {
  ObjectTrackOptions options = SeeThrough();
  options.relocalise_attempts = 3;
  ObjectTrack track(StereoRig{}, options);
  TrackHiddenThenNewLooks(track);
  EXPECT_EQ(track.stats().segments, 2);
  EXPECT_EQ(track.stats().relocalisations, 0);
  EXPECT_EQ(track.stats().gaps, 10 + 3) << "hidden, then three failed attempts";
  EXPECT_EQ(track.stats().tracked, 60 - 13);
}

TEST(ObjectTrack, OfflineASegmentShorterThanTheLeastIsLeftOut) {
  ObjectTrackOptions options = SeeThrough();
  options.relocalise_attempts = 3;
  // The first segment has 20 poses, too few: the second starts as the box comes back, without
  // the failed attempts to find it again by the first one's points, and has 30.
  options.min_segment_poses = 21;
  ObjectTrack track(StereoRig{}, options);
  TrackHiddenThenNewLooks(track);
  ASSERT_EQ(track.stats().segments, 2);
  const Trajectory offline = track.Poses(OriginMethod::kBoxCentre, false);
  ASSERT_EQ(offline.size(), 30u);
  EXPECT_TRUE(track.TooShort(0));
  EXPECT_FALSE(track.TooShort(1));
  EXPECT_EQ(track.LastOutputSegment(), 1);
  EXPECT_NEAR(offline.front().time_s, track.poses()[20].time_s, 1e-9) << "the second segment's";
  options.min_segment_poses = 20;  // 20 and 27 (after three failed attempts) are kept
  ObjectTrack all(StereoRig{}, options);
  TrackHiddenThenNewLooks(all);
  EXPECT_EQ(all.Poses(OriginMethod::kBoxCentre, false).size(), 47u);
  // Online, a segment's length is not known while it runs: the first one's poses are kept.
  const Trajectory online = track.Poses(OriginMethod::kBoxCentre, true);
  EXPECT_GT(online.size(), offline.size());
  EXPECT_LT(online.front().time_s, track.poses()[20].time_s);
}

// A box with a square footprint drives away from the camera, is hidden for 10 frames while it
// turns a corner (a quarter turn to its left, about the vertical), and comes back driving
// across the view: its new looks start a new segment. Its faces give its heading up to a
// quarter turn only; the turn of its path tells which.
Pose3 CornerBoxPose(int frame, double side) {
  constexpr int kCorner = 30;
  if (frame < kCorner) return MakePose(Mat3::Identity(), Vec3(side, 0.5, 3.0 + 0.015 * frame));
  // Optical axes (y down): turning left about the vertical takes +z (ahead) to -x.
  return MakePose(AxisAngle(Vec3(0, -1, 0), M_PI / 2),
                  Vec3(side - 0.015 * (frame - kCorner), 0.5, 3.0 + 0.015 * kCorner));
}

// Tracks the corner box (hidden over frames 25-34, new looks from frame 30) for `frames`.
void TrackCornerBox(ObjectTrack& track, int frames, Pose3 (*box_pose)(int, double)) {
  const SyntheticWorld corridor = testing::MakeCorridor(1500, 12, 1);
  const std::vector<SyntheticWorld> before = {MakeBox(Vec3(0.6, 1.0, 0.6), 60, 2)};
  const std::vector<SyntheticWorld> after = {MakeBox(Vec3(0.6, 1.0, 0.6), 60, 9)};  // new looks
  for (int i = 0; i < frames; ++i) {
    const bool hidden = i >= 25 && i < 35;
    const Scene s = Observe(corridor, i < 30 ? before : after, {0.3}, i,
                            hidden ? std::set<int>{1} : std::set<int>{}, box_pose);
    std::vector<uint8_t> usable(s.labels.size());
    for (size_t f = 0; f < usable.size(); ++f) usable[f] = s.labels[f] == 1;
    track.Track(s.frame, usable, CameraPose(i), FloorInCam(i));
  }
}

TEST(ObjectTrack, AcrossAGapTheAxesTurnWithThePath) {
  for (bool from_travel : {true, false}) {
    ObjectTrackOptions options = SeeThrough();
    options.relocalise_attempts = 3;
    options.gap_turn_from_travel = from_travel;
    ObjectTrack track(StereoRig{}, options);
    TrackCornerBox(track, 70, CornerBoxPose);
    ASSERT_EQ(track.stats().segments, 2);
    const auto [position, rotation] =
        WorstError(track.Poses(OriginMethod::kBoxCentre, false), 0.3, 0, CornerBoxPose);
    EXPECT_LT(position, 0.05) << "from_travel " << from_travel;
    if (from_travel) {
      EXPECT_LT(rotation, 2 * M_PI / 180) << "the quarter turn of the path";
    } else {
      EXPECT_GT(rotation, 80 * M_PI / 180) << "the quarter turn nearest to none: no turn";
    }
  }
}

// As CornerBoxPose, and from frame 70 (over a second after the gap) the box tips over (about
// its axis across the path, up to 38 degrees): that segment is not on the floor as a whole,
// but it was upright at the gap.
Pose3 CornerThenTipPose(int frame, double side) {
  const Pose3 pose = CornerBoxPose(frame, side);
  if (frame < 70) return pose;
  return MakePose(pose.linear() * AxisAngle(Vec3(1, 0, 0), 2.0 * (frame - 70) * M_PI / 180),
                  pose.translation());
}

TEST(ObjectTrack, AcrossAGapTheAxesTurnWithThePathThoughTheBodyTipsLater) {
  ObjectTrackOptions options = SeeThrough();
  options.relocalise_attempts = 3;
  ObjectTrack track(StereoRig{}, options);
  TrackCornerBox(track, 90, CornerThenTipPose);
  ASSERT_EQ(track.stats().segments, 2);
  ASSERT_EQ(track.OnFloorSegments(), (std::vector<bool>{true, false})) << "the tip";
  // Judged up to the tip: how well a tipping box is tracked is not this test's matter.
  Trajectory upright;
  for (const auto& pose : track.Poses(OriginMethod::kBoxCentre, false)) {
    if (pose.time_s * 30 < 69.5) upright.push_back(pose);
  }
  const auto [position, rotation] = WorstError(upright, 0.3, 0, CornerThenTipPose);
  EXPECT_LT(position, 0.05);
  EXPECT_LT(rotation, 2 * M_PI / 180) << "the quarter turn of the path, at the gap";
}

// As CornerBoxPose up to its gap; in the gap it tips over (30 degrees about its axis across
// the path) and comes back, with the same looks, driving on tipped.
Pose3 TipInTheGapPose(int frame, double side) {
  const Pose3 upright = MakePose(Mat3::Identity(), Vec3(side, 0.5, 3.0 + 0.015 * frame));
  if (frame < 30) return upright;
  return MakePose(AxisAngle(Vec3(1, 0, 0), 30 * M_PI / 180), upright.translation());
}

TEST(ObjectTrack, ABodyFoundAgainTippedOverStartsASegmentOfItsOwn) {
  const SyntheticWorld corridor = testing::MakeCorridor(1500, 12, 1);
  const std::vector<SyntheticWorld> boxes = {MakeBox(Vec3(0.6, 1.0, 0.6), 60, 2)};
  for (bool upright : {true, false}) {
    ObjectTrackOptions options = SeeThrough();
    options.relocalise_attempts = 3;
    options.relocalise_upright = upright;
    ObjectTrack track(StereoRig{}, options);
    for (int i = 0; i < 60; ++i) {
      const bool hidden = i >= 25 && i < 35;
      const Scene s = Observe(corridor, boxes, {0.3}, i,
                              hidden ? std::set<int>{1} : std::set<int>{}, TipInTheGapPose);
      std::vector<uint8_t> usable(s.labels.size());
      for (size_t f = 0; f < usable.size(); ++f) usable[f] = s.labels[f] == 1;
      track.Track(s.frame, usable, CameraPose(i), FloorInCam(i));
    }
    if (upright) {
      // Found again tipped: refused three times, then a segment upright on its own start.
      EXPECT_EQ(track.stats().relocalisations, 0);
      EXPECT_EQ(track.OnFloorSegments(), (std::vector<bool>{true, true}));
    } else {
      EXPECT_EQ(track.stats().relocalisations, 1);
      EXPECT_EQ(track.OnFloorSegments(), (std::vector<bool>{false})) << "tipped by 30 degrees";
    }
    // Either way the positions hold (the rotation after a new segment continues the body's
    // axes across the gap, a quarter turn at a time: not this test's matter).
    const Trajectory poses = track.Poses(OriginMethod::kBoxCentre, false);
    double worst = 0;
    for (const auto& p : poses) {
      const int frame = int(std::lround(p.time_s * 30));
      worst = std::max(worst,
                       (p.pose.translation() - TipInTheGapPose(frame, 0.3).translation()).norm());
    }
    EXPECT_LT(worst, 0.1) << "relocalise_upright " << upright;
  }
}

TEST(ObjectTrack, ASegmentStartsOnlyWhereTheDepthIsSureEnough) {
  // The first 10 frames' depths are taken as sure to 0.5 m only (a body far away): with the
  // default start_max_sigma_z_m they are gaps, and the one segment starts at frame 10; with 0
  // it starts at frame 0.
  const SyntheticWorld corridor = testing::MakeCorridor(1500, 12, 1);
  const std::vector<SyntheticWorld> boxes = {MakeBox(Vec3(0.6, 1.0, 0.6), 60, 2)};
  ObjectTrackOptions anywhere = SeeThrough();
  anywhere.start_max_sigma_z_m = 0;
  ObjectTrack near(StereoRig{}, SeeThrough()), far(StereoRig{}, anywhere);
  for (int i = 0; i < 30; ++i) {
    Scene s = Observe(corridor, boxes, {0.0}, i);
    std::vector<uint8_t> usable(s.labels.size());
    for (size_t f = 0; f < usable.size(); ++f) {
      usable[f] = s.labels[f] == 1;
      if (usable[f] && i < 10) s.frame.features[f].sigma_z_m = 0.5;
    }
    EXPECT_EQ(near.Track(s.frame, usable, CameraPose(i), FloorInCam(i)), i >= 10) << i;
    EXPECT_TRUE(far.Track(s.frame, usable, CameraPose(i), FloorInCam(i))) << i;
  }
  EXPECT_EQ(near.stats().segments, 1);
  EXPECT_EQ(near.stats().first_frame, 10);
  EXPECT_EQ(near.stats().gaps, 0) << "no segment yet: the frames before are not its gaps";
  EXPECT_EQ(far.stats().first_frame, 0);
  ObjectTrackOptions bad;
  bad.start_max_sigma_z_m = -0.1;
  EXPECT_NE(bad.Check().find("start_max_sigma_z_m"), std::string::npos);
}

// As BoxPose, and from frame 40 it tips (2 degrees per frame about the corridor's cross axis,
// up to 38 degrees).
Pose3 TipAtFortyPose(int frame, double side) {
  const Pose3 pose = BoxPose(frame, side);
  if (frame < 40) return pose;
  return MakePose(AxisAngle(Vec3(1, 0, 0), 2.0 * (frame - 40) * M_PI / 180) * pose.linear(),
                  pose.translation());
}

TEST(ObjectTrack, ATiltSeenOnlyOnFarPosesDoesNotTakeABodyOffTheFloor) {
  // The tip's frames have their box depths taken as sure to 0.5 m only (as far bodies' are,
  // whose odometry drifts in tilt): with the default on_floor_max_sigma_z_m the segment's tilt
  // counts over its sure poses alone, and it stays on the floor; with 0 it counts over all.
  const SyntheticWorld corridor = testing::MakeCorridor(1500, 12, 1);
  const std::vector<SyntheticWorld> boxes = {MakeBox(Vec3(0.6, 1.0, 0.6), 60, 2)};
  for (double max_sigma : {0.1, 0.0}) {
    ObjectTrackOptions options = SeeThrough();
    options.on_floor_max_sigma_z_m = max_sigma;
    ObjectTrack track(StereoRig{}, options);
    for (int i = 0; i < 60; ++i) {
      Scene s = Observe(corridor, boxes, {0.0}, i, {}, TipAtFortyPose);
      std::vector<uint8_t> usable(s.labels.size());
      for (size_t f = 0; f < usable.size(); ++f) {
        usable[f] = s.labels[f] == 1;
        if (usable[f] && i >= 40) s.frame.features[f].sigma_z_m = 0.5;
      }
      ASSERT_TRUE(track.Track(s.frame, usable, CameraPose(i), FloorInCam(i))) << i;
    }
    EXPECT_EQ(track.OnFloorSegments(), std::vector<bool>{max_sigma > 0}) << max_sigma;
  }
  ObjectTrackOptions bad;
  bad.on_floor_max_sigma_z_m = -0.1;
  EXPECT_NE(bad.Check().find("on_floor_max_sigma_z_m"), std::string::npos);
}

TEST(ObjectTrackOptions, BadValuesAreRejected) {
  ObjectTrackOptions o;
  EXPECT_EQ(o.Check(), "");
  o.min_features = 3;
  EXPECT_NE(o.Check(), "");
  o = {};
  o.relocalise_ratio = 0;
  EXPECT_NE(o.Check(), "");
  o = {};
  o.on_floor_max_tilt_deg = -1;
  EXPECT_NE(o.Check(), "");
  o = {};
  o.face_heading_min_fit = 1.5;
  EXPECT_NE(o.Check(), "");
  o = {};
  o.face_heading_drift_deg = 0;
  EXPECT_NE(o.Check(), "");
  o = {};
  o.face_heading_turn_accel_deg_s2 = -1;
  EXPECT_NE(o.Check(), "");
  o = {};
  o.face_heading_recentre_min_share = 1.5;
  EXPECT_NE(o.Check(), "");
  o = {};
  o.travel_min_m = 0;
  EXPECT_NE(o.Check(), "");
  o = {};
  o.travel_heading_min_sigma_deg = 0;
  EXPECT_NE(o.Check(), "");
  o = {};
  o.travel_heading_min_frames = 0;
  EXPECT_NE(o.Check(), "");
  o = {};
  o.min_segment_poses = 0;
  EXPECT_NE(o.Check().find("min_segment_poses"), std::string::npos);
  ObjectTrackerOptions t;
  t.origin = "middle";
  EXPECT_NE(t.Check(), "");
  t = {};
  t.update = "later";
  EXPECT_NE(t.Check(), "");
  EXPECT_THROW(ObjectTracker(StereoRig{}, t), std::invalid_argument);
}

}  // namespace
}  // namespace mmvo
