// The value-level helpers of the scenario reader: number formatting and angle round trips,
// typo suggestions and range descriptions.
#include "sim/scenario/yaml_fields.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace sim::internal {
namespace {

TEST(YamlFields, FormatNumberIsShortestAndExact) {
  EXPECT_EQ(FormatNumber(0.1), "0.1");
  EXPECT_EQ(FormatNumber(2.0), "2");
  EXPECT_EQ(FormatNumber(-0.0), "0");
  EXPECT_EQ(FormatNumber(1e9), "1000000000");
  EXPECT_EQ(FormatNumber(1e20), "1e+20");
  EXPECT_EQ(FormatNumber(0.003), "0.003");
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> uniform(-1e4, 1e4);
  for (int i = 0; i < 1000; ++i) {
    const double v = uniform(rng);
    EXPECT_EQ(std::stod(FormatNumber(v)), v);
  }
}

TEST(YamlFields, DegreesRoundTripExactly) {
  EXPECT_EQ(FormatDegrees(RadiansFromDegrees(30)), "30");
  EXPECT_EQ(FormatDegrees(RadiansFromDegrees(-12.5)), "-12.5");
  EXPECT_EQ(FormatDegrees(0), "0");
  EXPECT_DOUBLE_EQ(RadiansFromDegrees(180), std::numbers::pi);
  // Arbitrary radians (set in code, not read from a file) still come back bit for bit.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> uniform(-10, 10);
  int exact = 0;
  for (int i = 0; i < 2000; ++i) {
    const double rad = uniform(rng);
    const double back = RadiansFromDegrees(std::stold(FormatDegrees(rad)));
    exact += back == rad;
    EXPECT_LE(FormatDegrees(rad).size(), 22u);
  }
  EXPECT_EQ(exact, 2000);
}

TEST(YamlFields, ClosestMatchFindsTyposOnly) {
  const std::vector<std::string> keys = {"speed_mps", "start_s", "end_s", "waypoints"};
  EXPECT_EQ(ClosestMatch("sped_mps", keys), "speed_mps");
  EXPECT_EQ(ClosestMatch("spede_mps", keys), "speed_mps");  // transposition
  EXPECT_EQ(ClosestMatch("Waypoints", keys), "waypoints");  // case
  EXPECT_EQ(ClosestMatch("colour", keys), "");
  EXPECT_EQ(ClosestMatch("x", keys), "");
}

TEST(YamlFields, RangeDescriptions) {
  EXPECT_EQ(Range::Positive().Describe(), "> 0");
  EXPECT_EQ(Range::NonNegative().Describe(), ">= 0");
  EXPECT_EQ(Range::Closed(0, 1).Describe(), "in [0, 1]");
  EXPECT_EQ(Range::Open(-90, 90).Describe(), "in (-90, 90)");
  EXPECT_EQ(Range().Describe(), "");
  EXPECT_FALSE(Range::Positive().Contains(0));
  EXPECT_TRUE(Range::NonNegative().Contains(0));
  EXPECT_FALSE(Range::Open(-90, 90).Contains(90));
}

TEST(YamlFields, NumbersAreStrict) {
  const std::string source = "t.yaml";
  const YAML::Node node = YAML::Load("[1.5, '2', 3x, +4, .5, 1e3, .inf, 7]");
  const std::vector<Value> items = Value(node, "v", node.Mark(), &source).Items();
  EXPECT_EQ(items[0].Number(), 1.5);
  EXPECT_THROW(items[1].Number(), ScenarioError);  // quoted: a string
  EXPECT_THROW(items[2].Number(), ScenarioError);
  EXPECT_EQ(items[3].Number(), 4.0);
  EXPECT_EQ(items[4].Number(), 0.5);
  EXPECT_EQ(items[5].Number(), 1000.0);
  EXPECT_THROW(items[6].Number(), ScenarioError);           // not finite
  EXPECT_THROW(items[5].Integer(0, 10000), ScenarioError);  // 1e3 is not written as an integer
  EXPECT_EQ(items[7].Integer(0, 10), 7);
  EXPECT_THROW(items[7].Integer(0, 6), ScenarioError);
}

}  // namespace
}  // namespace sim::internal
