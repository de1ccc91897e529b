#include "mmvo/bench/segmentation_benchmark.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <stdexcept>

#include "mmvo/geometry/assignment.h"
#include "mmvo/io/stopwatch.h"
#include "mmvo/segmentation/synthetic_correspondences.h"

namespace mmvo {
namespace {

constexpr double kDegree = M_PI / 180;

// Uniform in [lo, hi) from raw mt19937 words (bit-exact everywhere).
double Uniform(std::mt19937& g, double lo, double hi) {
  return lo + (hi - lo) * (double(g()) + 0.5) / 4294967296.0;
}

// The camera's own motion between two key frames, seen by the static background (points 3-9 m
// ahead): about 0.15 m forward and a few degrees of turn.
SyntheticMotionSpec Background(std::mt19937& g, int points) {
  return {points, Vec3(0, 0, 6), 3.0, Vec3(Uniform(g, -0.03, 0.03), 0, Uniform(g, -0.2, -0.1)),
          Vec3(0, Uniform(g, -4, 4) * kDegree, 0)};
}

// An object 2-4.5 m ahead, 0.3-0.5 m in half size, with a clearly different motion.
SyntheticMotionSpec Object(std::mt19937& g, int points, double x) {
  const Vec3 axis = Vec3(Uniform(g, -1, 1), Uniform(g, -1, 1), Uniform(g, -1, 1)).normalized();
  const Vec3 direction =
      Vec3(Uniform(g, -1, 1), Uniform(g, -0.3, 0.3), Uniform(g, -1, 1)).normalized();
  return {points, Vec3(x, Uniform(g, -0.4, 0.4), Uniform(g, 2, 4.5)), Uniform(g, 0.3, 0.5),
          Uniform(g, 0.15, 0.4) * direction, Uniform(g, 2, 10) * kDegree * axis};
}

// `count` objects spread across the view.
void AddObjects(std::mt19937& g, int count, int points, SyntheticSegmentationOptions* o) {
  for (int k = 0; k < count; ++k) {
    const double x = count == 1 ? Uniform(g, -1.5, 1.5) : -2.5 + 5.0 * k / (count - 1);
    o->motions.push_back(Object(g, points, x));
  }
}

SegmentationCase MakeCase(const std::string& name, const SyntheticSegmentationOptions& o) {
  SyntheticSegmentationCase made = MakeSyntheticCase(o);
  return {name, std::move(made.correspondences), std::move(made.labels), int(o.motions.size())};
}

// Motion spec of `base` followed by an extra motion `extra` about the object's centre.
SyntheticMotionSpec Compose(const SyntheticMotionSpec& base, const Vec3& centre,
                            const Vec3& extra_rotation, const Vec3& extra_translation, int points,
                            double extent) {
  // to_from_from motions (synthetic_correspondences.h): the base's, then the extra one.
  Pose3 base_to_from_from = Pose3::Identity(), extra_to_from_from = Pose3::Identity();
  if (base.rotation_axis_angle.norm() > 0) {
    base_to_from_from.linear() =
        Eigen::AngleAxisd(base.rotation_axis_angle.norm(), base.rotation_axis_angle.normalized())
            .toRotationMatrix();
  }
  base_to_from_from.translation() = base.translation;
  if (extra_rotation.norm() > 0) {
    extra_to_from_from.linear() =
        Eigen::AngleAxisd(extra_rotation.norm(), extra_rotation.normalized()).toRotationMatrix();
  }
  extra_to_from_from.translation() =
      centre - extra_to_from_from.linear() * centre + extra_translation;
  const Pose3 to_from_from = base_to_from_from * extra_to_from_from;
  const Eigen::AngleAxisd rotation(to_from_from.linear());
  return {points, centre, extent, to_from_from.translation(), rotation.angle() * rotation.axis()};
}

}  // namespace

std::vector<SegmentationCase> SyntheticSegmentationCases(int seeds, const BenchmarkNoise& noise) {
  std::vector<SegmentationCase> cases;
  for (int seed = 1; seed <= seeds; ++seed) {
    const std::string tail = "/seed_" + std::to_string(seed);
    auto options = [&](uint32_t kind) {
      SyntheticSegmentationOptions o;
      o.sigma_at_1m = noise.depth_at_1m;
      o.lateral_sigma_at_1m = noise.lateral_at_1m;
      o.seed = 1000 * kind + seed;
      return o;
    };
    for (int motions = 1; motions <= 6; ++motions) {
      SyntheticSegmentationOptions o = options(motions);
      std::mt19937 g(o.seed);
      o.motions.push_back(Background(g, 500));
      AddObjects(g, motions - 1, 100, &o);
      cases.push_back(MakeCase("motions_" + std::to_string(motions) + tail, o));
    }
    for (int percent : {0, 10, 20, 30}) {
      SyntheticSegmentationOptions o = options(10 + percent);
      std::mt19937 g(o.seed);
      o.motions.push_back(Background(g, 500));
      AddObjects(g, 2, 120, &o);
      o.outlier_share = percent / 100.0;
      cases.push_back(MakeCase("outliers_" + std::to_string(percent) + tail, o));
    }
    {  // An object moving 0.1 m (about 8 sigma at 2 m) differently from the background.
      SyntheticSegmentationOptions o = options(50);
      std::mt19937 g(o.seed);
      o.motions.push_back(Background(g, 500));
      const Vec3 centre(Uniform(g, -1, 1), 0, 2);
      const Vec3 nudge = 0.1 * Vec3(Uniform(g, -1, 1), 0, Uniform(g, -1, 1)).normalized();
      o.motions.push_back(Compose(o.motions[0], centre, Vec3::Zero(), nudge, 120, 0.3));
      cases.push_back(MakeCase("slightly_different" + tail, o));
    }
    {  // 20 points beside a 1000-point background.
      SyntheticSegmentationOptions o = options(60);
      std::mt19937 g(o.seed);
      o.motions.push_back(Background(g, 1000));
      SyntheticMotionSpec small = Object(g, 20, Uniform(g, -1.5, 1.5));
      small.extent_m = 0.2;
      o.motions.push_back(small);
      cases.push_back(MakeCase("small_object" + tail, o));
    }
    {  // A box spinning 30 degrees about its vertical axis, its centre still.
      SyntheticSegmentationOptions o = options(70);
      std::mt19937 g(o.seed);
      o.motions.push_back(Background(g, 500));
      const Vec3 centre(Uniform(g, -1, 1), 0, 2.5);
      o.motions.push_back(
          Compose(o.motions[0], centre, Vec3(0, 30 * kDegree, 0), Vec3::Zero(), 150, 0.4));
      cases.push_back(MakeCase("rotating_in_place" + tail, o));
    }
  }
  return cases;
}

double MisclassificationPercent(std::span<const int> truth, std::span<const int> found) {
  if (truth.size() != found.size()) {
    throw std::invalid_argument("misclassification: " + std::to_string(found.size()) +
                                " labels for " + std::to_string(truth.size()) + " points");
  }
  if (truth.empty()) return 0;
  std::map<int, int> found_row, truth_column;
  for (size_t i = 0; i < truth.size(); ++i) {
    if (found[i] >= 0) found_row.emplace(found[i], int(found_row.size()));
    if (truth[i] >= 0) truth_column.emplace(truth[i], int(truth_column.size()));
  }
  std::vector<std::vector<double>> shared(found_row.size(),
                                          std::vector<double>(truth_column.size(), 0.0));
  int right = 0;
  for (size_t i = 0; i < truth.size(); ++i) {
    if (truth[i] < 0 && found[i] < 0) ++right;
    if (truth[i] >= 0 && found[i] >= 0) ++shared[found_row[found[i]]][truth_column[truth[i]]];
  }
  const std::vector<int> match =
      truth_column.empty() ? std::vector<int>(found_row.size(), -1) : MaximumAssignment(shared);
  for (size_t r = 0; r < match.size(); ++r) {
    if (match[r] >= 0) right += int(shared[r][match[r]]);
  }
  return 100.0 * (1.0 - double(right) / double(truth.size()));
}

MethodScore Summarise(const std::string& method, std::vector<CaseScore> per_case) {
  MethodScore score;
  score.method = method;
  int right_count = 0;
  for (size_t k = 0; k < per_case.size(); ++k) {
    const CaseScore& c = per_case[k];
    score.mean_misclassification += c.misclassification / double(per_case.size());
    if (k == 0 || c.misclassification > score.worst_misclassification) {
      score.worst_misclassification = c.misclassification, score.worst_case = c.name;
    }
    if (c.found_motions == c.true_motions) ++right_count;
  }
  score.cases = int(per_case.size());
  score.right_count_share = per_case.empty() ? 0 : double(right_count) / double(per_case.size());
  score.per_case = std::move(per_case);
  return score;
}

MethodScore ScoreMethod(const MotionSegmenter& method, const std::vector<SegmentationCase>& cases,
                        const std::function<void(int, int)>& progress) {
  std::vector<CaseScore> per_case;
  for (size_t k = 0; k < cases.size(); ++k) {
    const SegmentationCase& c = cases[k];
    const auto start = std::chrono::steady_clock::now();
    const Segmentation s = method.Segment(c.correspondences);
    const double ms = MsSince(start);
    per_case.push_back({c.name, MisclassificationPercent(c.labels, s.labels), int(s.motions.size()),
                        c.motions, ms});
    if (progress) progress(int(k + 1), int(cases.size()));
  }
  return Summarise(method.name(), std::move(per_case));
}

double MillisecondsFor1000Points(const MotionSegmenter& method, int repeats,
                                 const BenchmarkNoise& noise) {
  SyntheticSegmentationOptions o;
  o.sigma_at_1m = noise.depth_at_1m;
  o.lateral_sigma_at_1m = noise.lateral_at_1m;
  std::mt19937 g(4242);
  o.motions.push_back(Background(g, 559));
  AddObjects(g, 2, 175, &o);
  o.outlier_share = 0.1;  // 909 inliers + 91 outliers
  const SyntheticSegmentationCase c = MakeSyntheticCase(o);
  std::vector<double> ms;
  for (int r = 0; r < std::max(1, repeats); ++r) {
    const auto start = std::chrono::steady_clock::now();
    const Segmentation s = method.Segment(c.correspondences);
    ms.push_back(MsSince(start));
    if (s.labels.size() != c.correspondences.size()) {
      throw std::logic_error(method.name() + " returned " + std::to_string(s.labels.size()) +
                             " labels for " + std::to_string(c.correspondences.size()) + " points");
    }
  }
  std::nth_element(ms.begin(), ms.begin() + ms.size() / 2, ms.end());
  return ms[ms.size() / 2];
}

nlohmann::json SegmentationBenchmarkJson(const std::vector<MethodScore>& scores) {
  nlohmann::json methods = nlohmann::json::object();
  for (const MethodScore& s : scores) {
    methods[s.method] = {{"mean_misclassification", s.mean_misclassification},
                         {"worst_misclassification", s.worst_misclassification},
                         {"worst_case", s.worst_case},
                         {"right_count_share", s.right_count_share},
                         {"ms_1000_points", s.ms_1000_points},
                         {"cases", s.cases}};
  }
  return {{"methods", methods},
          {"units", {{"misclassification", "percent of points"}, {"ms_1000_points", "ms"}}}};
}

std::string SegmentationBenchmarkTable(const std::vector<MethodScore>& scores) {
  std::string out =
      "method             mean wrong %  worst wrong %  right count  ms/1000 pts  worst case\n";
  char line[256];
  for (const MethodScore& s : scores) {
    std::snprintf(line, sizeof line, "%-18s %12.2f  %13.2f  %10.1f%%  %11.2f  %s\n",
                  s.method.c_str(), s.mean_misclassification, s.worst_misclassification,
                  100 * s.right_count_share, s.ms_1000_points, s.worst_case.c_str());
    out += line;
  }
  return out;
}

}  // namespace mmvo
