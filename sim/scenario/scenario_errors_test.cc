// Bad scenario input that is malformed rather than out of range: YAML syntax, unknown and
// duplicate keys, wrong types, unknown enum spellings and missing keys. Every check names the
// file, the line:column of the offending node and the key path.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/scenario/scenario_test_util.h"
#include "sim/scenario/scenario_yaml.h"

namespace sim {
namespace {

// kBaseYaml's first `n` lines.
std::string BaseLines(int n) {
  size_t end = 0;
  for (int i = 0; i < n; ++i) end = kBaseYaml.find('\n', end) + 1;
  return kBaseYaml.substr(0, end);
}
std::string BaseFrom(int line) { return kBaseYaml.substr(BaseLines(line - 1).size()); }

TEST(ScenarioErrors, TheBaseIsValid) { EXPECT_NO_THROW(ParseScenario(kBaseYaml, "base.yaml")); }

TEST(ScenarioErrors, YamlSyntaxKeepsTheParserPosition) {
  ExpectScenarioError("name: t\nduration_s: [5, 6\nrobot: {}\n", "3:6", "", "YAML syntax error: ");
  ExpectScenarioError("name: t\n  duration_s: 5\n", "2:13", "", "YAML syntax error: ");
}

TEST(ScenarioErrors, UnknownKeysSuggestTheClosestKey) {
  ExpectScenarioError("name: t\nduraton_s: 5\n" + BaseFrom(3), "2:1", "duraton_s",
                      "unknown key; did you mean 'duration_s'?");
  ExpectScenarioError(kBaseYaml + "  sped_mps: 1\n", "9:3", "robot.sped_mps",
                      "did you mean 'speed_mps'?");
  ExpectScenarioError(BaseLines(6) + "      widht_m: 2\n" + BaseFrom(7), "7:7",
                      "floor_plan.corridors[0].widht_m", "did you mean 'width_m'?");
  ExpectScenarioError(
      WithScript("      type: path\n      waypoints: [[0, 0], [1, 0]]\n      spede_mps: 1\n"),
      "14:7", "movers[0].script.spede_mps", "did you mean 'speed_mps'?");
}

TEST(ScenarioErrors, UnknownKeysWithoutNeighbourListTheKnownKeys) {
  ExpectScenarioError(kBaseYaml + "camera:\n  colour: red\n", "10:3", "camera.colour",
                      "unknown key (expected one of: width height fx");
}

TEST(ScenarioErrors, DuplicateKeysPointAtBoth) {
  ExpectScenarioError(kBaseYaml + "name: u\n", "9:1", "name",
                      "duplicate key (first given at bad.yaml:1:1)");
}

TEST(ScenarioErrors, KeysThatDoNotApplyAreRejected) {
  ExpectScenarioError(
      WithScript("      type: path\n      waypoints: [[0, 0], [1, 0]]\n      gap_min_m: 1\n"),
      "14:7", "movers[0].script.gap_min_m", "does not apply to script type 'path'");
  ExpectScenarioError(WithScript("      type: physics\n      yaw_rate_deg_s: 10\n"), "13:7",
                      "movers[0].script.yaw_rate_deg_s", "does not apply to script type 'physics'");
  ExpectScenarioError(WithScript("      type: physics\n      restitution: 1.5\n"), "13:20",
                      "movers[0].script.restitution", "expected a number in [0, 1], got '1.5'");
  ExpectScenarioError(kBaseYaml + "  pause_s: 1\n", "9:3", "robot.pause_s",
                      "does not apply to mode 'follow_path'");
}

TEST(ScenarioErrors, StringWhereANumberIsExpected) {
  ExpectScenarioError(kBaseYaml + "camera:\n  fps: fast\n", "10:8", "camera.fps",
                      "expected a number > 0, got 'fast'");
  ExpectScenarioError("name: t\nduration_s: \"5\"\n" + BaseFrom(3), "2:13", "duration_s",
                      "expected a number > 0, got the quoted string '5'");
}

TEST(ScenarioErrors, ScalarWhereAListIsExpected) {
  ExpectScenarioError(BaseLines(7) + "  path: 5\n", "8:9", "robot.path",
                      "expected a list of at least 2 points [[x, y], ...], got '5'");
  ExpectScenarioError(BaseLines(7) + "  path: [[1, 0, 0], [9, 0]]\n", "8:10", "robot.path[0]",
                      "expected two numbers [x, y], got a list");
}

TEST(ScenarioErrors, WrongContainerTypes) {
  ExpectScenarioError(BaseLines(6) + "robot: [1, 2]\n", "7:8", "robot",
                      "expected a map, got a list");
  ExpectScenarioError(kBaseYaml + "description: {a: 1}\n", "9:14", "description",
                      "expected a string, got a map");
  ExpectScenarioError(kBaseYaml + "movers: {id: 1}\n", "9:9", "movers",
                      "expected a list, got a map");
}

TEST(ScenarioErrors, EmptyValuesPointAtTheirKey) {
  ExpectScenarioError(kBaseYaml + "description:\n", "9:1", "description",
                      "expected a string, got nothing");
}

TEST(ScenarioErrors, NonIntegerWhereAnIntegerIsExpected) {
  ExpectScenarioError(kBaseYaml + "camera:\n  width: 672.5\n", "10:10", "camera.width",
                      "expected an integer in [1, 16384], got '672.5'");
  ExpectScenarioError(kBaseYaml + "seed: -1\n", "9:7", "seed",
                      "expected a non-negative integer, got '-1'");
}

TEST(ScenarioErrors, BooleansAreTrueOrFalse) {
  ExpectScenarioError(kBaseYaml + "camera:\n  noise: yes\n", "10:10", "camera.noise",
                      "expected true or false, got 'yes'");
}

TEST(ScenarioErrors, UnknownEnumSpellings) {
  ExpectScenarioError(WithScript("      type: squre\n"), "12:13", "movers[0].script.type",
                      "expected a script type (one of path, lead, square, rotate, "
                      "back_and_forth, stop_and_go, physics), got 'squre'; did you mean "
                      "'square'?");
  ExpectScenarioError(kBaseYaml + "  mode: follow\n", "9:9", "robot.mode",
                      "expected a robot mode (one of follow_path, forward_back), got 'follow'");
  const std::string props = BaseLines(6) + "  props:\n";
  ExpectScenarioError(props + "    - {type: window, corridor: main}\n" + BaseFrom(7), "8:14",
                      "floor_plan.props[0].type", "expected a prop type (one of door, poster");
  ExpectScenarioError(props + "    - {type: door, corridor: main, side: up}\n" + BaseFrom(7),
                      "8:42", "floor_plan.props[0].side",
                      "expected a wall side (one of left, right), got 'up'");
}

TEST(ScenarioErrors, UnknownTextureNames) {
  ExpectScenarioError(BaseLines(6) + "      wall: plastr\n" + BaseFrom(7), "7:13",
                      "floor_plan.corridors[0].wall", "expected a texture name (one of plaster,");
  ExpectScenarioError(BaseLines(6) + "      wall: plastr\n" + BaseFrom(7), "7:13",
                      "floor_plan.corridors[0].wall", "; did you mean 'plaster'?");
  ExpectScenarioError(BaseLines(6) + "      floor: {name: carpte}\n" + BaseFrom(7), "7:21",
                      "floor_plan.corridors[0].floor.name", "did you mean 'carpet'?");
}

TEST(ScenarioErrors, MissingRequiredKeys) {
  ExpectScenarioError(BaseFrom(2), "1:1", "name", "missing required key");
  ExpectScenarioError(BaseLines(1) + BaseFrom(3), "1:1", "duration_s", "missing required key");
  ExpectScenarioError(BaseLines(2) + BaseFrom(7), "1:1", "floor_plan", "missing required key");
  ExpectScenarioError(BaseLines(6), "1:1", "robot", "missing required key");
  ExpectScenarioError(BaseLines(7) + "  speed_mps: 1\n", "8:3", "robot.path",
                      "missing required key");
  ExpectScenarioError(kBaseYaml + "movers:\n  - id: 1\n", "10:5", "movers[0].script",
                      "missing required key");
  ExpectScenarioError(WithScript("      waypoints: [[0, 0], [1, 0]]\n"), "12:7",
                      "movers[0].script.type", "missing required key");
  ExpectScenarioError(BaseLines(4) + "    - centre_line: [[0, 0], [10, 0]]\n" + BaseFrom(7), "5:7",
                      "floor_plan.corridors[0].name", "missing required key");
}

TEST(ScenarioErrors, FloorPlanNeedsACorridorOrAnOpenArea) {
  ExpectScenarioError(BaseLines(2) + "floor_plan: {}\n" + BaseFrom(7), "3:13", "floor_plan",
                      "expected at least one corridor or open area");
  ExpectScenarioError(BaseLines(2) + "floor_plan: {corridors: []}\n" + BaseFrom(7), "3:13",
                      "floor_plan", "expected at least one corridor or open area");
}

TEST(ScenarioErrors, DocumentsOtherThanOneMap) {
  ExpectScenarioError("", "1:1", "", "expected a map of scenario keys, got nothing");
  ExpectScenarioError("# only a comment\n", "1:1", "", "got nothing");
  ExpectScenarioError("- name: t\n", "1:1", "", "expected a map, got a list");
  ExpectScenarioError(kBaseYaml + "---\nname: u\n", "10:1", "", "expected one YAML document");
}

TEST(ScenarioErrors, LoadScenarioNamesAMissingFile) {
  try {
    LoadScenario("no/such/scenario.yaml");
    ADD_FAILURE() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_STREQ(e.what(), "no/such/scenario.yaml: cannot open the scenario file");
  }
}

// The expect: block (mmvo check) is read as strictly as the rest, and written back only when
// the file has one.
TEST(ScenarioErrors, ExpectationsAreReadStrictlyAndRoundTrip) {
  const std::string block =
      "expect:\n  mode: classic\n  frames: 30\n  config: run.yaml\n  bounds:\n"
      "    - {metric: robot.rmse_position_m, max: 0.05}\n"
      "    - {metric: \"objects[*].coverage\", min: 0.9, max: 1}\n";
  const Scenario s = ParseScenario(kBaseYaml + block, "e.yaml");
  ASSERT_TRUE(s.expect.given);
  EXPECT_EQ(s.expect.mode, "classic");
  EXPECT_EQ(s.expect.frames, 30);
  EXPECT_EQ(s.expect.config, "run.yaml");
  ASSERT_EQ(s.expect.bounds.size(), 2u);
  EXPECT_EQ(s.expect.bounds[0].max, 0.05);
  EXPECT_FALSE(std::isfinite(s.expect.bounds[0].min));
  EXPECT_EQ(s.expect.bounds[1].min, 0.9);
  EXPECT_EQ(s.expect.bounds[1].where.rfind("e.yaml:", 0), 0u);
  const Scenario again = ParseScenario(ScenarioToYaml(s), "again.yaml");
  EXPECT_EQ(ScenarioToYaml(again), ScenarioToYaml(s));
  EXPECT_EQ(ScenarioToYaml(ParseScenario(kBaseYaml, "b.yaml")).find("expect"), std::string::npos);
  const std::string head = kBaseYaml + "expect:\n  bounds:\n";
  ExpectScenarioError(head + "    - {metric: robot.rmse_position_m}\n", "11:7", "expect.bounds[0]",
                      "a bound needs max, min or both");
  ExpectScenarioError(head + "    - {metric: robot.rmse_position_m, min: 2, max: 1}\n", "11:44",
                      "expect.bounds[0].min", "min must not exceed max");
  ExpectScenarioError(head + "    - {metric: robot.x, maximum: 1}\n", "11:25",
                      "expect.bounds[0].maximum", "unknown key");
  ExpectScenarioError(kBaseYaml + "expect:\n  mode: fast\n  bounds:\n    - {metric: a, max: 1}\n",
                      "10:9", "expect.mode", "multi or classic");
  ExpectScenarioError(kBaseYaml + "expect:\n  mode: multi\n", "10:3", "expect",
                      "expected at least one bound");
}

}  // namespace
}  // namespace sim
