// ParseScenario and LoadScenario: the top level, camera, robot and movers (the floor plan is in
// floor_plan_parse.cc).
#include "sim/scenario/scenario_parse.h"

#include <fstream>
#include <optional>
#include <sstream>

#include "sim/scenario/scenario_schema.h"
#include "sim/scenario/scenario_yaml.h"

namespace sim {
namespace internal {
namespace {

constexpr int kMaxImageSide = 16384;  // [px] beyond any camera we simulate
constexpr int kMaxSupersampling = 8;  // 64 rays per pixel is plenty for anti-aliasing

CameraModel ReadCamera(const Value& value) {
  MapReader map(value, keys::kCamera);
  CameraModel camera;
  map.Integer("width", &camera.width, 1, kMaxImageSide);
  map.Integer("height", &camera.height, 1, kMaxImageSide);
  map.Number("fx", &camera.fx, Range::Positive());
  map.Number("fy", &camera.fy, Range::Positive());
  map.Number("cx", &camera.cx);
  map.Number("cy", &camera.cy);
  map.Number("baseline_m", &camera.baseline_m, Range::Positive());
  map.Number("fps", &camera.fps, Range::Positive());
  map.Integer("supersampling", &camera.supersampling, 1, kMaxSupersampling);
  map.Number("exposure_s", &camera.exposure_s, Range::Positive());
  map.Bool("motion_blur", &camera.motion_blur);
  map.Number("full_well_e", &camera.full_well_e, Range::Positive());
  map.Number("read_noise_e", &camera.read_noise_e, Range::NonNegative());
  map.Number("exposure_gain", &camera.exposure_gain, Range::Positive());
  map.Number("gamma", &camera.gamma, Range::Positive());
  map.Number("vignetting", &camera.vignetting, {0, 1, false, true});
  map.Bool("noise", &camera.noise);
  map.Number("mount_height_m", &camera.mount_height_m, Range::Positive());
  map.Number("mount_forward_m", &camera.mount_forward_m);
  map.Degrees("mount_pitch_deg", &camera.mount_pitch_rad, Range::Open(-90, 90));
  // Checks between keys come after all keys are read: either key may be the one left default.
  if (camera.cx < 0 || camera.cx > camera.width) {
    map.At("cx").Fail("expected the principal point inside the image, cx in [0, " +
                      std::to_string(camera.width) + "], got " + FormatNumber(camera.cx));
  }
  if (camera.cy < 0 || camera.cy > camera.height) {
    map.At("cy").Fail("expected the principal point inside the image, cy in [0, " +
                      std::to_string(camera.height) + "], got " + FormatNumber(camera.cy));
  }
  if (camera.exposure_s > 1.0 / camera.fps) {
    map.At("exposure_s")
        .Fail("expected exposure_s <= 1 / fps = " + FormatNumber(1.0 / camera.fps) + " s, got " +
              FormatNumber(camera.exposure_s));
  }
  return camera;
}

LidarModel ReadLidar(const Value& value) {
  MapReader map(value, keys::kLidar);
  LidarModel lidar;
  map.Bool("enabled", &lidar.enabled);
  map.Integer("beams", &lidar.beams, 2, 100000);
  map.Degrees("fov_deg", &lidar.fov_rad, {0, 360, true, false});
  map.Number("range_min_m", &lidar.range_min_m, Range::NonNegative());
  map.Number("range_max_m", &lidar.range_max_m, Range::Positive());
  map.Number("rate_hz", &lidar.rate_hz, Range::Positive());
  map.Number("sweep_s", &lidar.sweep_s, Range::Positive());
  map.Number("sigma_near_m", &lidar.sigma_near_m, Range::NonNegative());
  map.Number("sigma_far_m", &lidar.sigma_far_m, Range::NonNegative());
  map.Number("split_m", &lidar.split_m, Range::Positive());
  map.Number("mount_height_m", &lidar.mount_height_m, Range::Positive());
  map.Number("mount_forward_m", &lidar.mount_forward_m);
  map.Bool("noise", &lidar.noise);
  if (lidar.range_max_m <= lidar.range_min_m) {
    map.At(map.Has("range_max_m") ? "range_max_m" : "range_min_m")
        .Fail("expected range_max_m > range_min_m = " + FormatNumber(lidar.range_min_m) + ", got " +
              FormatNumber(lidar.range_max_m));
  }
  if (lidar.sweep_s > 1.0 / lidar.rate_hz) {
    map.At(map.Has("sweep_s") ? "sweep_s" : "rate_hz")
        .Fail("expected sweep_s <= 1 / rate_hz = " + FormatNumber(1.0 / lidar.rate_hz) +
              " s, got " + FormatNumber(lidar.sweep_s));
  }
  return lidar;
}

Robot ReadRobot(const Value& value) {
  MapReader map(value, keys::kRobot);
  Robot robot;
  robot.where = value.where();
  if (const std::optional<Value> mode = map.Find("mode")) {
    robot.mode = mode->Enum(RobotModeNames(), "a robot mode");
  }
  const std::string mode_name = NameOf(RobotModeNames(), robot.mode);
  map.RestrictTo(RobotKeys(robot.mode),
                 "does not apply to mode '" + mode_name + "' (only to forward_back)");
  // forward_back needs only the start position; its heading may come from start_yaw_deg.
  robot.path = map.Get("path").Polyline(robot.mode == Robot::Mode::kFollowPath ? 2 : 1);
  robot.start_yaw_given = map.Degrees("start_yaw_deg", &robot.start_yaw_rad);
  map.Number("speed_mps", &robot.speed_mps, Range::Positive());
  map.Number("max_accel_mps2", &robot.max_accel_mps2, Range::Positive());
  map.Degrees("max_turn_rate_deg_s", &robot.max_turn_rate_rad_s, Range::Positive());
  map.Number("start_delay_s", &robot.start_delay_s, Range::NonNegative());
  map.Number("forward_back_distance_m", &robot.forward_back_distance_m, Range::Positive());
  map.Integer("forward_back_legs", &robot.forward_back_legs, 1, 1000);
  map.Number("pause_s", &robot.pause_s, Range::NonNegative());
  if (const std::optional<Value> size = map.Find("body_size")) {
    robot.body_size = size->Point3(Range::Positive());
  }
  return robot;
}

void CheckScript(const MapReader& map, const MoverScript& script) {
  if (script.end_s <= script.start_s) {
    map.At(map.Has("end_s") ? "end_s" : "start_s")
        .Fail("expected end_s > start_s, got start_s = " + FormatNumber(script.start_s) +
              " and end_s = " + FormatNumber(script.end_s));
  }
  if (script.gap_min_m > script.gap_max_m) {
    map.At(map.Has("gap_max_m") ? "gap_max_m" : "gap_min_m")
        .Fail("expected gap_min_m <= gap_max_m, got gap_min_m = " + FormatNumber(script.gap_min_m) +
              " and gap_max_m = " + FormatNumber(script.gap_max_m));
  }
  if (script.corner_radius_m > script.side_m / 2) {
    map.At(map.Has("corner_radius_m") ? "corner_radius_m" : "side_m")
        .Fail("expected corner_radius_m <= side_m / 2, got corner_radius_m = " +
              FormatNumber(script.corner_radius_m) +
              " and side_m = " + FormatNumber(script.side_m));
  }
}

MoverScript ReadScript(const Value& value) {
  MapReader map(value, keys::kScript);
  MoverScript script;
  script.type = map.Get("type").Enum(ScriptTypeNames(), "a script type");
  map.RestrictTo(ScriptKeys(script.type),
                 "does not apply to script type '" + NameOf(ScriptTypeNames(), script.type) + "'");
  map.Number("start_s", &script.start_s, Range::NonNegative());
  map.Number("end_s", &script.end_s);
  map.Number("speed_mps", &script.speed_mps, Range::Positive());
  using Type = MoverScript::Type;
  if (script.type == Type::kPath || script.type == Type::kStopGo) {
    script.waypoints = map.Get("waypoints").Polyline(2);
  } else if (script.type == Type::kBackForth) {
    const Value waypoints = map.Get("waypoints");
    script.waypoints = waypoints.Polyline(2);
    if (script.waypoints.size() != 2) {
      waypoints.Fail("expected exactly 2 points (the two ends), got " +
                     std::to_string(script.waypoints.size()));
    }
  }
  map.Number("gap_min_m", &script.gap_min_m, Range::Positive());
  map.Number("gap_max_m", &script.gap_max_m, Range::Positive());
  map.Number("gap_period_s", &script.gap_period_s, Range::Positive());
  map.Point2("centre", &script.centre);
  map.Number("side_m", &script.side_m, Range::Positive());
  map.Number("corner_radius_m", &script.corner_radius_m, Range::NonNegative());
  map.Degrees("yaw_rate_deg_s", &script.yaw_rate_rad_s);
  map.Degrees("start_yaw_deg", &script.start_yaw_rad);
  map.Number("go_s", &script.go_s, Range::Positive());
  map.Number("stop_s", &script.stop_s, Range::NonNegative());
  map.Point2("velocity", &script.velocity);
  map.Degrees("spin_deg_s", &script.spin_rad_s);
  map.Number("drop_height_m", &script.drop_height_m, Range::NonNegative());
  map.Number("mass_kg", &script.mass_kg, Range::Positive());
  map.Number("friction", &script.friction, Range::NonNegative());
  map.Number("restitution", &script.restitution, Range::Closed(0, 1));
  CheckScript(map, script);
  return script;
}

Mover ReadMover(const Value& value, const std::vector<Mover>& previous) {
  MapReader map(value, keys::kMover);
  Mover mover;
  mover.where = value.where();
  map.Integer("id", &mover.id, 1, 65535);
  for (const Mover& other : previous) {
    if (other.id == mover.id) {
      map.At("id").Fail("expected an id not used by another mover, got " +
                        std::to_string(mover.id) + " again (first at " + other.where + ")");
    }
  }
  map.String("name", &mover.name);
  if (const std::optional<Value> size = map.Find("size")) {
    mover.size = size->Point3(Range::Positive());
  }
  ReadTextureKey(map, "texture", &mover.texture);
  mover.script = ReadScript(map.Get("script"));
  return mover;
}

Scenario ReadScenario(const Value& root) {
  MapReader map(root, keys::kScenario);
  Scenario scenario;
  scenario.source_path = root.source();
  const Value name = map.Get("name");
  scenario.name = name.String();
  if (scenario.name.empty()) name.Expected("a non-empty name");
  map.String("description", &scenario.description);
  scenario.duration_s = map.Get("duration_s").Number(Range::Positive());
  map.Unsigned("seed", &scenario.seed);
  scenario.floor_plan = ReadFloorPlan(map.Get("floor_plan"));
  if (const std::optional<Value> camera = map.Find("camera")) {
    scenario.camera = ReadCamera(*camera);
  }
  if (const std::optional<Value> lidar = map.Find("lidar")) scenario.lidar = ReadLidar(*lidar);
  scenario.robot = ReadRobot(map.Get("robot"));
  if (const std::optional<Value> movers = map.Find("movers")) {
    for (const Value& item : movers->Items()) {
      scenario.movers.push_back(ReadMover(item, scenario.movers));
    }
  }
  return scenario;
}

}  // namespace
}  // namespace internal

Scenario ParseScenario(const std::string& yaml_text, const std::string& source_name) {
  using internal::Where;
  try {
    const std::vector<YAML::Node> documents = YAML::LoadAll(yaml_text);
    if (documents.empty()) {
      throw ScenarioError(source_name + ":1:1: expected a map of scenario keys, got nothing");
    }
    if (documents.size() > 1) {
      throw ScenarioError(Where(source_name, documents[1].Mark()) +
                          ": expected one YAML document, got " + std::to_string(documents.size()));
    }
    const YAML::Node& root = documents[0];
    return internal::ReadScenario(internal::Value(root, "", root.Mark(), &source_name));
  } catch (const YAML::Exception& e) {
    // Syntax errors (and anything else yaml-cpp rejects) keep yaml-cpp's position.
    throw ScenarioError(Where(source_name, e.mark) + ": YAML syntax error: " + e.msg);
  }
}

Scenario LoadScenario(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw ScenarioError(path.string() + ": cannot open the scenario file");
  std::ostringstream text;
  text << file.rdbuf();
  if (file.bad()) throw ScenarioError(path.string() + ": cannot read the scenario file");
  return ParseScenario(text.str(), path.string());
}

}  // namespace sim
