// Bad scenario input that is well formed but out of range, alone or against another key:
// every check names the file, the line:column of the offending node and the key path.
#include <gtest/gtest.h>

#include "sim/scenario/scenario_test_util.h"
#include "sim/scenario/scenario_yaml.h"

namespace sim {
namespace {

// kBaseYaml with `lines` inserted after its line 6 (inside the first corridor).
std::string InCorridor(const std::string& lines) {
  const size_t robot = kBaseYaml.find("robot:");
  return kBaseYaml.substr(0, robot) + lines + kBaseYaml.substr(robot);
}
// kBaseYaml with props (from line 8) in the first corridor.
std::string WithProp(const std::string& prop) {
  return InCorridor("  props:\n    - " + prop + "\n");
}

TEST(ScenarioRange, NegativeLengths) {
  ExpectScenarioError(InCorridor("      width_m: -1\n"), "7:16", "floor_plan.corridors[0].width_m",
                      "expected a number > 0, got '-1'");
  ExpectScenarioError(kBaseYaml + "movers:\n  - size: [1, -1, 1]\n", "10:15", "movers[0].size[1]",
                      "expected a number > 0, got '-1'");
}

TEST(ScenarioRange, DurationMustBePositive) {
  ExpectScenarioError("name: t\nduration_s: 0\n" + kBaseYaml.substr(kBaseYaml.find("floor")),
                      "2:13", "duration_s", "expected a number > 0, got '0'");
}

TEST(ScenarioRange, CameraValues) {
  ExpectScenarioError(kBaseYaml + "camera:\n  fps: 0\n", "10:8", "camera.fps",
                      "expected a number > 0, got '0'");
  ExpectScenarioError(kBaseYaml + "camera:\n  supersampling: 9\n", "10:18", "camera.supersampling",
                      "expected an integer in [1, 8], got '9'");
  ExpectScenarioError(kBaseYaml + "camera:\n  supersampling: 0\n", "10:18", "camera.supersampling",
                      "expected an integer in [1, 8], got '0'");
  ExpectScenarioError(kBaseYaml + "camera:\n  mount_pitch_deg: 90\n", "10:20",
                      "camera.mount_pitch_deg", "expected a number in (-90, 90), got '90'");
}

TEST(ScenarioRange, PrincipalPointInsideTheImage) {
  ExpectScenarioError(kBaseYaml + "camera:\n  cx: 700\n", "10:7", "camera.cx",
                      "expected the principal point inside the image, cx in [0, 672], got 700");
  // A smaller image leaves the default principal point outside: point at the camera map.
  ExpectScenarioError(kBaseYaml + "camera:\n  height: 150\n", "10:3", "camera",
                      "expected the principal point inside the image, cy in [0, 150], got 188");
}

TEST(ScenarioRange, ExposureFitsInAFrame) {
  ExpectScenarioError(kBaseYaml + "camera:\n  fps: 200\n", "10:3", "camera",
                      "expected exposure_s <= 1 / fps = 0.005 s, got 0.01");
}

TEST(ScenarioRange, LidarWindowSweepAndBeams) {
  ExpectScenarioError(kBaseYaml + "lidar:\n  range_max_m: 0.05\n", "10:16", "lidar.range_max_m",
                      "expected range_max_m > range_min_m = 0.1, got 0.05");
  ExpectScenarioError(kBaseYaml + "lidar:\n  rate_hz: 100\n", "10:12", "lidar.rate_hz",
                      "expected sweep_s <= 1 / rate_hz = 0.01 s, got 0.025");
  ExpectScenarioError(kBaseYaml + "lidar:\n  range_min_m: 40\n", "10:16", "lidar.range_min_m",
                      "expected range_max_m > range_min_m = 40, got 30");
  ExpectScenarioError(kBaseYaml + "lidar:\n  beams: 1\n", "10:10", "lidar.beams",
                      "expected an integer in [2, 100000], got '1'");
  ExpectScenarioError(kBaseYaml + "lidar:\n  fov_deg: 0\n", "10:12", "lidar.fov_deg",
                      "expected a number in (0, 360], got '0'");
}

TEST(ScenarioRange, CorridorCentreLines) {
  const std::string head = kBaseYaml.substr(0, kBaseYaml.find("      centre_line"));
  const std::string tail = kBaseYaml.substr(kBaseYaml.find("robot:"));
  ExpectScenarioError(head + "      centre_line: [[0, 0]]\n" + tail, "6:20",
                      "floor_plan.corridors[0].centre_line",
                      "expected a list of at least 2 points [[x, y], ...], got 1 point");
  ExpectScenarioError(head + "      centre_line: [[0, 0], [10, 0], [10, 0]]\n" + tail, "6:38",
                      "floor_plan.corridors[0].centre_line[2]", "a zero-length segment");
  ExpectScenarioError(InCorridor("    - name: main\n      centre_line: [[0, 5], [10, 5]]\n"),
                      "7:13", "floor_plan.corridors[1].name",
                      "expected a name not used by another corridor, got 'main' again (first at "
                      "bad.yaml:5:7)");
}

TEST(ScenarioRange, PropsReferToACorridorAndFitInIt) {
  ExpectScenarioError(WithProp("{type: door, corridor: mian}"), "8:30",
                      "floor_plan.props[0].corridor",
                      "expected the name of a corridor (one of main), got 'mian'; did you mean "
                      "'main'?");
  ExpectScenarioError(WithProp("{type: poster, corridor: main, elevation_m: 2.6}"), "8:51",
                      "floor_plan.props[0].elevation_m",
                      "expected the prop between floor and ceiling (0 to 2.7 m)");
  ExpectScenarioError(WithProp("{type: poster, corridor: main, at_m: 12}"), "8:44",
                      "floor_plan.props[0].at_m",
                      "expected at_m within the corridor's length (10 m), got 12");
  ExpectScenarioError(WithProp("{type: poster, corridor: main, at_m: 5, until_m: 4}"), "8:56",
                      "floor_plan.props[0].until_m", "or in [at_m, length] = [5, 10], got 4");
}

TEST(ScenarioRange, TextureValues) {
  ExpectScenarioError(InCorridor("      wall: {name: plaster, albedo: 1.5}\n"), "7:37",
                      "floor_plan.corridors[0].wall.albedo",
                      "expected a number in [0, 1], got '1.5'");
  ExpectScenarioError(InCorridor("      wall: {scale: 0}\n"), "7:21",
                      "floor_plan.corridors[0].wall.scale", "expected a number > 0, got '0'");
}

TEST(ScenarioRange, LightingPanelsFitTheirSpacing) {
  ExpectScenarioError(InCorridor("  lighting: {spacing_m: 0.5}\n"), "7:13", "floor_plan.lighting",
                      "expected panel_size_m <= spacing_m (0.5 m), got 0.6");
}

TEST(ScenarioRange, RobotPathNeedsTwoPoints) {
  const std::string head = kBaseYaml.substr(0, kBaseYaml.find("  path:"));
  ExpectScenarioError(head + "  path: [[1, 0]]\n", "8:9", "robot.path",
                      "expected a list of at least 2 points [[x, y], ...], got 1 point");
  // Driving forward and back needs only the start.
  EXPECT_NO_THROW(ParseScenario(head + "  mode: forward_back\n  path: [[1, 0]]\n", "ok.yaml"));
}

TEST(ScenarioRange, MoverIds) {
  ExpectScenarioError(kBaseYaml + "movers:\n  - id: 0\n", "10:9", "movers[0].id",
                      "expected an integer in [1, 65535], got '0'");
  ExpectScenarioError(kBaseYaml + "movers:\n  - id: 65536\n", "10:9", "movers[0].id",
                      "expected an integer in [1, 65535], got '65536'");
  ExpectScenarioError(kBaseYaml +
                          "movers:\n  - id: 7\n    script: {type: rotate}\n"
                          "  - id: 7\n    script: {type: rotate}\n",
                      "12:9", "movers[1].id",
                      "expected an id not used by another mover, got 7 again (first at "
                      "bad.yaml:10:5)");
}

TEST(ScenarioRange, ScriptTimes) {
  ExpectScenarioError(WithScript("      type: rotate\n      start_s: 4\n      end_s: 4\n"), "14:14",
                      "movers[0].script.end_s",
                      "expected end_s > start_s, got start_s = 4 and end_s = 4");
}

TEST(ScenarioRange, ScriptGaps) {
  ExpectScenarioError(WithScript("      type: lead\n      gap_min_m: 3\n      gap_max_m: 2\n"),
                      "14:18", "movers[0].script.gap_max_m",
                      "expected gap_min_m <= gap_max_m, got gap_min_m = 3 and gap_max_m = 2");
  // Against the default gap_max_m (4): point at the key that was given.
  ExpectScenarioError(WithScript("      type: lead\n      gap_min_m: 5\n"), "13:18",
                      "movers[0].script.gap_min_m", "gap_max_m = 4");
}

TEST(ScenarioRange, ScriptWaypoints) {
  ExpectScenarioError(WithScript("      type: path\n      waypoints: [[0, 0]]\n"), "13:18",
                      "movers[0].script.waypoints", "at least 2 points");
  ExpectScenarioError(WithScript("      type: stop_and_go\n      waypoints: [[0, 0], [0, 0]]\n"),
                      "13:27", "movers[0].script.waypoints[1]", "zero-length segment");
  ExpectScenarioError(
      WithScript("      type: back_and_forth\n      waypoints: [[0, 0], [1, 0], [2, 0]]\n"),
      "13:18", "movers[0].script.waypoints", "expected exactly 2 points (the two ends), got 3");
}

TEST(ScenarioRange, SquareCorners) {
  ExpectScenarioError(
      WithScript("      type: square\n      side_m: 1\n      corner_radius_m: 0.6\n"), "14:24",
      "movers[0].script.corner_radius_m", "expected corner_radius_m <= side_m / 2");
}

}  // namespace
}  // namespace sim
