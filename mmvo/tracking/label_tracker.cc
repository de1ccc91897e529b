#include "mmvo/tracking/label_tracker.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

#include "mmvo/io/check_options.h"
#include "mmvo/io/stopwatch.h"

namespace mmvo {
namespace {

// A mover's box needs this many of its stereo points in the frame: fewer say little of it.
constexpr size_t kMinMoverBoxPoints = 5;

// The box of the points' `trim`..(1 - trim) quantiles along each axis, grown by `margin_m`.
Eigen::AlignedBox3d TrimmedBox(const std::vector<Vec3>& points, double trim, double margin_m) {
  Eigen::AlignedBox3d box;
  std::vector<double> values(points.size());
  const size_t lo = size_t(trim * double(points.size() - 1));
  const size_t hi = points.size() - 1 - lo;
  for (int axis = 0; axis < 3; ++axis) {
    for (size_t i = 0; i < points.size(); ++i) values[i] = points[i][axis];
    std::nth_element(values.begin(), values.begin() + lo, values.end());
    box.min()[axis] = values[lo] - margin_m;
    std::nth_element(values.begin(), values.begin() + hi, values.end());
    box.max()[axis] = values[hi] + margin_m;
  }
  return box;
}

using Clock = std::chrono::steady_clock;

// The size of a set of points: the diagonal of the box from the 10th to the 90th percentile of
// each coordinate (a few wrong points do not inflate it) [m].
double Extent(const std::vector<Vec3>& points) {
  if (points.empty()) return 0;
  Vec3 span;
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<double> v;
    for (const Vec3& p : points) v.push_back(p[axis]);
    std::sort(v.begin(), v.end());
    span[axis] = v[v.size() * 9 / 10] - v[v.size() / 10];
  }
  return span.norm();
}

Vec3 Centroid(const std::vector<Vec3>& points) {
  Vec3 sum = Vec3::Zero();
  for (const Vec3& p : points) sum += p;
  return points.empty() ? sum : Vec3(sum / double(points.size()));
}

// The labels the matched features of `to` take from `from`; -1 where unmatched.
std::vector<int> PassLabels(const std::vector<FeatureMatch>& matches,
                            const std::vector<int>& from_labels, size_t to_features) {
  std::vector<int> labels(to_features, LabelRegistry::kNoLabel);
  for (const FeatureMatch& m : matches) labels[m.to] = from_labels[m.from];
  return labels;
}

// Median normalised residual^2 of the correspondences under a motion.
double MedianResidual2(const std::vector<Correspondence>& c, const std::vector<int>& members,
                       const Pose3& motion) {
  std::vector<double> r;
  r.reserve(members.size());
  for (int i : members) r.push_back(NormalisedResidual2(c[i], motion));
  if (r.empty()) return 0;
  std::nth_element(r.begin(), r.begin() + r.size() / 2, r.end());
  return r[r.size() / 2];
}

// A group of a mover label's features that lies apart from the label's main group.
struct Stray {
  int from = -1;              // the label it was detached from
  std::vector<int> features;  // its features, those without depth included
};

// The groups of each mover label's features that lie apart from its main group (DetachedGroups),
// the features without depth going with the stereo feature nearest to them in the image.
// `with_depth` receives each mover label's stereo features.
std::vector<Stray> FindStrays(const StereoFrame& frame, const std::vector<int>& labels,
                              const std::vector<int>& carried, const LabelSplitOptions& options,
                              std::map<int, std::vector<int>>* with_depth) {
  std::map<int, std::vector<int>> without_depth;
  for (size_t f = 0; f < labels.size(); ++f) {
    const int label = labels[f];
    if (label <= LabelRegistry::kStatic) continue;
    (frame.features[f].HasStereo() ? *with_depth : without_depth)[label].push_back(int(f));
  }
  std::vector<Stray> strays;
  for (const auto& [label, features] : *with_depth) {
    std::vector<Vec3> points;
    std::vector<bool> held;
    for (int f : features) {
      points.push_back(frame.features[f].point_cam);
      held.push_back(carried[f] == label);
    }
    std::map<int, int> stray_of;  // feature -> index into strays
    for (const std::vector<int>& group : DetachedGroups(points, held, options)) {
      Stray stray{label, {}};
      for (int i : group) {
        stray_of[features[i]] = int(strays.size());
        stray.features.push_back(features[i]);
      }
      strays.push_back(std::move(stray));
    }
    if (stray_of.empty()) continue;
    for (int f : without_depth[label]) {
      int nearest = -1;
      double best = 0;
      for (int g : features) {
        const double d = (frame.features[g].pixel - frame.features[f].pixel).squaredNorm();
        if (nearest < 0 || d < best) nearest = g, best = d;
      }
      if (const auto s = stray_of.find(nearest); s != stray_of.end()) {
        strays[s->second].features.push_back(f);
      }
    }
  }
  return strays;
}

}  // namespace

