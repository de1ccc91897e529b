// Known answers for valid scenarios: the full example, defaults, unit conversion, prop type
// defaults and the ScenarioToYaml round trip. Bad input is in scenario_errors_test.cc.
#include <gtest/gtest.h>

#include <fstream>
#include <numbers>
#include <sstream>

#include "sim/scenario/scenario_fields.h"
#include "sim/scenario/scenario_schema.h"
#include "sim/scenario/scenario_test_util.h"
#include "sim/scenario/scenario_yaml.h"
#include "sim/texture/texture.h"

namespace sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
const char kFullExample[] = "tests/data/scenarios/full_example.yaml";

// The smallest valid scenario: everything else default.
const char kMinimal[] = R"(name: minimal
duration_s: 5
floor_plan:
  corridors:
    - name: main
      centre_line: [[0, 0], [10, 0]]
robot:
  path: [[1, 0], [9, 0]]
)";

std::string ReadFile(const std::string& path) {
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

TEST(ScenarioYaml, FullExampleHasTheValuesOfTheFile) {
  const Scenario s = LoadScenario(kFullExample);
  EXPECT_EQ(s.name, "office_l_corridor");
  EXPECT_EQ(s.source_path, kFullExample);
  EXPECT_EQ(s.duration_s, 40.0);
  EXPECT_EQ(s.seed, 7u);
  ASSERT_EQ(s.floor_plan.corridors.size(), 1u);
  const Corridor& c = s.floor_plan.corridors[0];
  EXPECT_EQ(c.where, std::string(kFullExample) + ":9:7");
  ASSERT_EQ(c.centre_line.size(), 3u);
  EXPECT_EQ(c.centre_line[2], Vec2(20, 12));
  EXPECT_EQ(c.width_m, 2.4);
  EXPECT_EQ(c.wall.name, "plaster");
  EXPECT_EQ(c.wall.seed, 1u);  // a texture given by name keeps the slot's seed
  EXPECT_EQ(c.floor.name, "tiles");
  EXPECT_EQ(c.floor.seed, 21u);
  EXPECT_EQ(c.floor.scale, 1.5);
  ASSERT_EQ(s.floor_plan.open_areas.size(), 1u);
  EXPECT_EQ(s.floor_plan.open_areas[0].size, Vec2(8, 8));
  EXPECT_EQ(s.floor_plan.open_areas[0].floor.contrast, 0.8);
  ASSERT_EQ(s.floor_plan.props.size(), 4u);
  EXPECT_EQ(s.floor_plan.props[0].where, std::string(kFullExample) + ":24:7");
  EXPECT_EQ(s.floor_plan.props[0].every_m, 6.0);
  EXPECT_EQ(s.floor_plan.props[1].side, -1);
  EXPECT_EQ(s.floor_plan.props[1].texture.seed, 42u);
  EXPECT_EQ(s.floor_plan.skirting.height_m, 0.1);
  EXPECT_EQ(s.floor_plan.lighting.intensity, 1.2);
  EXPECT_EQ(s.camera.supersampling, 3);
  EXPECT_TRUE(s.camera.motion_blur);
  EXPECT_EQ(s.camera.mount_height_m, 0.5);
  EXPECT_EQ(s.lidar.mount_height_m, 0.3);
  EXPECT_EQ(s.lidar.beams, 1081);
  EXPECT_EQ(s.robot.where, std::string(kFullExample) + ":49:3");
  EXPECT_EQ(s.robot.path.size(), 3u);
  EXPECT_FALSE(s.robot.start_yaw_given);
  EXPECT_EQ(s.robot.start_delay_s, 0.5);
  ASSERT_EQ(s.movers.size(), 6u);
  EXPECT_EQ(s.movers[0].where, std::string(kFullExample) + ":56:5");
  EXPECT_EQ(s.movers[0].size, Vec3(0.5, 0.4, 1.7));
  EXPECT_EQ(s.movers[0].script.type, MoverScript::Type::kLead);
  EXPECT_EQ(s.movers[0].script.gap_max_m, 3.5);
  EXPECT_EQ(s.movers[1].script.waypoints[1], Vec2(4, -0.6));
  EXPECT_EQ(s.movers[2].script.type, MoverScript::Type::kSquare);
  EXPECT_EQ(s.movers[2].script.centre, Vec2(21, 17));
  EXPECT_EQ(s.movers[4].script.type, MoverScript::Type::kBackForth);
  EXPECT_EQ(s.movers[5].script.type, MoverScript::Type::kStopGo);
  EXPECT_EQ(s.movers[5].script.end_s, 35.0);
  EXPECT_EQ(s.movers[5].script.stop_s, 2.0);
}

TEST(ScenarioYaml, DegreesBecomeRadians) {
  const Scenario s = LoadScenario(kFullExample);
  EXPECT_DOUBLE_EQ(s.floor_plan.open_areas[0].yaw_rad, std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(s.camera.mount_pitch_rad, 5 * kDeg);
  EXPECT_DOUBLE_EQ(s.robot.max_turn_rate_rad_s, std::numbers::pi / 6);
  EXPECT_DOUBLE_EQ(s.movers[3].script.yaw_rate_rad_s, 20 * kDeg);
  EXPECT_DOUBLE_EQ(s.movers[3].script.start_yaw_rad, std::numbers::pi / 4);
  const Scenario yawed = ParseScenario(std::string(kMinimal) + "  start_yaw_deg: -90\n", "t");
  EXPECT_TRUE(yawed.robot.start_yaw_given);
  EXPECT_DOUBLE_EQ(yawed.robot.start_yaw_rad, -std::numbers::pi / 2);
}

TEST(ScenarioYaml, MissingKeysTakeTheStructDefaults) {
  const Scenario s = ParseScenario(kMinimal, "minimal.yaml");
  Scenario expected;
  expected.name = "minimal";
  expected.duration_s = 5;
  Corridor corridor;
  corridor.name = "main";
  corridor.centre_line = {Vec2(0, 0), Vec2(10, 0)};
  expected.floor_plan.corridors = {corridor};
  expected.robot.path = {Vec2(1, 0), Vec2(9, 0)};
  ExpectSameScenario(s, expected);
  EXPECT_EQ(s.source_path, "minimal.yaml");
  EXPECT_EQ(s.floor_plan.corridors[0].where, "minimal.yaml:5:7");
  EXPECT_EQ(s.robot.where, "minimal.yaml:8:3");
}

TEST(ScenarioYaml, PropsTakeTheirTypeDefaults) {
  const Scenario s = LoadScenario(kFullExample);
  const std::vector<Prop>& props = s.floor_plan.props;
  EXPECT_EQ(props[0].width_m, 0.9);  // door
  EXPECT_EQ(props[0].height_m, 2.05);
  EXPECT_EQ(props[0].elevation_m, 1.025);
  EXPECT_EQ(props[0].depth_m, 0.04);
  EXPECT_EQ(props[0].texture.name, "wood");
  EXPECT_EQ(props[1].width_m, 0.6);  // poster
  EXPECT_EQ(props[1].height_m, 0.85);
  EXPECT_EQ(props[1].elevation_m, 1.5);
  EXPECT_EQ(props[1].depth_m, 0.003);
  EXPECT_EQ(props[1].texture.name, "poster");
  EXPECT_EQ(props[2].width_m, 1.2);  // notice board
  EXPECT_EQ(props[2].height_m, 0.9);
  EXPECT_EQ(props[2].elevation_m, 1.4);
  EXPECT_EQ(props[2].depth_m, 0.03);
  EXPECT_EQ(props[2].texture.name, "noticeboard");
  EXPECT_EQ(props[3].width_m, 0.4);  // pillar: the corridor's full height
  EXPECT_EQ(props[3].height_m, 2.7);
  EXPECT_EQ(props[3].elevation_m, 1.35);
  EXPECT_EQ(props[3].depth_m, 0.3);
  EXPECT_EQ(props[3].texture.name, "concrete");
  EXPECT_EQ(props[3].until_m, -1.0);
}

TEST(ScenarioYaml, FloorStandingPropsStayOnTheFloor) {
  const Scenario s = ParseScenario(R"(name: doors
duration_s: 5
floor_plan:
  corridors:
    - {name: main, centre_line: [[0, 0], [10, 0]]}
  props:
    - {type: door, corridor: main, at_m: 2, height_m: 2.2}
    - {type: door, corridor: main, at_m: 4, height_m: 2.2, elevation_m: 1.2}
    - {type: poster, corridor: main, at_m: 6, height_m: 0.5}
robot:
  path: [[1, 0], [9, 0]]
)",
                                   "doors.yaml");
  EXPECT_EQ(s.floor_plan.props[0].elevation_m, 1.1);  // half the given height
  EXPECT_EQ(s.floor_plan.props[1].elevation_m, 1.2);  // as given
  EXPECT_EQ(s.floor_plan.props[2].elevation_m, 1.5);  // posters hang at their default
}

TEST(ScenarioYaml, DefaultTexturesAreKnownTextures) {
  const Scenario s = LoadScenario(kFullExample);
  std::vector<TextureSpec> specs = {Corridor{}.wall,    Corridor{}.floor, Corridor{}.ceiling,
                                    OpenArea{}.wall,    OpenArea{}.floor, OpenArea{}.ceiling,
                                    Skirting{}.texture, Mover{}.texture,  Prop{}.texture};
  for (const auto& [name, type] : PropTypeNames()) specs.push_back(PropDefaults(type, 3).texture);
  for (const TextureSpec& spec : specs) EXPECT_TRUE(IsTextureName(spec.name)) << spec.name;
}

TEST(ScenarioYaml, ResolvedYamlReadsBackToTheSameScenario) {
  const Scenario original = LoadScenario(kFullExample);
  const std::string yaml = ScenarioToYaml(original);
  const Scenario again = ParseScenario(yaml, "resolved.yaml");
  ExpectSameScenario(again, original);
  EXPECT_EQ(ScenarioToYaml(again), yaml);                                   // a fixed point
  EXPECT_NE(yaml.find("mount_pitch_deg: 5\n"), std::string::npos) << yaml;  // degrees as written
  EXPECT_NE(yaml.find("max_turn_rate_deg_s: 30\n"), std::string::npos) << yaml;
}

TEST(ScenarioYaml, ForwardBackRobotAndOddValuesRoundTrip) {
  Scenario s = ParseScenario(kMinimal, "minimal.yaml");
  s.name = "true";  // strings YAML would read as something else
  s.description = "two\nlines: with # signs";
  s.seed = 18446744073709551615u;
  s.robot.mode = Robot::Mode::kForwardBack;
  s.robot.forward_back_legs = 4;
  s.robot.start_yaw_given = true;
  s.robot.start_yaw_rad = 0.1234567890123;
  s.lidar.enabled = false;
  s.lidar.fov_rad = 3.0;  // not a round number of degrees
  s.lidar.mount_forward_m = -0.05;
  s.camera.mount_pitch_rad = 0.3;
  s.camera.fx = 1.0 / 3.0;
  Mover mover;
  mover.id = 65535;
  mover.script.type = MoverScript::Type::kRotate;
  mover.script.yaw_rate_rad_s = -0.5;  // the struct's default, negated: not a round number of deg
  s.movers.push_back(mover);
  Mover physics;
  physics.id = 7;
  physics.script.type = MoverScript::Type::kPhysics;
  physics.script.centre = Vec2(1.25, -0.5);
  physics.script.velocity = Vec2(0.1, -2.0 / 3.0);
  physics.script.spin_rad_s = 1.0;  // not a round number of degrees
  physics.script.drop_height_m = 0.3;
  physics.script.mass_kg = 12.5;
  physics.script.friction = 0.05;
  physics.script.restitution = 0.75;
  s.movers.push_back(physics);
  const Scenario again = ParseScenario(ScenarioToYaml(s), "resolved.yaml");
  ExpectSameScenario(again, s);
}

TEST(ScenarioYaml, DocsExampleIsTheFullExample) {
  // docs/scenarios.md shows the full example; it must stay the file this test parses.
  const std::string docs = ReadFile("docs/scenarios.md");
  const std::string example = ReadFile(kFullExample);
  ASSERT_FALSE(example.empty());
  EXPECT_NE(docs.find("```yaml\n" + example + "```"), std::string::npos)
      << "docs/scenarios.md must contain tests/data/scenarios/full_example.yaml verbatim";
}

// The key tables of docs/scenarios.md are generated from the field tables that drive the
// reader and the writer: a key added, renamed or re-documented in code must be pasted there.
TEST(ScenarioYaml, DocsKeyTablesAreTheFieldTables) {
  const std::string docs = ReadFile("docs/scenarios.md");
  const std::vector<KeyTable> tables = ScenarioKeyTables();
  ASSERT_EQ(tables.size(), 11u);
  for (const KeyTable& table : tables) {
    EXPECT_NE(docs.find(table.markdown), std::string::npos)
        << "docs/scenarios.md: the " << table.section
        << " key table differs from the field tables; it should read:\n"
        << table.markdown;
  }
}

TEST(ScenarioYaml, DocsTableListsEveryKey) {
  const std::string docs = ReadFile("docs/scenarios.md");
  Scenario forward_back = LoadScenario(kFullExample);
  forward_back.robot.mode = Robot::Mode::kForwardBack;
  forward_back.robot.start_yaw_given = true;
  for (const Scenario& s : {LoadScenario(kFullExample), forward_back}) {
    for (const std::string& key : AllKeyPaths(s)) {
      EXPECT_NE(docs.find("| `" + key + "`"), std::string::npos) << key << " is not documented";
    }
  }
  for (const std::string& key : internal::KeysOf(internal::TextureFields())) {
    EXPECT_NE(docs.find("| `" + key + "`"), std::string::npos) << key << " is not documented";
  }
}

}  // namespace
}  // namespace sim
