#include "mmvo/bench/keyframe_pairs.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include "mmvo/frontend/descriptor_matcher.h"
#include "mmvo/frontend/stereo_frame.h"
#include "mmvo/io/check_options.h"
#include "mmvo/io/frame_files.h"
#include "mmvo/io/image.h"
#include "mmvo/io/input_error.h"
#include "mmvo/io/trajectory.h"
#include "mmvo/pipeline/stereo_sequence.h"

namespace mmvo {
namespace {

namespace fs = std::filesystem;

// Ground truth of the dataset: camera poses per frame, each mover's poses by time.
struct Truth {
  Trajectory cam0;                   // world_from_cam0 per frame
  std::map<int, Trajectory> movers;  // instance id -> world_from_object
};

Truth ReadTruth(const fs::path& dataset, int frames) {
  Truth truth;
  truth.cam0 = ReadTum(dataset / "gt" / "cam0.tum");
  if (int(truth.cam0.size()) != frames) {
    throw InputError((dataset / "gt" / "cam0.tum").string() + ": " +
                     std::to_string(truth.cam0.size()) + " poses for " + std::to_string(frames) +
                     " frames");
  }
  const fs::path objects = dataset / "gt" / "objects";
  if (fs::is_directory(objects)) {
    for (const auto& entry : fs::directory_iterator(objects)) {
      if (entry.path().extension() != ".tum") continue;
      const std::string stem = entry.path().stem().string();
      if (stem.empty() || stem.size() > 5 ||
          !std::all_of(stem.begin(), stem.end(), [](char ch) { return ch >= '0' && ch <= '9'; })) {
        throw InputError(entry.path().string() + ": expected <instance id>.tum");
      }
      truth.movers[std::stoi(stem)] = ReadTum(entry.path());
    }
  }
  return truth;
}

// The mover's pose at a time, if the trajectory has it (within a microsecond).
std::optional<Pose3> PoseAt(const Trajectory& trajectory, double time_s) {
  for (const StampedPose& p : trajectory) {
    if (std::abs(p.time_s - time_s) < 1e-6) return p.pose;
  }
  return std::nullopt;
}

// Motion of body `instance` between frames a and b in camera coordinates (cam_b_from_cam_a),
// and whether it moves relative to the ground.
struct BodyMotion {
  Pose3 cam_b_from_cam_a;
  bool moves_in_world = false;
};

std::optional<BodyMotion> MotionOf(const Truth& truth, int instance, int a, int b,
                                   const KeyframePairOptions& o) {
  const Pose3 cam_b_from_world = truth.cam0[b].pose.inverse();
  const Pose3& world_from_cam_a = truth.cam0[a].pose;
  if (instance == 0) return BodyMotion{cam_b_from_world * world_from_cam_a, false};
  const auto mover = truth.movers.find(instance);
  if (mover == truth.movers.end()) return std::nullopt;
  const auto world_from_object_a = PoseAt(mover->second, truth.cam0[a].time_s);
  const auto world_from_object_b = PoseAt(mover->second, truth.cam0[b].time_s);
  if (!world_from_object_a || !world_from_object_b) return std::nullopt;
  // The box's motion in world coordinates: a point of the box at a to where it is at b.
  const Pose3 world_b_from_world_a = *world_from_object_b * world_from_object_a->inverse();
  const double angle_deg = Eigen::AngleAxisd(world_b_from_world_a.linear()).angle() * 180 / M_PI;
  // Displacement of the box centre, and rotation: both small means it stood still.
  const double shift =
      (world_from_object_b->translation() - world_from_object_a->translation()).norm();
  return BodyMotion{cam_b_from_world * world_b_from_world_a * world_from_cam_a,
                    shift >= o.still_m || angle_deg >= o.still_deg};
}

int InstanceAt(const Image16& instance, const Vec2& pixel) {
  const int x = int(std::floor(pixel.x())), y = int(std::floor(pixel.y()));
  if (x < 0 || y < 0 || x >= instance.width || y >= instance.height) return -1;
  return instance.at(x, y);
}

SegmentationCase PairCase(const StereoSequence& sequence, const StereoFrontend& frontend,
                          const Truth& truth, int a, int b, const KeyframePairOptions& o) {
  const fs::path gt = sequence.folder() / "gt";
  Image8 left, right;
  sequence.Load(a, &left, &right);
  const StereoFrame fa = frontend.Process(left, right, a, sequence.time_s(a));
  sequence.Load(b, &left, &right);
  const StereoFrame fb = frontend.Process(left, right, b, sequence.time_s(b));
  const Image16 instance_a = ReadPng16(gt / "instance_0" / FrameFileName(a, ".png"));
  const Image16 instance_b = ReadPng16(gt / "instance_0" / FrameFileName(b, ".png"));
  const PinholeCamera& camera = sequence.rig().left;
  SegmentationCase result;
  result.name = "rendered/" + sequence.folder().filename().string() + "/" + std::to_string(a) +
                "-" + std::to_string(b);
  std::map<int, int> body_points;
  std::map<int, std::vector<double>> separation;  // per mover: ground's residual at its points
  const auto ground = MotionOf(truth, 0, a, b, o);
  std::map<int, std::optional<BodyMotion>> motions{{0, ground}};
  for (const FeatureMatch& m : MatchFeatures(fa, fb, o.match)) {
    const FrameFeature &p = fa.features[m.from], &q = fb.features[m.to];
    result.correspondences.push_back(StereoCorrespondence(p.point_cam, p.sigma_z_m, q.point_cam,
                                                          q.sigma_z_m, camera.fx, o.pixel_sigma));
    const Correspondence& c = result.correspondences.back();
    int label = InstanceAt(instance_a, p.pixel);
    if (label != InstanceAt(instance_b, q.pixel)) label = Segmentation::kOutlier;
    std::optional<BodyMotion> motion;
    if (label >= 0) {  // the trajectories are searched once per body and pair
      auto known = motions.find(label);
      if (known == motions.end()) {
        known = motions.emplace(label, MotionOf(truth, label, a, b, o)).first;
      }
      motion = known->second;
    }
    // The body's true motion must explain the correspondence within the stated noise: else
    // the match or a stereo depth is wrong, and the point is an outlier for any method.
    if (!motion || NormalisedResidual2(c, motion->cam_b_from_cam_a) > o.truth_chi2) {
      label = Segmentation::kOutlier;
    } else if (label > 0 && !motion->moves_in_world) {
      label = 0;  // standing still: ground
    } else if (label > 0) {
      const Correspondence exact{c.from, motion->cam_b_from_cam_a * c.from, c.sigma, c.sigma_ray};
      separation[label].push_back(std::sqrt(NormalisedResidual2(exact, ground->cam_b_from_cam_a)));
    }
    result.labels.push_back(label);
    if (label >= 0) ++body_points[label];
  }
  for (auto& [body, residuals] : separation) {
    std::nth_element(residuals.begin(), residuals.begin() + residuals.size() / 2, residuals.end());
    if (residuals[residuals.size() / 2] >= o.observable_sigmas) continue;
    // Scored as ground: each point must then fit the ground's motion like any ground point.
    for (size_t i = 0; i < result.labels.size(); ++i) {
      if (result.labels[i] != body) continue;
      const bool fits =
          NormalisedResidual2(result.correspondences[i], ground->cam_b_from_cam_a) <= o.truth_chi2;
      result.labels[i] = fits ? 0 : Segmentation::kOutlier;
      --body_points[body];
      if (fits) ++body_points[0];
    }
    body_points.erase(body);
  }
  for (int& label : result.labels) {
    if (label >= 0 && body_points[label] < o.min_body_points) label = Segmentation::kOutlier;
  }
  for (const auto& [body, count] : body_points) result.motions += count >= o.min_body_points;
  return result;
}

}  // namespace

std::string KeyframePairOptions::Check() const {
  if (interval < 1 || pairs < 1) return "interval >= 1 and pairs >= 1 expected";
  if (std::string e = match.Check(); !e.empty()) return "match: " + e;
  if (!(pixel_sigma > 0 && truth_chi2 > 0)) return "pixel_sigma and truth_chi2 must be > 0";
  if (min_body_points < 3) return "min_body_points must be >= 3";
  if (!(observable_sigmas >= 0)) return "observable_sigmas must be >= 0";
  return "";
}

std::vector<SegmentationCase> KeyframePairCases(const fs::path& dataset,
                                                const KeyframePairOptions& o,
                                                const std::function<void(int, int)>& progress) {
  CheckOptions(o, "key-frame pairs");
  const StereoSequence sequence(dataset);
  const Truth truth = ReadTruth(dataset, sequence.size());
  const StereoFrontend frontend(sequence.rig(), FrontendOptions{});
  const int last_start = sequence.size() - 1 - o.interval;
  if (last_start < 0) {
    throw InputError(dataset.string() + ": " + std::to_string(sequence.size()) +
                     " frames, fewer than one key-frame interval");
  }
  const int pairs = std::min(o.pairs, last_start + 1);
  std::vector<SegmentationCase> cases;
  for (int k = 0; k < pairs; ++k) {
    const int a = pairs == 1 ? 0 : int(std::lround(double(k) * last_start / (pairs - 1)));
    cases.push_back(PairCase(sequence, frontend, truth, a, a + o.interval, o));
    if (progress) progress(k + 1, pairs);
  }
  return cases;
}

}  // namespace mmvo