std::string LabelTrackerOptions::Check() const {
  if (keyframe_interval < 1) return "keyframe_interval must be >= 1";
  if (keyframe_min_matches < 0) return "keyframe_min_matches must be >= 0";
  if (keyframe_min_interval < 1 || keyframe_min_interval > keyframe_interval) {
    return "keyframe_min_interval must be in [1, keyframe_interval]";
  }
  if (std::string e = match.Check(); !e.empty()) return "match: " + e;
  if (std::string e = guided_match.Check(); !e.empty()) return "guided_match: " + e;
  if (guided_matching != 0 && guided_matching != 1) return "guided_matching must be 0 or 1";
  if (!(flow_px_per_frame > 0 && max_flow_px >= flow_px_per_frame)) {
    return "flow_px_per_frame must be > 0 and max_flow_px >= flow_px_per_frame";
  }
  if (!(pixel_sigma > 0)) return "pixel_sigma must be > 0";
  if (std::string e = segmentation.Check(); !e.empty()) return "segmentation: " + e;
  if (!(same_motion_chi2 > 0)) return "same_motion_chi2 must be > 0";
  if (!(ego_ratio >= 1)) return "ego_ratio must be >= 1";
  if (std::string e = vote.Check(); !e.empty()) return "vote: " + e;
  if (std::string e = association.Check(); !e.empty()) return "association: " + e;
  if (std::string e = evidence.Check(); !e.empty()) return "evidence: " + e;
  if (std::string e = knn.Check(); !e.empty()) return "knn: " + e;
  if (std::string e = reid.Check(); !e.empty()) return "reid: " + e;
  if (std::string e = focus.Check(); !e.empty()) return "focus: " + e;
  if (scan_baseline_frames < 0 || scan_min_frames < 1) {
    return "scan_baseline_frames must be >= 0 and scan_min_frames >= 1";
  }
  if (std::string e = scan.Check(); !e.empty()) return "scan: " + e;
  if (std::string e = split.Check(); !e.empty()) return "split: " + e;
  if (!(object_extent_m > 0)) return "object_extent_m must be > 0";
  if (retire_after_keyframes < 1) return "retire_after_keyframes must be >= 1";
  if (!(ground_band_m >= 0)) return "ground_band_m must be >= 0";
  if (!(mover_box_margin_m >= 0)) return "mover_box_margin_m must be >= 0";
  if (split_labels != 0 && split_labels != 1) return "split_labels must be 0 or 1";
  if (rescan_confirms != 0 && rescan_confirms != 1) return "rescan_confirms must be 0 or 1";
  if (!(rescan_min_share > 0 && rescan_min_share <= 1)) return "rescan_min_share must be in (0, 1]";
  return "";
}

LabelTracker::LabelTracker(const StereoRig& rig, const LabelTrackerOptions& options)
    : rig_(rig),
      options_((CheckOptions(options, "label tracker options"), options)),
      segmenter_(options.segmentation),
      registry_(options.retire_after_keyframes) {}

FrameLabels LabelTracker::Process(const StereoFrame& frame, const StaticPrediction& prediction,
                                  const std::optional<GroundPlane>& ground) {
  FrameLabels out;
  if (history_.empty()) {
    // The first frame is a key frame; until a segmentation says otherwise, its stereo points
    // are the static world.
    out.keyframe = true;
    std::vector<int> labels(frame.features.size(), LabelRegistry::kNoLabel);
    for (size_t f = 0; f < frame.features.size(); ++f) {
      if (frame.features[f].HasStereo()) labels[f] = LabelRegistry::kStatic;
    }
    registry_.ObserveFrame(frame.index, labels, keyframes_);
    Publish(frame, labels, &out);
    Remember(frame, labels, std::vector<uint8_t>(labels.size(), 1));
    return out;
  }
  auto start = Clock::now();
  const std::vector<FeatureMatch> matches =
      Match(history_.front().frame, frame, prediction ? &prediction : nullptr);
  out.timings.match_ms = MsSince(start);
  out.matched_last_keyframe = int(matches.size());
  ++frames_since_keyframe_;
  out.keyframe = frames_since_keyframe_ >= options_.keyframe_interval ||
                 (int(matches.size()) < options_.keyframe_min_matches &&
                  frames_since_keyframe_ >= options_.keyframe_min_interval);
  if (out.keyframe) {
    LabelKeyframe(frame, matches, prediction, ground, &out);
    return out;
  }
  start = Clock::now();
  std::vector<int> labels = PassLabels(matches, history_.front().labels, frame.features.size());
  LabelNewPoints(frame, &labels);
  std::vector<uint8_t> verified(labels.size(), 0);
  for (const FeatureMatch& m : matches) verified[m.to] = history_.front().verified[m.from];
  LabelFloor(frame, ground, verified, &labels);
  out.timings.vote_ms = MsSince(start);
  registry_.ObserveFrame(frame.index, labels, -1);
  Publish(frame, labels, &out);
  return out;
}

