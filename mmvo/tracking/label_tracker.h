// Persistent motion labels for every feature of every frame (the paper's continuous motion
// segmentation). Key frames come by the paper's rule; at each one, the 3D-3D correspondences
// of the features matched to the previous key frame are segmented into rigid motions
// (mmvo/segmentation), every feature collects the labels its matches carry in a window of key
// frames (window_vote.h), and the clusters continue the labels their points vote for, or
// start new ones (cluster_association.h). Normal frames take the labels of the features they
// match in the last key frame; new stereo points take their 3D neighbours' (knn_labels.h).
// One tracker follows one sequence; it holds no global state.
#pragma once

#include <algorithm>
#include <cstdint>
#include <deque>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "mmvo/frontend/descriptor_matcher.h"
#include "mmvo/geometry/ground_plane.h"
#include "mmvo/segmentation/permutation_segmenter.h"
#include "mmvo/tracking/cluster_association.h"
#include "mmvo/tracking/focus_regions.h"
#include "mmvo/tracking/knn_labels.h"
#include "mmvo/tracking/label_evidence.h"
#include "mmvo/tracking/label_registry.h"
#include "mmvo/tracking/label_split.h"
#include "mmvo/tracking/motion_scan.h"
#include "mmvo/tracking/reidentify.h"
#include "mmvo/tracking/window_vote.h"

