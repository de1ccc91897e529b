// The motion-segmentation benchmark (`mmvo bench segmentation`): segmentation methods scored
// on correspondence sets with known labels. Synthetic sets cover 1-6 motions, outliers,
// motions that differ only slightly, a small object beside a large background and an object
// rotating in place; sets taken from rendered key-frame pairs can be added. Misclassification
// is measured after the best one-to-one matching (Hungarian) of found to true motions.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mmvo/segmentation/segmenter.h"

namespace mmvo {

struct SegmentationCase {
  std::string name;                             // e.g. "motions_3/seed_2"
  std::vector<Correspondence> correspondences;  // input
  std::vector<int> labels;                      // truth: motion index or Segmentation::kOutlier
  int motions = 0;                              // number of true motions
};

// Stereo-like noise: along the ray `depth_at_1m` growing with depth^2, across it
// `lateral_at_1m` growing with depth [m].
struct BenchmarkNoise {
  double depth_at_1m = 0.003;     // 12 cm baseline, f 350 px, 0.13 px disparity noise [m]
  double lateral_at_1m = 0.0005;  // 0.18 px image noise at f 350 px [m]
};

// The synthetic cases, `seeds` variants of each kind.
std::vector<SegmentationCase> SyntheticSegmentationCases(int seeds, const BenchmarkNoise& noise);

// Share of points [%] whose label is wrong: found motions are matched to true ones maximising
// the points they share; outliers must be found as outliers, unmatched motions are wrong.
double MisclassificationPercent(std::span<const int> truth, std::span<const int> found);

struct CaseScore {
  std::string name;
  double misclassification = 0;  // [%]
  int found_motions = 0, true_motions = 0;
  double ms = 0;  // wall time of the call [ms]
};

struct MethodScore {
  std::string method;
  double mean_misclassification = 0;   // [%] over the cases
  double worst_misclassification = 0;  // [%]
  std::string worst_case;              // its name
  double right_count_share = 0;        // cases with the right number of motions [0..1]
  double ms_1000_points = 0;           // median time of one call on 1000 points [ms]
  int cases = 0;
  std::vector<CaseScore> per_case;
};

// The figures of one method from its per-case scores (ms_1000_points left at 0).
MethodScore Summarise(const std::string& method, std::vector<CaseScore> per_case);

// Scores one method on the cases (progress(done, total) after each case, may be empty).
MethodScore ScoreMethod(const MotionSegmenter& method, const std::vector<SegmentationCase>& cases,
                        const std::function<void(int, int)>& progress = {});

// Median wall time [ms] of `repeats` calls on a 1000-point case (3 motions, 10 % outliers).
double MillisecondsFor1000Points(const MotionSegmenter& method, int repeats,
                                 const BenchmarkNoise& noise = {});

// `methods.<name>.{mean_misclassification, worst_misclassification, right_count_share,
// ms_1000_points, worst_case, cases}`.
nlohmann::json SegmentationBenchmarkJson(const std::vector<MethodScore>& scores);
std::string SegmentationBenchmarkTable(const std::vector<MethodScore>& scores);

}  // namespace mmvo