void LabelTracker::LabelKeyframe(const StereoFrame& frame, const std::vector<FeatureMatch>& matches,
                                 const StaticPrediction& prediction,
                                 const std::optional<GroundPlane>& ground, FrameLabels* out) {
  const std::optional<Pose3> static_motion =
      prediction ? prediction(last_keyframe_frame()) : std::nullopt;
  prediction_ = prediction ? &prediction : nullptr;
  std::vector<Correspondence> correspondences;
  correspondences.reserve(matches.size());
  for (const FeatureMatch& m : matches) {
    const FrameFeature &p = history_.front().frame.features[m.from], &q = frame.features[m.to];
    correspondences.push_back(StereoCorrespondence(
        p.point_cam, p.sigma_z_m, q.point_cam, q.sigma_z_m, rig_.left.fx, options_.pixel_sigma));
  }
  auto start = Clock::now();
  const Segmentation segmentation = segmenter_.Segment(correspondences);
  out->timings.segmentation_ms = MsSince(start);
  out->motions = int(segmentation.motions.size());

  std::vector<std::vector<FeatureMatch>> window_matches;
  const std::vector<PassedLabels> passed =
      PassedByWindow(frame, matches, &out->timings.match_ms, &window_matches);
  start = Clock::now();
  const std::vector<LabelVote> votes =
      VoteLabels(int(frame.features.size()), passed, options_.vote);
  out->timings.vote_ms = MsSince(start);

  // Movers whose points are still in view are not lost: a new motion does not continue them.
  std::map<int, int> voted_points;
  for (const LabelVote& v : votes) {
    if (v.Continues(options_.vote) && v.best > LabelRegistry::kStatic) ++voted_points[v.best];
  }
  in_view_.clear();
  for (const auto& [label, count] : voted_points) {
    if (count >= options_.evidence.min_points) in_view_.insert(label);
  }
  start = Clock::now();
  const std::vector<int> cluster_label =
      ClusterLabels(frame, matches, correspondences, segmentation, votes, static_motion);
  out->timings.association_ms = MsSince(start);

  start = Clock::now();
  // Every feature starts with the label its window vote continues; the matched ones then weigh
  // that history against the motion this key-frame pair shows (label_evidence.h).
  std::vector<int> labels(frame.features.size(), LabelRegistry::kNoLabel);
  for (size_t f = 0; f < votes.size(); ++f) {
    if (votes[f].Continues(options_.vote) && registry_.IsLive(votes[f].best)) {
      labels[f] = votes[f].best;
    }
  }
  const std::vector<int> carried = labels;  // the labels the window's votes continue
  KeyframePoints points{
      correspondences, segmentation.labels, cluster_label, segmentation.motions, {}, {}, {}, {}};
  points.voted.reserve(matches.size());
  const Keyframe& newest = history_.front();
  for (const FeatureMatch& m : matches) {
    points.voted.push_back(labels[m.to]);
    points.voted_verified.push_back(newest.labels[m.from] == labels[m.to] &&
                                    newest.verified[m.from]);
  }
  LongBaseline baseline = MakeLongBaseline(frame, ScanKeyframe(frame), window_matches, labels,
                                           prediction, &out->timings.match_ms);
  points.distinct_elsewhere = MoversApart(&baseline, labels);
  for (const auto& [label, stats] : registry_.stats()) {
    if (label > LabelRegistry::kStatic && stats.confirmed && registry_.IsLive(label)) {
      points.still_keeps.insert(label);
    }
  }
  const ResolvedLabels resolved = ResolveLabels(points, options_.evidence);
  std::vector<uint8_t> verified(frame.features.size(), 0);
  for (size_t i = 0; i < matches.size(); ++i) {
    labels[matches[i].to] = resolved.labels[i];
    verified[matches[i].to] = resolved.verified[i];
  }
  std::vector<int> unconfirmed = ConfirmOrReject(matches, points, resolved, &labels);
  DetachStrays(frame, carried, baseline, window_matches, &labels, &verified);
  ScanStatic(frame, baseline, window_matches, carried, &unconfirmed, &labels, &verified);
  for (int label : unconfirmed) registry_.Reject(label);
  LabelNewPoints(frame, &labels);
  LabelFloor(frame, ground, verified, &labels);
  out->timings.vote_ms += MsSince(start);

  ++keyframes_;
  frames_since_keyframe_ = 0;
  registry_.ObserveFrame(frame.index, labels, keyframes_);
  registry_.RetireUnseen(keyframes_);
  RememberAppearance(frame, labels);
  Publish(frame, labels, out);
  Remember(frame, labels, std::move(verified));
  prediction_ = nullptr;
}

std::vector<int> LabelTracker::ConfirmOrReject(const std::vector<FeatureMatch>& matches,
                                               const KeyframePoints& points,
                                               const ResolvedLabels& resolved,
                                               std::vector<int>* labels) {
  // Candidates of earlier key frames: confirmed when they hold a cluster of their own again or
  // their points still move apart from their clusters; else they were no motion.
  const std::vector<int>& held = points.cluster_label;
  std::vector<int> unconfirmed;
  for (int label : registry_.CandidatesBefore(keyframes_ + 1)) {
    const bool holds_cluster = std::find(held.begin(), held.end(), label) != held.end();
    const auto distinct = resolved.distinct.find(label);
    if (holds_cluster || (distinct != resolved.distinct.end() && distinct->second)) {
      registry_.Confirm(label);
      continue;
    }
    unconfirmed.push_back(label);
    std::vector<int> cluster_of_feature(labels->size(), -1);
    for (size_t i = 0; i < matches.size(); ++i)
      cluster_of_feature[matches[i].to] = points.cluster[i];
    for (size_t f = 0; f < labels->size(); ++f) {
      if ((*labels)[f] != label) continue;
      const int cluster = cluster_of_feature[f];
      const int back = cluster >= 0 ? held[cluster] : LabelRegistry::kNoLabel;
      (*labels)[f] = back == label ? LabelRegistry::kNoLabel : back;
    }
  }
  return unconfirmed;
}

void LabelTracker::Publish(const StereoFrame& frame, const std::vector<int>& labels,
                           FrameLabels* out) const {
  // A candidate is not shown until it is confirmed: its points have no label meanwhile.
  out->labels = labels;
  out->static_usable.assign(labels.size(), 0);
  for (size_t f = 0; f < labels.size(); ++f) {
    int& label = out->labels[f];
    if (label > LabelRegistry::kStatic && registry_.IsCandidate(label)) {
      label = LabelRegistry::kNoLabel;
      continue;
    }
    // A focus feature without a label most likely lies on the small mover its region is for.
    const bool unlabelled_usable = !frame.FromFocus(f);
    out->static_usable[f] =
        label == LabelRegistry::kStatic || (label == LabelRegistry::kNoLabel && unlabelled_usable);
  }
  if (options_.mover_box_margin_m > 0) LeaveOutMoverBoxes(frame, options_.mover_box_margin_m, out);
}

