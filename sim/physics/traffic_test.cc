// The traffic generator: the committed stress scenarios are what it writes, its boxes keep
// their clearance from every body and wall (checked here independently by the Bullet sweep),
// and a floor too small says so.
#include "sim/physics/traffic.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "sim/physics/collision_check.h"
#include "sim/scenario/scenario_yaml.h"
#include "sim/world/world.h"

namespace sim {
namespace {

const char* kBase = "scenarios/stress/traffic_base.yaml";

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(Traffic, TheCommittedStressScenariosAreWhatTheGeneratorWrites) {
  const Scenario base = LoadScenario(kBase);
  for (int n : {10, 20, 50}) {
    TrafficOptions o;
    o.movers = n;
    o.seed = uint64_t(n);
    Scenario s = GenerateTraffic(base, o);
    s.name = base.name + "_traffic_" + std::to_string(n);
    s.description =
        std::to_string(n) + " traffic boxes (seed " + std::to_string(n) + ") added to " + base.name;
    const std::string file = "scenarios/stress/traffic_" + std::to_string(n) + ".yaml";
    const std::string committed = ReadFile(file);
    ASSERT_FALSE(committed.empty()) << file;
    EXPECT_EQ(committed.substr(committed.find('\n') + 1), ScenarioToYaml(s))
        << file
        << " differs from the generator's output: regenerate it with the command in "
           "its first line";
    const auto overlap = FindOverlap(LoadScenario(file));
    EXPECT_FALSE(overlap) << file << ": " << overlap->first << " and " << overlap->second;
  }
}

TEST(Traffic, BoxesStayClearOfEachOtherTheRobotAndTheWalls) {
  const Scenario base = LoadScenario(kBase);
  TrafficOptions o;
  o.movers = 20;
  o.seed = 7;
  const Scenario s = GenerateTraffic(base, o);
  ASSERT_EQ(s.movers.size(), 20u);
  for (const Mover& m : s.movers) {
    EXPECT_GE(m.size.minCoeff(), o.min_edge_m);
    EXPECT_LE(m.size.head<2>().maxCoeff(), o.max_edge_m);
    EXPECT_GE(m.script.speed_mps, o.min_speed_mps);
    EXPECT_LE(m.script.speed_mps, o.max_speed_mps);
  }
  // The generator keeps 0.15 m between footprints: Bullet must find no contact at all.
  CollisionCheckOptions strict;
  strict.tolerance_m = 0;
  EXPECT_FALSE(FindOverlap(s, strict));
  // Another seed, other boxes.
  o.seed = 8;
  EXPECT_NE(ScenarioToYaml(GenerateTraffic(base, o)), ScenarioToYaml(s));
}

TEST(Traffic, AFloorTooSmallIsAClearError) {
  TrafficOptions o;
  o.movers = 400;
  o.attempts_per_mover = 50;
  try {
    GenerateTraffic(LoadScenario(kBase), o);
    FAIL() << "expected no room";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no room for box"), std::string::npos) << e.what();
  }
  o.movers = -1;
  EXPECT_THROW(GenerateTraffic(LoadScenario(kBase), o), std::invalid_argument);
}

}  // namespace
}  // namespace sim
