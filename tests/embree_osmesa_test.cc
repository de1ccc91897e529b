// The ray caster's ground truth against an independent rasteriser (OSMesa) on views spread over
// every paper scenario: the same instance under at least 99.5 % of the pixels with a surface
// (and, stricter, all but 0.01 %), and a median z-depth difference under 1 mm (the ground truth
// is stored in whole mm, so about 0.25 mm is the floor).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "sim/dataset/cross_check.h"
#include "sim/scenario/scenario_yaml.h"

namespace sim {
namespace {

class PaperScenario : public ::testing::TestWithParam<const char*> {};

TEST_P(PaperScenario, EmbreeAndOsmesaAgree) {
  const Scenario scenario =
      LoadScenario(std::filesystem::path("scenarios/paper") / (std::string(GetParam()) + ".yaml"));
  for (const ViewAgreement& a : CrossCheckScenario(scenario, 5)) {
    std::printf(
        "%s frame %4d: %d of %d surface pixels disagree (%.4f %%), %d on movers, "
        "median depth difference %.3f mm\n",
        GetParam(), a.frame, a.surface_pixels - a.agreeing_pixels, a.surface_pixels,
        100 * (1 - a.AgreeingShare()), a.mover_pixels, a.median_depth_difference_mm);
    if (!scenario.movers.empty()) {
      EXPECT_GT(a.mover_pixels, 500) << "frame " << a.frame << ": the views must show a mover";
    }
    EXPECT_GE(a.AgreeingShare(), 0.995)
        << "frame " << a.frame << ": instance agreement below 99.5 % by "
        << 100 * (0.995 - a.AgreeingShare()) << " points";
    // Both sample the pixel centres, so only centres within rounding of an edge can differ:
    // a far tighter bound than the 99.5 %, which a half-pixel slip of the principal
    // point breaks (osmesa_view_test). 0 or 1 pixel in 252672 when it was set.
    EXPECT_LE(a.surface_pixels - a.agreeing_pixels, 0.0001 * a.surface_pixels)
        << "frame " << a.frame << ": more than 0.01 % of the pixels disagree";
    EXPECT_LT(a.median_depth_difference_mm, 1.0)
        << "frame " << a.frame << ": median depth difference above 1 mm by "
        << a.median_depth_difference_mm - 1.0 << " mm";
  }
}

INSTANTIATE_TEST_SUITE_P(All, PaperScenario,
                         ::testing::Values("seq1_l_shaped_static", "seq2_s_shaped_static",
                                           "seq3_l_shaped_one_box", "seq4_s_shaped_one_box",
                                           "seq5_forward_back_two_boxes"));

}  // namespace
}  // namespace sim