void LeaveOutMoverBoxes(const StereoFrame& frame, double margin_m, FrameLabels* out) {
  std::map<int, std::vector<Vec3>> points;
  for (size_t f = 0; f < out->labels.size(); ++f) {
    if (out->labels[f] > LabelRegistry::kStatic && frame.features[f].HasStereo()) {
      points[out->labels[f]].push_back(frame.features[f].point_cam);
    }
  }
  std::vector<Eigen::AlignedBox3d> boxes;
  for (auto& [label, label_points] : points) {
    if (label_points.size() < kMinMoverBoxPoints) continue;
    boxes.push_back(TrimmedBox(label_points, 0.05, margin_m));
  }
  for (size_t f = 0; f < out->labels.size() && !boxes.empty(); ++f) {
    if (!out->static_usable[f] || !frame.features[f].HasStereo()) continue;
    for (const Eigen::AlignedBox3d& box : boxes) {
      if (box.contains(frame.features[f].point_cam)) out->static_usable[f] = 0;
    }
  }
}

DescriptorMatchOptions LabelTracker::MatchOptions(const StereoFrame& from,
                                                  const StereoFrame& to) const {
  DescriptorMatchOptions o = options_.match;
  const int gap = std::max(1, to.index - from.index);
  o.max_flow_px = std::min(options_.max_flow_px, options_.flow_px_per_frame * gap);
  return o;
}

std::vector<FeatureMatch> LabelTracker::Match(const StereoFrame& from, const StereoFrame& to,
                                              const StaticPrediction* prediction) const {
  const DescriptorMatchOptions unguided = MatchOptions(from, to);
  const std::optional<Pose3> motion = prediction && *prediction && options_.guided_matching
                                          ? (*prediction)(from.index)
                                          : std::nullopt;
  if (!motion) return MatchFeatures(from, to, unguided);
  return MatchFeaturesGuided(from, to, rig_, *motion, options_.guided_match, unguided);
}

const LabelTracker::Keyframe* LabelTracker::ScanKeyframe(const StereoFrame& frame) const {
  if (options_.scan_baseline_frames == 0 || history_.empty()) return nullptr;
  for (const Keyframe& k : history_) {
    if (frame.index - k.frame.index >= options_.scan_baseline_frames) return &k;
  }
  const Keyframe& oldest = history_.back();
  return frame.index - oldest.frame.index >= options_.scan_min_frames ? &oldest : nullptr;
}

std::vector<PassedLabels> LabelTracker::PassedByWindow(
    const StereoFrame& frame, const std::vector<FeatureMatch>& to_newest, double* match_ms,
    std::vector<std::vector<FeatureMatch>>* window_matches) const {
  window_matches->clear();
  std::vector<PassedLabels> passed;
  for (size_t j = 0; j < WindowSize(); ++j) {
    const Keyframe& keyframe = history_[j];
    if (j == 0) {
      passed.push_back(PassLabels(to_newest, keyframe.labels, frame.features.size()));
      window_matches->push_back(to_newest);
      continue;
    }
    // Older key frames are farther in time: the features may have moved farther.
    const auto start = Clock::now();
    const std::vector<FeatureMatch> matches = Match(keyframe.frame, frame, prediction_);
    *match_ms += MsSince(start);
    passed.push_back(PassLabels(matches, keyframe.labels, frame.features.size()));
    window_matches->push_back(std::move(matches));
  }
  return passed;
}

LabelTracker::LongBaseline LabelTracker::MakeLongBaseline(
    const StereoFrame& frame, const Keyframe* scan_keyframe,
    const std::vector<std::vector<FeatureMatch>>& window_matches, const std::vector<int>& labels,
    const StaticPrediction& prediction, double* match_ms) const {
  LongBaseline b;
  if (!scan_keyframe) return b;
  const StereoFrame& old = scan_keyframe->frame;
  std::vector<FeatureMatch> matches;
  for (size_t j = 0; j < window_matches.size(); ++j) {
    if (history_[j].frame.index == old.index) matches = window_matches[j];
  }
  if (matches.empty()) {
    const auto start = Clock::now();
    matches = Match(old, frame, prediction ? &prediction : nullptr);
    *match_ms += MsSince(start);
  }
  std::vector<int> static_points;
  for (const FeatureMatch& m : matches) {
    const FrameFeature &p = old.features[m.from], &q = frame.features[m.to];
    if (!p.HasStereo() || !q.HasStereo()) continue;
    if (labels[m.to] == LabelRegistry::kStatic) static_points.push_back(int(b.matches.size()));
    b.matches.push_back(m);
    b.correspondences.push_back(StereoCorrespondence(
        p.point_cam, p.sigma_z_m, q.point_cam, q.sigma_z_m, rig_.left.fx, options_.pixel_sigma));
  }
  // The robot's prediction anchors the static motion: a mover that took the static label
  // moves otherwise over the long baseline, and its points are left out of the fit.
  const std::optional<Pose3> predicted = prediction ? prediction(old.index) : std::nullopt;
  if (predicted) {
    std::erase_if(static_points, [&](int i) {
      return NormalisedResidual2(b.correspondences[i], *predicted) > options_.evidence.inlier_chi2;
    });
  }
  b.valid = FitStaticMotion(b.correspondences, static_points, options_.evidence.inlier_chi2,
                            &b.static_motion);
  return b;
}

