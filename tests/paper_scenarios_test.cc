// The five paper scenarios: they load, pass the geometric checks, have the lengths of Table I,
// and their views are textured enough for a feature-based VO (FAST corners).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <opencv2/features2d.hpp>

#include "sim/dataset/simulate.h"
#include "sim/scenario/scenario_yaml.h"
#include "sim/source/frame_source.h"

namespace sim {
namespace {

struct PaperCase {
  const char* file;
  double length_m;  // robot path length of Table I
  int movers;
};

class PaperScenario : public ::testing::TestWithParam<PaperCase> {};

int FastCorners(const mmvo::Image8& image) {
  cv::Mat mat(image.height, image.width, CV_8U, const_cast<uint8_t*>(image.pixels.data()));
  std::vector<cv::KeyPoint> corners;
  cv::FAST(mat, corners, 20, true);
  return int(corners.size());
}

TEST_P(PaperScenario, LengthMoversAndTexture) {
  const PaperCase& c = GetParam();
  const Scenario scenario = LoadScenario(std::string("scenarios/paper/") + c.file);
  EXPECT_EQ(int(scenario.movers.size()), c.movers);
  FrameSource source(scenario, true);
  const int frames = FrameCount(scenario);
  const double length = source.robot().DistanceAt(scenario.duration_s);
  EXPECT_NEAR(length, c.length_m, 0.1) << "robot path length";
  if (c.length_m > 20) {
    EXPECT_GT(frames, 1500);
  }
  // A typical view: the median over views spread along the sequence.
  std::vector<int> counts;
  for (int k = 0; k < 5; ++k)
    counts.push_back(FastCorners(source.Render(k * (frames - 1) / 4).left));
  std::vector<int> sorted = counts;
  std::sort(sorted.begin(), sorted.end());
  std::printf("%s: %d frames, %.2f m, FAST corners %d %d %d %d %d\n", c.file, frames, length,
              counts[0], counts[1], counts[2], counts[3], counts[4]);
  EXPECT_GE(sorted[2], 1000) << "median FAST corner count of " << c.file;
}

INSTANTIATE_TEST_SUITE_P(TableI, PaperScenario,
                         ::testing::Values(PaperCase{"seq1_l_shaped_static.yaml", 31.0, 0},
                                           PaperCase{"seq2_s_shaped_static.yaml", 35.0, 0},
                                           PaperCase{"seq3_l_shaped_one_box.yaml", 25.0, 1},
                                           PaperCase{"seq4_s_shaped_one_box.yaml", 26.0, 1},
                                           PaperCase{"seq5_forward_back_two_boxes.yaml", 9.0, 2}));

}  // namespace
}  // namespace sim