namespace mmvo {

struct LabelTrackerOptions {
  int keyframe_interval = 5;       // a key frame at least every this many frames (paper)
  int keyframe_min_matches = 500;  // or sooner when fewer features match the last one (paper)
  int keyframe_min_interval = 3;   // but never sooner than this many frames after the last one:
                                   // a one-frame baseline shows no motion to segment (ours; the
                                   // paper's 500 counts libviso2 matches, ours are stricter)
  DescriptorMatchOptions match;    // descriptor matches to the key frames; its max_flow_px is
                                   // replaced by flow_px_per_frame times the frame gap
  int guided_matching = 0;         // 1: where the robot's prediction is known, features are first
                                   // looked for where the static world's motion puts them
                                   // (MatchFeaturesGuided), then as `match` says; 0: `match` only
                                   // (more matches in a turn, but on the paper sequences more ID
                                   // switches: docs/notes/2026-12-tracking-tuning.md)
  ProjectionMatchOptions guided_match{8, 50, 0.8};  // the window around the prediction [px],
                                                    // descriptor distance [bits], ratio
  double flow_px_per_frame = 12;  // how far a feature may move per frame: a tight gate for
                                  // near frames keeps the ratio test from failing on far
                                  // look-alikes [px per frame]
  double max_flow_px = 120;       // the gate never exceeds this (old window key frames) [px]
  double pixel_sigma = 0.5;       // feature position noise of the correspondences [px]
  PermutationSegmenterOptions segmentation;
  double ego_ratio = 4;             // the static label moves to the cluster that the robot's
                                    // predicted motion explains this many times better (median
                                    // residual^2) than the cluster holding it [ratio]
  double same_motion_chi2 = 11.34;  // a cluster moves with another one's motion when the median
                                    // normalised residual^2 of its points under that motion is
                                    // below this (chi-square, 3 dof, 99 %) [chi-square]
  WindowVoteOptions vote;
  ClusterAssociationOptions association;
  LabelEvidenceOptions evidence;
  KnnLabelOptions knn;
  ReidOptions reid;    // a new motion that looks like a mover lost lately continues its label
  FocusOptions focus;  // small movers' boxes: more corners there in the next frame (the
                       // pipeline's, focus_regions.h)
  int scan_baseline_frames = 15;   // the long baseline of the motion scan and of the movers'
                                   // separation test: the newest key frame at least this many
                                   // frames old (0: no scan) [frames]
  int scan_min_frames = 10;        // before one is that old: the oldest key frame, if at least this
                                   // old [frames]
  MotionScanOptions scan;          // slow and small movers over the long baseline (motion_scan.h)
  int split_labels = 1;            // 1: a mover's points that lie apart from its main group and
                                   // move otherwise are a body of their own or static
                                   // (DetachStrays); 0: off
  LabelSplitOptions split;         // what lies apart (label_split.h)
  int rescan_confirms = 1;         // 1: a candidate the next key frame does not confirm is
                                   // confirmed when the motion scan finds a group there again
                                   // (FoundAgain: a far, small body); 0: off
  double rescan_min_share = 0.33;  // the share of that group's features that carried the
                                   // candidate (a far body's features come and go) [0..1]
  double object_extent_m = 2.5;    // clusters smaller than this may be objects; the static
                                   // world is the widest cluster (extent: the diagonal of its
                                   // points' 10-90 % box) [m]
  int retire_after_keyframes = 10;  // a label no key frame carried for this many retires
  double ground_band_m = 0.02;      // a stereo point this close to the floor (where the robot's
                                    // predicted pose puts it, Process' `ground`) whose mover label
                                    // only its neighbours gave it (kNN) is static: the floor does
                                    // not move, and what moves stands on it; 0: no floor prior [m]
  double mover_box_margin_m = 0;    // > 0: a static or unlabelled stereo point inside a mover's
                                    // box (its frame points' 5-95 % extent in the camera, grown by
                                    // this) is not used for the robot's pose; a mover that stops
                                    // loses points to the static label, which move when it goes
                                    // on; off by default (docs/tracking.md: mixed figures) [m]
  std::string Check() const;        // empty when valid
};

// The robot's own prediction of how static points move from an earlier frame into the frame
// being labelled (to = motion * from): its odometry's pose of the earlier frame and its
// constant-velocity prediction of this one. Empty (std::nullopt) where it has none.
using StaticPrediction = std::function<std::optional<Pose3>(int earlier_frame)>;

struct TrackerTimings {
  double match_ms = 0;         // descriptor matching to the key frames
  double segmentation_ms = 0;  // motion segmentation on key frames
  double vote_ms = 0;          // window vote and kNN labels
  double association_ms = 0;   // clusters to labels
};

struct FrameLabels {
  std::vector<int> labels;  // per feature of the frame: a label >= 0, or -1 (none)
  // Per feature: whether the robot's odometry may use it, i.e. it is static or has no label
  // and is no point of a candidate mover (candidates are shown as -1 until confirmed). The
  // points without a label are mostly static ones new to the view or without depth; a mover's
  // are rare among them, and the odometry's robust fit outvotes those few.
  std::vector<uint8_t> static_usable;
  bool keyframe = false;
  int matched_last_keyframe = 0;  // features matched to the last key frame
  int motions = -1;               // motions the segmentation found (key frames only)
  TrackerTimings timings;
};

// Clears `static_usable` of the stereo points inside the box of a mover's points in `frame`
// (its labels in `labels->labels`, at least five stereo points: their 5-95 % extent along each
// camera axis, grown by `margin_m`).
void LeaveOutMoverBoxes(const StereoFrame& frame, double margin_m, FrameLabels* labels);

class LabelTracker {
 public:
  // Throws std::invalid_argument for invalid options.
  LabelTracker(const StereoRig& rig, const LabelTrackerOptions& options);
  // Labels of the next frame of the sequence (frames in order). `prediction`, when given, is
  // the robot's own (its odometry on the static label): the static world is what moves so, and
  // a cluster that does is static whatever its votes.
  // `ground`, when given, is the floor under the robot's prediction (options.ground_band_m).
  FrameLabels Process(const StereoFrame& frame, const StaticPrediction& prediction = {},
                      const std::optional<GroundPlane>& ground = std::nullopt);
  // The frame index of the last key frame, -1 before the first frame.
  int last_keyframe_frame() const { return history_.empty() ? -1 : history_.front().frame.index; }
  const LabelRegistry& registry() const { return registry_; }
  int keyframes() const { return keyframes_; }