std::map<int, bool> LabelTracker::MoversApart(LongBaseline* baseline,
                                              const std::vector<int>& labels) const {
  std::map<int, bool> apart;
  const LongBaseline& b = *baseline;
  if (!b.valid) return apart;
  std::map<int, std::vector<int>> members;
  for (size_t i = 0; i < b.matches.size(); ++i) {
    const int label = labels[b.matches[i].to];
    if (label > LabelRegistry::kStatic) members[label].push_back(int(i));
  }
  for (const auto& [label, points] : members) {
    Pose3 own;
    apart[label] = MovesApart(b.correspondences, points, b.static_motion, options_.scan, &own);
    if (apart[label]) baseline->mover_motions[label] = own;
  }
  return apart;
}

void LabelTracker::ScanStatic(const StereoFrame& frame, const LongBaseline& b,
                              const std::vector<std::vector<FeatureMatch>>& window_matches,
                              const std::vector<int>& carried, std::vector<int>* unconfirmed,
                              std::vector<int>* labels, std::vector<uint8_t>* verified) {
  if (!b.valid) return;
  ShedStaticPoints(b, window_matches, labels, verified);
  std::vector<int> candidates;
  for (size_t i = 0; i < b.matches.size(); ++i) {
    if ((*labels)[b.matches[i].to] == LabelRegistry::kStatic) candidates.push_back(int(i));
  }
  std::vector<int> taken(labels->begin(), labels->end());
  std::sort(taken.begin(), taken.end());
  taken.erase(std::unique(taken.begin(), taken.end()), taken.end());
  const std::vector<ScannedMover> scanned =
      ScanForMovers(b.correspondences, candidates, b.static_motion, options_.scan);
  // Features of this key frame that join `label`; the window's key frames learn it too (the
  // scan saw them move over the whole baseline).
  const auto join = [&](const std::vector<int>& members, int label) {
    std::vector<int> now(labels->size(), LabelRegistry::kNoLabel);
    for (int i : members) {
      const int f = b.matches[i].to;
      (*labels)[f] = label, (*verified)[f] = 1, now[f] = label;
    }
    LearnInWindow(window_matches, now, *verified,
                  [](int old, int) { return old == LabelRegistry::kStatic; });
  };
  std::map<int, Pose3> motions = b.mover_motions;  // per mover label over the baseline
  for (const ScannedMover& mover : scanned) {
    std::vector<int> features;
    for (int i : mover.members) features.push_back(b.matches[i].to);
    int label = -1;
    for (const auto& [known, motion] : b.mover_motions) {
      if (registry_.IsLive(known) &&
          MedianResidual2(b.correspondences, mover.members, motion) <= options_.same_motion_chi2) {
        label = known;  // more points of a mover already known
        break;
      }
    }
    if (label < 0 && options_.rescan_confirms) {
      label = FoundAgain(features, carried, unconfirmed);
      if (label >= 0) motions.emplace(label, mover.motion), taken.push_back(label);
    }
    if (label < 0) {
      label = NewOrRecognised(frame, features, taken), taken.push_back(label);
      motions.emplace(label, mover.motion);
    }
    join(mover.members, label);
  }
  // Each mover then takes the static points next to it that move with it.
  for (const auto& [label, motion] : motions) {
    // A candidate not confirmed yet does not grow: it may be no motion.
    if (!registry_.IsLive(label) || registry_.IsCandidate(label)) continue;
    std::vector<int> own, still_static;
    for (size_t i = 0; i < b.matches.size(); ++i) {
      const int l = (*labels)[b.matches[i].to];
      if (l == label) own.push_back(int(i));
      if (l == LabelRegistry::kStatic) still_static.push_back(int(i));
    }
    join(GrowMover(b.correspondences, own, still_static, motion, b.static_motion, options_.scan),
         label);
  }
}

int LabelTracker::FoundAgain(const std::vector<int>& features, const std::vector<int>& carried,
                             std::vector<int>* unconfirmed) {
  const int label = CarriedCandidate(features, carried, *unconfirmed, options_.rescan_min_share);
  if (label < 0) return -1;
  registry_.Confirm(label);
  std::erase(*unconfirmed, label);
  return label;
}

