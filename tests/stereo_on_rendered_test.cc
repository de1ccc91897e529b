// The stereo front end on rendered paper views against the ground-truth depth under each
// feature: disparity error fx b / z_gt - d.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "mmvo/frontend/stereo_matcher.h"
#include "sim/dataset/simulate.h"
#include "sim/scenario/scenario_yaml.h"
#include "sim/source/frame_source.h"

namespace {

struct Errors {
  std::vector<double> absolute;
  std::vector<std::pair<double, double>> signed_by_truth;  // (true disparity, d - truth)
  int features = 0;
};

void Collect(const char* scenario_file, Errors& errors) {
  // One rendering per scenario and view, shared by the tests of this file.
  const sim::Scenario scenario = sim::LoadScenario(scenario_file);
  sim::FrameSource source(scenario, true);
  const mmvo::StereoRig rig = source.rig();
  const int frames = sim::FrameCount(scenario);
  for (int k = 0; k < 4; ++k) {
    const sim::StereoFrame frame = source.Render(k * (frames - 1) / 3);
    const mmvo::DetectionResult detected = mmvo::DetectFeatures(frame.left);
    errors.features += int(detected.features.size());
    for (const mmvo::StereoMatch& m :
         mmvo::MatchStereo(frame.left, frame.right, detected.features, rig)) {
      const mmvo::Feature& f = detected.features[m.feature];
      const int depth_mm = frame.depth_mm.at(int(f.u), int(f.v));
      if (depth_mm == 0) continue;
      const double truth = rig.Disparity(depth_mm / 1000.0);
      errors.absolute.push_back(std::abs(truth - m.disparity));
      errors.signed_by_truth.emplace_back(truth, m.disparity - truth);
    }
  }
}

const Errors& RenderedErrors() {
  static const Errors errors = [] {
    Errors collected;
    for (const char* file :
         {"scenarios/paper/seq1_l_shaped_static.yaml", "scenarios/paper/seq3_l_shaped_one_box.yaml",
          "scenarios/paper/seq5_forward_back_two_boxes.yaml"}) {
      Collect(file, collected);
    }
    return collected;
  }();
  return errors;
}

TEST(StereoOnRendered, DisparityAgainstGroundTruthDepth) {
  const Errors& errors = RenderedErrors();
  std::vector<double> e = errors.absolute;
  ASSERT_GT(e.size(), 2000u);
  std::sort(e.begin(), e.end());
  const double median = e[e.size() / 2];
  const double outliers = double(e.end() - std::upper_bound(e.begin(), e.end(), 1.0)) / e.size();
  std::printf(
      "stereo on rendered views: %zu of %d features matched, median |error| %.3f px, "
      "90th percentile %.3f px, %.2f %% beyond 1 px\n",
      e.size(), errors.features, median, e[e.size() * 9 / 10], 100 * outliers);
  EXPECT_GT(double(e.size()) / errors.features, 0.5) << "share of features matched";
  EXPECT_LT(median, 0.15) << "median disparity error [px]";
  EXPECT_LT(outliers, 0.05) << "share of matches more than 1 px off";
}

// Sub-pixel bias by the fractional part of the true disparity ("pixel locking"): the median
// signed error of each tenth of a pixel. The equiangular fit keeps it within +-0.05 px; a
// parabola fit gives about +-0.1 px (SAD rises linearly from its minimum).
TEST(StereoOnRendered, NoPixelLocking) {
  std::vector<std::vector<double>> bins(10);
  for (const auto& [truth, error] : RenderedErrors().signed_by_truth) {
    if (std::abs(error) < 1.0)
      bins[std::min(9, int((truth - std::floor(truth)) * 10))].push_back(error);
  }
  double worst = 0;
  for (int b = 0; b < 10; ++b) {
    std::vector<double>& bin = bins[b];
    ASSERT_GT(bin.size(), 100u) << "bin " << b;
    std::nth_element(bin.begin(), bin.begin() + bin.size() / 2, bin.end());
    const double median = bin[bin.size() / 2];
    std::printf("fractional disparity %.1f-%.1f: %zu matches, median error %+.3f px\n", b / 10.0,
                (b + 1) / 10.0, bin.size(), median);
    worst = std::max(worst, std::abs(median));
  }
  EXPECT_LT(worst, 0.05) << "largest median sub-pixel bias [px]";
}

}  // namespace
