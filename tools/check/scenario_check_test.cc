// The bounds of an expect: block against an evaluation's JSON: paths resolve (objects[*] to every
// mover, objects[ID] to one), limits judge, null figures fail, unknown paths name the line.
#include "tools/check/scenario_check.h"

#include <gtest/gtest.h>

namespace mmvo_check {
namespace {

const nlohmann::json kEvaluation = nlohmann::json::parse(R"({
  "robot": {"rmse_position_m": 0.02, "failed": false},
  "objects": [
    {"gt_id": 1, "rmse_rotation_deg": 1.2, "coverage_after_detection": 0.95},
    {"gt_id": 2, "rmse_rotation_deg": 3.0, "coverage_after_detection": null},
    {"gt_id": 3, "label": -1, "rmse_rotation_deg": 0, "coverage": 0}
  ],
  "segmentation": {"misclassification": 0.01, "frames_to_detect": {"1": 30}}
})");

sim::MetricBound Bound(const std::string& metric, double max, double min = -INFINITY) {
  sim::MetricBound b;
  b.where = "s.yaml:9:7";
  b.metric = metric;
  b.max = max;
  b.min = min;
  return b;
}

TEST(JudgeBound, AFigureWithinItsLimitsPassesWithItsMargin) {
  const auto r = JudgeBound(kEvaluation, Bound("robot.rmse_position_m", 0.05));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_TRUE(r[0].passed);
  EXPECT_DOUBLE_EQ(r[0].value, 0.02);
  EXPECT_NEAR(r[0].Margin(), 0.03, 1e-12);
  EXPECT_NE(r[0].Line().find("PASS robot.rmse_position_m = 0.02"), std::string::npos)
      << r[0].Line();
  const auto below = JudgeBound(kEvaluation, Bound("robot.rmse_position_m", 0.0199));
  EXPECT_FALSE(below[0].passed);
  EXPECT_LT(below[0].Margin(), 0);
  EXPECT_NE(below[0].Line().find("FAIL"), std::string::npos);
}

TEST(JudgeBound, EveryMoverOrOneById) {
  const auto every = JudgeBound(kEvaluation, Bound("objects[*].rmse_rotation_deg", 1.5));
  ASSERT_EQ(every.size(), 3u);
  EXPECT_EQ(every[0].metric, "objects[1].rmse_rotation_deg");
  EXPECT_TRUE(every[0].passed);
  EXPECT_FALSE(every[1].passed);
  // A missed mover's zeros are no figures; its coverage of 0 is one.
  EXPECT_FALSE(every[2].has_value);
  EXPECT_FALSE(every[2].passed);
  const auto coverage = JudgeBound(kEvaluation, Bound("objects[3].coverage", 1, 0.5));
  ASSERT_EQ(coverage.size(), 1u);
  EXPECT_TRUE(coverage[0].has_value);
  EXPECT_FALSE(coverage[0].passed);
  const auto two = JudgeBound(kEvaluation, Bound("objects[2].rmse_rotation_deg", 4));
  ASSERT_EQ(two.size(), 1u);
  EXPECT_TRUE(two[0].passed);
}

TEST(JudgeBound, ANullFigureFailsAndABoolCountsAsZeroOrOne) {
  const auto missed = JudgeBound(kEvaluation, Bound("objects[2].coverage_after_detection", 1, 0.9));
  ASSERT_EQ(missed.size(), 1u);
  EXPECT_FALSE(missed[0].has_value);
  EXPECT_FALSE(missed[0].passed);
  EXPECT_NE(missed[0].Line().find("no figure"), std::string::npos);
  EXPECT_TRUE(JudgeBound(kEvaluation, Bound("robot.failed", 0))[0].passed);
  EXPECT_TRUE(JudgeBound(kEvaluation, Bound("segmentation.frames_to_detect.1", 30))[0].passed);
}

TEST(JudgeBound, EveryMoverOfAnEvaluationWithoutMoversFails) {
  nlohmann::json none = kEvaluation;
  none["objects"] = nlohmann::json::array();
  const auto r = JudgeBound(none, Bound("objects[*].coverage", 1, 0.5));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_FALSE(r[0].passed);
  EXPECT_NE(r[0].Line().find("no figure"), std::string::npos) << r[0].Line();
}

TEST(JudgeBound, APathEvalDoesNotWriteNamesTheBoundsLine) {
  for (const char* metric : {"robot.rmse_pos", "objects.rmse_rotation_deg", "objects[7].coverage",
                             "robot[*].x", "segmentation"}) {
    try {
      JudgeBound(kEvaluation, Bound(metric, 1));
      ADD_FAILURE() << metric;
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind("s.yaml:9:7: metric '", 0), 0u) << what;
    }
  }
}

}  // namespace
}  // namespace mmvo_check