void LabelTracker::DetachStrays(const StereoFrame& frame, const std::vector<int>& carried,
                                const LongBaseline& b,
                                const std::vector<std::vector<FeatureMatch>>& window_matches,
                                std::vector<int>* labels, std::vector<uint8_t>* verified) {
  // Without the long baseline nothing tells a stray from its body.
  if (!options_.split_labels || !b.valid) return;
  std::map<int, std::vector<int>> with_depth;
  const std::vector<Stray> strays =
      FindStrays(frame, *labels, carried, options_.split, &with_depth);
  if (strays.empty()) return;
  std::vector<int> in_baseline(labels->size(), -1);  // feature -> long-baseline correspondence
  for (size_t i = 0; i < b.matches.size(); ++i) in_baseline[b.matches[i].to] = int(i);
  // Per label, the long-baseline correspondences of its points that stay (its main group).
  std::vector<uint8_t> is_stray(labels->size(), 0);
  for (const Stray& stray : strays) {
    for (int f : stray.features) is_stray[f] = 1;
  }
  std::map<int, std::vector<int>> main_members;
  for (const auto& [label, features] : with_depth) {
    for (int f : features) {
      if (!is_stray[f] && in_baseline[f] >= 0) main_members[label].push_back(in_baseline[f]);
    }
  }
  std::vector<int> taken(labels->begin(), labels->end());
  std::sort(taken.begin(), taken.end());
  taken.erase(std::unique(taken.begin(), taken.end()), taken.end());
  std::vector<int> now(labels->size(), LabelRegistry::kNoLabel);  // the strays' new labels
  std::vector<int> was(labels->size(), LabelRegistry::kNoLabel);
  for (const Stray& stray : strays) {
    std::vector<int> members;
    for (int f : stray.features) {
      if (in_baseline[f] >= 0) members.push_back(in_baseline[f]);
    }
    // A stray that moves with its label's main group over the long baseline is the same body,
    // seen apart (a large box's sparse faces): it stays. So does one of a mover with no motion
    // of its own there (it stands still): nothing tells the two apart.
    Pose3 body_motion;
    if (members.empty() || !b.mover_motions.count(stray.from) ||
        !FitStaticMotion(b.correspondences, main_members[stray.from], options_.evidence.inlier_chi2,
                         &body_motion) ||
        MedianResidual2(b.correspondences, members, body_motion) <= options_.same_motion_chi2) {
      continue;
    }
    // A stray that moves apart from the static world over the long baseline is a body of its
    // own (or a mover lost lately); one that does not is the static world's.
    Pose3 motion;
    int label = LabelRegistry::kStatic;
    if (int(members.size()) >= options_.scan.min_points &&
        MovesApart(b.correspondences, members, b.static_motion, options_.scan, &motion)) {
      label = NewOrRecognised(frame, stray.features, taken), taken.push_back(label);
    }
    for (int f : stray.features) {
      (*labels)[f] = label, was[f] = stray.from, now[f] = label;
      (*verified)[f] = label != LabelRegistry::kStatic && in_baseline[f] >= 0;
    }
  }
  // The window's key frames learn it too: their votes would bring the old label back.
  LearnInWindow(window_matches, now, *verified, [&](int old, int feature) {
    return old == was[feature] || old == LabelRegistry::kStatic;
  });
}

void LabelTracker::ShedStaticPoints(const LongBaseline& b,
                                    const std::vector<std::vector<FeatureMatch>>& window_matches,
                                    std::vector<int>* labels, std::vector<uint8_t>* verified) {
  std::vector<int> now(labels->size(), LabelRegistry::kNoLabel);  // static where shed
  for (const auto& [label, motion] : b.mover_motions) {
    if (!registry_.IsLive(label) || registry_.IsCandidate(label)) continue;
    std::vector<int> members;
    for (size_t i = 0; i < b.matches.size(); ++i) {
      if ((*labels)[b.matches[i].to] == label) members.push_back(int(i));
    }
    for (int i : ShedStatic(b.correspondences, members, motion, b.static_motion, options_.scan)) {
      const int f = b.matches[i].to;
      (*labels)[f] = LabelRegistry::kStatic, (*verified)[f] = 1, now[f] = LabelRegistry::kStatic;
    }
  }
  // The window's key frames learn it too: their votes for the mover would bring it back.
  LearnInWindow(window_matches, now, *verified,
                [](int old, int) { return old > LabelRegistry::kStatic; });
}

void LabelTracker::LearnInWindow(const std::vector<std::vector<FeatureMatch>>& window_matches,
                                 const std::vector<int>& now, const std::vector<uint8_t>& verified,
                                 const std::function<bool(int old, int feature)>& replaces) {
  for (size_t j = 0; j < window_matches.size(); ++j) {
    for (const FeatureMatch& m : window_matches[j]) {
      if (now[m.to] == LabelRegistry::kNoLabel) continue;
      int& old = history_[j].labels[m.from];
      if (replaces(old, m.to)) {
        old = now[m.to];
        history_[j].verified[m.from] = verified[m.to];
      }
    }
  }
}