 private:
  struct Keyframe {
    StereoFrame frame;
    std::vector<int> labels;  // the tracker's own, candidates included
    // Per feature: its label is backed by its motion (a cluster, the fit to its mover, the
    // scan, carried while the point keeps its history), not only by its neighbours (kNN).
    std::vector<uint8_t> verified;
  };
  // The key frame of the long baseline for `frame`, or null (see scan_baseline_frames).
  const Keyframe* ScanKeyframe(const StereoFrame& frame) const;
  // Matches between two frames, guided by the robot's prediction when there is one.
  std::vector<FeatureMatch> Match(const StereoFrame& from, const StereoFrame& to,
                                  const StaticPrediction* prediction) const;
  // The match options between two frames: the flow gate grows with their gap.
  DescriptorMatchOptions MatchOptions(const StereoFrame& from, const StereoFrame& to) const;
  void LabelKeyframe(const StereoFrame& frame, const std::vector<FeatureMatch>& matches,
                     const StaticPrediction& prediction, const std::optional<GroundPlane>& ground,
                     FrameLabels* out);
  // Per current feature, the label its match carries in each window key frame, newest first;
  // `window_matches` receives the matches to each window key frame.
  std::vector<PassedLabels> PassedByWindow(
      const StereoFrame& frame, const std::vector<FeatureMatch>& to_newest, double* match_ms,
      std::vector<std::vector<FeatureMatch>>* window_matches) const;
  // The long baseline: correspondences from the scan's key frame, the static motion over it
  // and, per mover label of `labels`, whether its points move apart from it.
  struct LongBaseline {
    std::vector<FeatureMatch> matches;
    std::vector<Correspondence> correspondences;
    Pose3 static_motion;
    bool valid = false;
    std::map<int, Pose3> mover_motions;  // per mover label apart from the static motion
  };
  LongBaseline MakeLongBaseline(const StereoFrame& frame, const Keyframe* keyframe,
                                const std::vector<std::vector<FeatureMatch>>& window_matches,
                                const std::vector<int>& labels, const StaticPrediction& prediction,
                                double* match_ms) const;
  std::map<int, bool> MoversApart(LongBaseline* baseline, const std::vector<int>& labels) const;
  // The groups of static points that the scan finds moving apart join the mover whose motion
  // they share, or become new candidates; the window's key frames learn their label too (the
  // scan saw them move over the whole baseline).
  // A confirmed mover's points that move with the static world over the long baseline, and not
  // with the mover, take the static label (ShedStatic), here and in the window's key frames.
  void ShedStaticPoints(const LongBaseline& baseline,
                        const std::vector<std::vector<FeatureMatch>>& window_matches,
                        std::vector<int>* labels, std::vector<uint8_t>* verified);
  // With split_labels: each group of a mover's features that lies apart from its main group
  // (DetachedGroups; `carried`: per feature, the label its window vote continues) and does not
  // move with the main group over the long baseline leaves the label, here and in the window's
  // key frames. It is a new motion (NewOrRecognised) when it moves apart from the static world,
  // else static.
  void DetachStrays(const StereoFrame& frame, const std::vector<int>& carried,
                    const LongBaseline& baseline,
                    const std::vector<std::vector<FeatureMatch>>& window_matches,
                    std::vector<int>* labels, std::vector<uint8_t>* verified);
  // The window's key frames learn the labels this key frame gave anew (`now`, per feature; -1:
  // none) with their `verified` flags, where a key frame's label `old` of the feature's match
  // `replaces` says so: their votes would otherwise bring the old label back.
  void LearnInWindow(const std::vector<std::vector<FeatureMatch>>& window_matches,
                     const std::vector<int>& now, const std::vector<uint8_t>& verified,
                     const std::function<bool(int old, int feature)>& replaces);
  // `carried`: per feature, the label its window vote continues; `unconfirmed`: the candidates
  // this key frame did not confirm (ConfirmOrReject). With rescan_confirms, a group the scan
  // finds whose features carried one of them confirms it (FoundAgain) and leaves the list.
  void ScanStatic(const StereoFrame& frame, const LongBaseline& baseline,
                  const std::vector<std::vector<FeatureMatch>>& window_matches,
                  const std::vector<int>& carried, std::vector<int>* unconfirmed,
                  std::vector<int>* labels, std::vector<uint8_t>* verified);
  // The candidate of `unconfirmed` that `features` carried (CarriedCandidate), confirmed and
  // taken off the list; -1 if none.
  int FoundAgain(const std::vector<int>& features, const std::vector<int>& carried,
                 std::vector<int>* unconfirmed);
  // The labels the clusters take (-1: none), new labels created.
  std::vector<int> ClusterLabels(const StereoFrame& frame, const std::vector<FeatureMatch>& matches,
                                 const std::vector<Correspondence>& correspondences,
                                 const Segmentation& segmentation,
                                 const std::vector<LabelVote>& votes,
                                 const std::optional<Pose3>& static_motion);
  // Candidates of earlier key frames: confirmed, or their points given back and the label
  // returned (the caller rejects it unless the scan finds it again).
  std::vector<int> ConfirmOrReject(const std::vector<FeatureMatch>& matches,
                                   const KeyframePoints& points, const ResolvedLabels& resolved,
                                   std::vector<int>* labels);
  // The labels shown (candidates hidden as -1) and the features the robot's odometry may use.
  void Publish(const StereoFrame& frame, const std::vector<int>& labels, FrameLabels* out) const;
  void LabelNewPoints(const StereoFrame& frame, std::vector<int>* labels) const;
  // Points on the floor whose mover label no motion backed (`verified`) take the static label.
  void LabelFloor(const StereoFrame& frame, const std::optional<GroundPlane>& ground,
                  const std::vector<uint8_t>& verified, std::vector<int>* labels) const;
  // Moves the static label to the cluster that follows the robot's predicted motion (`ego`: per
  // cluster, the median residual^2 under it) when the holder does not.
  void FollowEgoMotion(const std::vector<double>& ego, const std::vector<double>& extents,
                       const std::vector<ClusterEvidence>& clusters,
                       std::vector<ClusterLabel>* association) const;
  // Whether the static label's holder is object-sized while the widest cluster is much wider.
  bool StaticIsAnObject(const std::vector<double>& extents,
                        const std::vector<ClusterEvidence>& clusters, int holder, int widest) const;
  // The label a new motion continues when it is a mover lost lately, else a new candidate.
  int NewOrRecognised(const StereoFrame& frame, const std::vector<int>& features,
                      const std::vector<int>& taken);
  void RememberAppearance(const StereoFrame& frame, const std::vector<int>& labels);
  void Remember(const StereoFrame& frame, const std::vector<int>& labels,
                std::vector<uint8_t> verified);

  StereoRig rig_;
  LabelTrackerOptions options_;
  PermutationSegmenter segmenter_;
  LabelRegistry registry_;
  // Key frames, newest first: the vote's window (the first WindowSize()), then the scan's.
  std::deque<Keyframe> history_;
  size_t WindowSize() const { return std::min(history_.size(), options_.vote.weights.size()); }
  std::map<int, Appearance> appearance_;  // each mover's looks over its last key frames
  struct LastSeen {
    int frame = -1;                // the key frame's frame index
    double time_s = 0;             // its capture time [s]
    Vec3 centroid = Vec3::Zero();  // its points' centre in that key frame's camera [m]
    double radius_m = 0;
  };
  std::map<int, LastSeen> last_seen_;             // each mover's place at its last key frame
  const StaticPrediction* prediction_ = nullptr;  // the current key frame's, while labelling
  std::set<int> in_view_;  // movers the current key frame's votes still carry
  int keyframes_ = 0;
  int frames_since_keyframe_ = 0;
  bool static_chosen_ = false;
};

}  // namespace mmvo
