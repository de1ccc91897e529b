// The scenario generator: every shape with 0-5 movers gives scenarios that simulate, the same
// seed gives the same bytes, the layout has the asked shape and length, each kind of mover is
// where the robot sees it, and bad options or a floor too small say so.
#include "sim/generate/scenario_generator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/dataset/simulate.h"
#include "sim/scenario/scenario_yaml.h"
#include "sim/source/frame_source.h"
#include "sim/world/polyline.h"

namespace sim {
namespace {

GenerateOptions Options(CorridorShape shape, int movers, uint64_t seed) {
  GenerateOptions o;
  o.shape = shape;
  o.movers = movers;
  o.seed = seed;
  return o;
}

std::filesystem::path TempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("mmvo_generate_test_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// 20 seeds per shape with 0-5 movers: what is written reads back and simulates.
TEST(Generate, TwentySeedsOfEveryShapeSimulate) {
  const auto dir = TempDir("simulate");
  for (CorridorShape shape :
       {CorridorShape::kStraight, CorridorShape::kL, CorridorShape::kS, CorridorShape::kU}) {
    for (uint64_t seed = 1; seed <= 20; ++seed) {
      const int movers = int(seed - 1) % 6;
      const std::string what = ShapeName(shape) + " seed " + std::to_string(seed);
      // Every kind in turn, from a kind that moves on with the seed: all kinds are tried.
      GenerateOptions o = Options(shape, movers, seed);
      const auto& all = AllMoverKinds();
      for (size_t k = 0; k < all.size(); ++k) o.kinds.push_back(all[(k + seed) % all.size()]);
      GeneratedScenario g;
      ASSERT_NO_THROW(g = GenerateScenario(o)) << what;
      ASSERT_EQ(g.scenario.movers.size(), size_t(movers)) << what;
      // The file as written, read back and simulated (poses and ground truth of the first
      // frames; the checks cover the whole sequence).
      const Scenario read = ParseScenario(g.Yaml("test"), what + ".yaml");
      SimulateOptions options;
      options.gt_only = true;
      options.max_frames = 10;
      EXPECT_NO_THROW(Simulate(read, dir / "dataset", options)) << what;
    }
  }
  std::filesystem::remove_all(dir);
}

// scenarios/generated/ holds generator output with expectations added below it by hand.
TEST(Generate, TheCommittedGeneratedScenariosAreWhatTheGeneratorWrites) {
  const struct {
    const char* file;
    CorridorShape shape;
    std::vector<MoverKind> kinds;
    uint64_t seed;
  } files[] = {
      {"l_lead_crossing_seed21", CorridorShape::kL, {MoverKind::kLead, MoverKind::kCrossing}, 21},
      {"s_oncoming_rotate_seed22",
       CorridorShape::kS,
       {MoverKind::kOncoming, MoverKind::kRotate},
       22},
      {"l_stop_and_go_physics_seed23",
       CorridorShape::kL,
       {MoverKind::kStopAndGo, MoverKind::kPhysics},
       23},
      {"u_lead_rotate_seed24", CorridorShape::kU, {MoverKind::kLead, MoverKind::kRotate}, 24},
  };
  for (const auto& f : files) {
    const std::string path = std::string("scenarios/generated/") + f.file + ".yaml";
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    const std::string committed = text.str();
    ASSERT_FALSE(committed.empty()) << path;
    GenerateOptions o = Options(f.shape, 2, f.seed);
    o.length_m = 20;
    o.kinds = f.kinds;
    const std::string written = GenerateScenario(o).Yaml("x");
    const size_t body = written.find('\n') + 1;
    const size_t committed_body = committed.find('\n') + 1;
    const size_t end = committed.find("# The expectations below were added by hand");
    ASSERT_NE(end, std::string::npos) << path;
    EXPECT_EQ(committed.substr(committed_body, end - committed_body), written.substr(body))
        << path
        << " differs from the generator's output: regenerate it with the command in its "
           "first line (from scenarios/generated/) and add its expectations again";
  }
}

TEST(Generate, TheSameSeedGivesTheSameBytes) {
  const GenerateOptions o = Options(CorridorShape::kS, 4, 11);
  const std::string first = GenerateScenario(o).Yaml("mmvo generate");
  EXPECT_EQ(first, GenerateScenario(o).Yaml("mmvo generate"));
  EXPECT_NE(first, GenerateScenario(Options(CorridorShape::kS, 4, 12)).Yaml("mmvo generate"));
}

TEST(Generate, TheFileReadsBackToTheSameScenario) {
  const GeneratedScenario g = GenerateScenario(Options(CorridorShape::kU, 7, 5));
  const Scenario read = ParseScenario(g.Yaml("mmvo generate"), "generated.yaml");
  EXPECT_EQ(ScenarioToYaml(read), ScenarioToYaml(g.scenario));
}

// Legs and turns: straight 1 leg, L 2, S 3 turning back, U 3 turning the same way; the path
// is the asked length.
TEST(Generate, TheLayoutHasTheAskedShapeAndLength) {
  const struct {
    CorridorShape shape;
    size_t legs;
    int turn_product;  // product of the turns' signs (S: -1, U: +1; 0: either)
  } cases[] = {{CorridorShape::kStraight, 1, 1},
               {CorridorShape::kL, 2, 0},
               {CorridorShape::kS, 3, -1},
               {CorridorShape::kU, 3, 1}};
  for (const auto& c : cases) {
    for (uint64_t seed : {1, 2, 3}) {
      GenerateOptions o = Options(c.shape, 0, seed);
      o.length_m = 30;
      const Scenario s = GenerateScenario(o).scenario;
      const auto& path = s.robot.path;
      ASSERT_EQ(path.size(), c.legs + 1) << ShapeName(c.shape);
      EXPECT_NEAR(Polyline(path).Length(), 30, 1e-9) << ShapeName(c.shape);
      int product = 1;
      for (size_t k = 1; k + 1 < path.size(); ++k) {
        const Vec2 a = path[k] - path[k - 1], b = path[k + 1] - path[k];
        const double cross = a.x() * b.y() - a.y() * b.x();
        EXPECT_NEAR(a.dot(b), 0, 1e-9) << "corners are right angles";
        product *= cross > 0 ? 1 : -1;
        EXPECT_GE(a.norm(), o.min_leg_m - 1e-9);
      }
      if (c.turn_product != 0) {
        EXPECT_EQ(product, c.turn_product) << ShapeName(c.shape) << " seed " << seed;
      }
      EXPECT_EQ(s.floor_plan.corridors.size(), c.legs);
      for (const Corridor& corridor : s.floor_plan.corridors) {
        EXPECT_GE(corridor.width_m, o.min_width_m);
        EXPECT_LE(corridor.width_m, o.max_width_m);
      }
    }
  }
}

// Frames in which the centre of mover k lies in the left camera's image, 0.5-10 m ahead.
int FramesInView(const Scenario& s, size_t k) {
  FrameSource source(s, /*render=*/false);
  const int frames = int(std::floor(s.duration_s * s.camera.fps));
  int seen = 0;
  for (int i = 0; i < frames; ++i) {
    const FrameTruth truth = source.Truth(i);
    const Vec3 p = truth.world_from_cam0.inverse() * truth.world_from_objects[k].translation();
    if (p.z() < 0.5 || p.z() > 10) continue;
    const double u = s.camera.fx * p.x() / p.z() + s.camera.cx;
    const double v = s.camera.fy * p.y() / p.z() + s.camera.cy;
    seen += u >= 0 && u < s.camera.width && v >= 0 && v < s.camera.height;
  }
  return seen;
}

TEST(Generate, EveryKindOfMoverIsWhereTheRobotSeesIt) {
  for (MoverKind kind : AllMoverKinds()) {
    for (uint64_t seed : {1, 2, 3}) {
      GenerateOptions o = Options(CorridorShape::kL, 1, seed);
      o.kinds = {kind};
      const GeneratedScenario g = GenerateScenario(o);
      ASSERT_EQ(g.movers.size(), 1u);
      EXPECT_EQ(g.movers[0].kind, kind);
      EXPECT_EQ(g.scenario.movers[0].name, KindName(kind) + "_1");
      const int seen = FramesInView(g.scenario, 0);
      EXPECT_GE(seen, int(2 * g.scenario.camera.fps))
          << KindName(kind) << " seed " << seed << ": in view in " << seen
          << " frames, fewer than 2 s";
    }
  }
}

TEST(Generate, KindsAreUsedInTurn) {
  GenerateOptions o = Options(CorridorShape::kS, 4, 2);
  o.kinds = {MoverKind::kRotate, MoverKind::kCrossing};
  const GeneratedScenario g = GenerateScenario(o);
  ASSERT_EQ(g.movers.size(), 4u);
  const MoverKind expected[] = {MoverKind::kRotate, MoverKind::kCrossing, MoverKind::kRotate,
                                MoverKind::kCrossing};
  for (size_t i = 0; i < 4; ++i) EXPECT_EQ(g.movers[i].kind, expected[i]) << i;
}

TEST(Generate, NamesParseAndUnknownOnesSayWhatIsKnown) {
  for (MoverKind kind : AllMoverKinds()) EXPECT_EQ(ParseKind(KindName(kind)), kind);
  EXPECT_EQ(ParseShape("U"), CorridorShape::kU);
  try {
    ParseKind("walker");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("stop_and_go"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ParseShape("Z"), std::invalid_argument);
}

TEST(Generate, BadOptionsAreRefused) {
  GenerateOptions o = Options(CorridorShape::kU, 1, 1);
  o.length_m = 10;  // two legs of 4 m and a middle of 4 m do not fit
  try {
    GenerateScenario(o);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("length_m"), std::string::npos) << e.what();
  }
  o = Options(CorridorShape::kL, 1, 1);
  o.min_width_m = 3, o.max_width_m = 2;
  EXPECT_THROW(GenerateScenario(o), std::invalid_argument);
  o = Options(CorridorShape::kL, -1, 1);
  EXPECT_THROW(GenerateScenario(o), std::invalid_argument);
}

TEST(Generate, AFloorTooSmallSaysWhichMoverFoundNoRoom) {
  GenerateOptions o = Options(CorridorShape::kStraight, 30, 1);
  o.length_m = 8;
  o.kinds = {MoverKind::kRotate};
  o.attempts_per_mover = 20;
  o.layout_attempts = 2;
  try {
    GenerateScenario(o);
    FAIL();
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("(rotate) found no clear place"), std::string::npos) << what;
    EXPECT_NE(what.find("fewer movers"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace sim