std::vector<int> LabelTracker::ClusterLabels(const StereoFrame& frame,
                                             const std::vector<FeatureMatch>& matches,
                                             const std::vector<Correspondence>& correspondences,
                                             const Segmentation& segmentation,
                                             const std::vector<LabelVote>& votes,
                                             const std::optional<Pose3>& static_motion) {
  const int motions = int(segmentation.motions.size());
  std::vector<std::vector<int>> members(motions);  // correspondence indices per cluster
  for (size_t i = 0; i < segmentation.labels.size(); ++i) {
    if (segmentation.labels[i] >= 0) members[segmentation.labels[i]].push_back(int(i));
  }
  std::vector<ClusterEvidence> clusters(motions);
  std::vector<double> extents(motions);
  for (int c = 0; c < motions; ++c) {
    clusters[c].points = int(members[c].size());
    std::vector<Vec3> points;
    for (int i : members[c]) {
      const int f = matches[i].to;
      for (const auto& [label, coefficient] : votes[f].coefficients) {
        if (registry_.IsLive(label)) clusters[c].votes[label] += coefficient;
      }
      points.push_back(correspondences[i].to);
    }
    extents[c] = Extent(points);
  }
  std::vector<ClusterLabel> association(motions);
  if (!static_chosen_ && motions > 0) {
    // No label has a history yet: the static world is the widest cluster, the others are new.
    const int static_cluster = StaticCluster(extents, clusters);
    for (int c = 0; c < motions; ++c) {
      association[c].label = c == static_cluster ? LabelRegistry::kStatic
                             : clusters[c].points >= options_.association.min_new_label_points
                                 ? ClusterLabel::kNew
                                 : ClusterLabel::kNone;
    }
    static_chosen_ = true;
  } else {
    const auto same_motion = [&](int a, int b) {
      return MedianResidual2(correspondences, members[a], segmentation.motions[b]) <=
             options_.same_motion_chi2;
    };
    association = AssociateClusters(clusters, registry_.Live(), same_motion, options_.association);
    const int widest = StaticCluster(extents, clusters);
    int holder = -1;
    for (int c = 0; c < motions; ++c) {
      if (association[c].label == LabelRegistry::kStatic && !association[c].merged) holder = c;
    }
    if (StaticIsAnObject(extents, clusters, holder, widest)) {
      // The static label went to a body the size of an object while a much wider cluster moves
      // otherwise: the static world is the wide one (a near box can outnumber the background's
      // points, never its extent).
      association[widest] = {LabelRegistry::kStatic, false};
      for (int c = 0; c < motions; ++c) {
        ClusterLabel& a = association[c];
        if (c == widest || a.label != LabelRegistry::kStatic) continue;
        a = same_motion(c, widest) ? ClusterLabel{LabelRegistry::kStatic, true}
            : clusters[c].points >= options_.association.min_new_label_points
                ? ClusterLabel{ClusterLabel::kNew, false}
                : ClusterLabel{ClusterLabel::kNone, false};
      }
    }
    if (static_motion) {
      std::vector<double> ego(motions);
      for (int c = 0; c < motions; ++c) {
        ego[c] = MedianResidual2(correspondences, members[c], *static_motion);
      }
      FollowEgoMotion(ego, extents, clusters, &association);
    }
  }
  std::vector<int> labels(motions, LabelRegistry::kNoLabel);
  for (int c = 0; c < motions; ++c) {
    if (association[c].label >= 0) labels[c] = association[c].label;
  }
  for (int c = 0; c < motions; ++c) {
    if (association[c].label == ClusterLabel::kNew) {
      std::vector<int> features;
      for (int i : members[c]) features.push_back(matches[i].to);
      labels[c] = NewOrRecognised(frame, features, labels);
    }
  }
  return labels;
}

bool LabelTracker::StaticIsAnObject(const std::vector<double>& extents,
                                    const std::vector<ClusterEvidence>& clusters, int holder,
                                    int widest) const {
  if (holder < 0 || widest < 0 || widest == holder) return false;
  return extents[holder] < options_.object_extent_m &&
         extents[widest] >= std::max(options_.object_extent_m, 2 * extents[holder]) &&
         clusters[widest].points >= options_.association.min_new_label_points;
}

void LabelTracker::FollowEgoMotion(const std::vector<double>& ego,
                                   const std::vector<double>& extents,
                                   const std::vector<ClusterEvidence>& clusters,
                                   std::vector<ClusterLabel>* association) const {
  const int n = int(ego.size());
  int holder = -1, best = -1;
  for (int c = 0; c < n; ++c) {
    const ClusterLabel& a = (*association)[c];
    if (a.label == LabelRegistry::kStatic && !a.merged) holder = c;
    if (clusters[c].points >= options_.association.min_new_label_points &&
        (best < 0 || ego[c] < ego[best])) {
      best = c;
    }
  }
  if (best < 0 || ego[best] > options_.same_motion_chi2) return;
  // The robot's prediction follows whatever its map holds: it may move the static label only to
  // a cluster at least as wide as the holder, never onto an object-sized one, unless the holder
  // moves otherwise than the robot predicts (the static world cannot).
  if (holder >= 0 && extents[best] < std::min(extents[holder], options_.object_extent_m) &&
      ego[holder] <= options_.same_motion_chi2) {
    return;
  }
  if (holder >= 0 && ego[holder] <= options_.ego_ratio * ego[best]) {
    // The holder follows the robot. A would-be new motion that does too is the static world
    // split by the segmentation.
    for (int c = 0; c < n; ++c) {
      ClusterLabel& a = (*association)[c];
      if (a.label == ClusterLabel::kNew && ego[c] <= options_.same_motion_chi2) {
        a = {LabelRegistry::kStatic, true};
      }
    }
    return;
  }
  // The static world moves as the robot does: the cluster that follows the robot's own motion
  // takes the static label; the others keep it only while they move the same way.
  (*association)[best] = {LabelRegistry::kStatic, false};
  for (int c = 0; c < n; ++c) {
    ClusterLabel& a = (*association)[c];
    if (c == best || a.label != LabelRegistry::kStatic) continue;
    if (ego[c] <= options_.same_motion_chi2) {
      a.merged = true;
    } else {
      a.label = clusters[c].points >= options_.association.min_new_label_points
                    ? ClusterLabel::kNew
                    : ClusterLabel::kNone;
      a.merged = false;
    }
  }
}

