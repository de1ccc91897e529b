// The stereo front end on rendered paper views against the ground-truth depth under each
// feature: disparity error fx b / z_gt - d.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "mmvo/frontend/stereo_matcher.h"
#include "sim/dataset/frame_source.h"
#include "sim/dataset/simulate.h"
#include "sim/scenario/scenario_yaml.h"

namespace {

struct Errors {
  std::vector<double> absolute;
  int features = 0;
};

void Collect(const char* scenario_file, Errors& errors) {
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
      errors.absolute.push_back(std::abs(rig.Disparity(depth_mm / 1000.0) - m.disparity));
    }
  }
}

TEST(StereoOnRendered, DisparityAgainstGroundTruthDepth) {
  Errors errors;
  for (const char* file :
       {"scenarios/paper/seq1_l_shaped_static.yaml", "scenarios/paper/seq3_l_shaped_one_box.yaml",
        "scenarios/paper/seq5_forward_back_two_boxes.yaml"}) {
    Collect(file, errors);
  }
  std::vector<double>& e = errors.absolute;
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

}  // namespace