int LabelTracker::NewOrRecognised(const StereoFrame& frame, const std::vector<int>& features,
                                  const std::vector<int>& taken) {
  std::map<int, Appearance> lost;
  std::vector<int> held;  // confirmed movers this key frame still shows
  for (const auto& [label, look] : appearance_) {
    const bool shown =
        std::find(taken.begin(), taken.end(), label) != taken.end() || in_view_.count(label);
    const LabelStats& s = registry_.stats().at(label);
    if (!s.confirmed || s.rejected) continue;
    if (shown && registry_.IsLive(label)) held.push_back(label);
    if (!shown && keyframes_ + 1 - look.keyframe <= options_.reid.recall_keyframes) {
      lost.emplace(label, look);
    }
  }
  std::vector<Descriptor> descriptors;
  for (int f : features) descriptors.push_back(frame.features[f].descriptor);
  int recognised = Reidentify(descriptors, lost, options_.reid);
  std::vector<Vec3> points;
  for (int f : features) {
    if (frame.features[f].HasStereo()) points.push_back(frame.features[f].point_cam);
  }
  // Where a mover was last seen, carried into this frame by the robot's motion.
  const auto sightings = [&](const std::vector<int>& labels) {
    std::vector<Sighting> out;
    for (int label : labels) {
      const auto seen = last_seen_.find(label);
      if (seen == last_seen_.end()) continue;
      const std::optional<Pose3> moved = (*prediction_)(seen->second.frame);
      if (moved)
        out.push_back({label, *moved * seen->second.centroid, seen->second.radius_m,
                       std::max(0.0, frame.time_s - seen->second.time_s)});
    }
    return out;
  };
  if (recognised < 0 && prediction_ && !points.empty()) {
    // Not by its look: by where a lost mover was last seen. Else the motion may be more of a
    // mover this key frame shows (the scan and the segmentation may see one body in two
    // groups): by where that one was seen last.
    std::vector<int> lost_labels;
    for (const auto& [label, look] : lost) lost_labels.push_back(label);
    recognised = ReidentifyByPosition(Centroid(points), sightings(lost_labels), options_.reid);
    if (recognised < 0) {
      recognised = ReidentifyByPosition(Centroid(points), sightings(held), options_.reid);
    }
  }
  if (recognised < 0) return registry_.Create(keyframes_ + 1);
  if (!registry_.IsLive(recognised)) registry_.Revive(recognised);
  return recognised;
}

void LabelTracker::RememberAppearance(const StereoFrame& frame, const std::vector<int>& labels) {
  std::map<int, std::vector<Descriptor>> looks;
  std::map<int, std::vector<Vec3>> points;
  for (size_t f = 0; f < labels.size(); ++f) {
    if (labels[f] <= LabelRegistry::kStatic) continue;
    looks[labels[f]].push_back(frame.features[f].descriptor);
    if (frame.features[f].HasStereo()) points[labels[f]].push_back(frame.features[f].point_cam);
  }
  for (const auto& [label, where] : points) {
    if (int(where.size()) >= options_.evidence.min_points) {
      last_seen_[label] = {frame.index, frame.time_s, Centroid(where), Extent(where) / 2};
    }
  }
  for (auto& [label, descriptors] : looks) {
    if (int(descriptors.size()) >= options_.evidence.min_points) {
      AddLook(keyframes_, std::move(descriptors), options_.reid, &appearance_[label]);
    }
  }
  std::erase_if(appearance_, [&](const auto& entry) {
    return keyframes_ - entry.second.keyframe > options_.reid.recall_keyframes ||
           registry_.stats().at(entry.first).rejected;
  });
  std::erase_if(last_seen_, [&](const auto& entry) { return !appearance_.count(entry.first); });
}

void LabelTracker::LabelFloor(const StereoFrame& frame, const std::optional<GroundPlane>& ground,
                              const std::vector<uint8_t>& verified,
                              std::vector<int>* labels) const {
  if (!ground || options_.ground_band_m <= 0) return;
  for (size_t f = 0; f < frame.features.size(); ++f) {
    const FrameFeature& feature = frame.features[f];
    if ((*labels)[f] > LabelRegistry::kStatic && !verified[f] && feature.HasStereo() &&
        std::abs(ground->Height(feature.point_cam)) <= options_.ground_band_m) {
      (*labels)[f] = LabelRegistry::kStatic;
    }
  }
}

void LabelTracker::LabelNewPoints(const StereoFrame& frame, std::vector<int>* labels) const {
  std::vector<Vec3> points, queries;
  std::vector<Vec2> pixels, flat_queries;
  std::vector<int> point_labels, pixel_labels, query_features, flat_features;
  for (size_t f = 0; f < frame.features.size(); ++f) {
    const FrameFeature& feature = frame.features[f];
    const int label = (*labels)[f];
    if (label >= 0) {
      pixels.push_back(feature.pixel);
      pixel_labels.push_back(label);
      if (feature.HasStereo()) points.push_back(feature.point_cam), point_labels.push_back(label);
    } else if (feature.HasStereo()) {
      queries.push_back(feature.point_cam), query_features.push_back(int(f));
    } else {
      flat_queries.push_back(feature.pixel), flat_features.push_back(int(f));
    }
  }
  const std::vector<int> found = KnnLabels(points, point_labels, queries, options_.knn);
  for (size_t q = 0; q < queries.size(); ++q) (*labels)[query_features[q]] = found[q];
  // Features without depth: from the labelled features around them in the image (those just
  // labelled by their 3D neighbours included).
  for (size_t q = 0; q < queries.size(); ++q) {
    if (found[q] >= 0)
      pixels.push_back(frame.features[query_features[q]].pixel), pixel_labels.push_back(found[q]);
  }
  const std::vector<int> flat = ImageKnnLabels(pixels, pixel_labels, flat_queries, options_.knn);
  for (size_t q = 0; q < flat_queries.size(); ++q) (*labels)[flat_features[q]] = flat[q];
}

void LabelTracker::Remember(const StereoFrame& frame, const std::vector<int>& labels,
                            std::vector<uint8_t> verified) {
  // The key frames kept: the vote's window, and the newest one old enough for the scan's
  // baseline at the next key frame with those since.
  history_.push_front({frame, labels, std::move(verified)});
  while (history_.size() > options_.vote.weights.size() &&
         frame.index - history_[history_.size() - 2].frame.index >= options_.scan_baseline_frames) {
    history_.pop_back();
  }
}

}  // namespace mmvo
