// Test helpers for scenarios: a field-by-field comparison that names the differing field, and
// the list of key paths a resolved scenario writes. Test-only (header with gtest).
#pragma once

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <set>
#include <string>
#include <vector>

#include "sim/scenario/scenario.h"
#include "sim/scenario/scenario_schema.h"
#include "sim/scenario/scenario_yaml.h"

namespace sim {

// Compares every field of two scenarios except `where` and `source_path` (which name the
// file a scenario came from, not its content).
inline void ExpectSameTexture(const TextureSpec& a, const TextureSpec& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.scale, b.scale);
  EXPECT_EQ(a.contrast, b.contrast);
  EXPECT_EQ(a.albedo, b.albedo);
}

inline void ExpectSameFloorPlan(const FloorPlan& a, const FloorPlan& b) {
  ASSERT_EQ(a.corridors.size(), b.corridors.size());
  for (size_t i = 0; i < a.corridors.size(); ++i) {
    SCOPED_TRACE("corridor " + std::to_string(i));
    const Corridor &x = a.corridors[i], &y = b.corridors[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.centre_line, y.centre_line);
    EXPECT_EQ(x.width_m, y.width_m);
    EXPECT_EQ(x.height_m, y.height_m);
    ExpectSameTexture(x.wall, y.wall);
    ExpectSameTexture(x.floor, y.floor);
    ExpectSameTexture(x.ceiling, y.ceiling);
  }
  ASSERT_EQ(a.open_areas.size(), b.open_areas.size());
  for (size_t i = 0; i < a.open_areas.size(); ++i) {
    SCOPED_TRACE("open area " + std::to_string(i));
    const OpenArea &x = a.open_areas[i], &y = b.open_areas[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.centre, y.centre);
    EXPECT_EQ(x.size, y.size);
    EXPECT_EQ(x.yaw_rad, y.yaw_rad);
    EXPECT_EQ(x.height_m, y.height_m);
    ExpectSameTexture(x.wall, y.wall);
    ExpectSameTexture(x.floor, y.floor);
    ExpectSameTexture(x.ceiling, y.ceiling);
  }
  ASSERT_EQ(a.props.size(), b.props.size());
  for (size_t i = 0; i < a.props.size(); ++i) {
    SCOPED_TRACE("prop " + std::to_string(i));
    const Prop &x = a.props[i], &y = b.props[i];
    EXPECT_EQ(x.type, y.type);
    EXPECT_EQ(x.corridor, y.corridor);
    EXPECT_EQ(x.side, y.side);
    EXPECT_EQ(x.at_m, y.at_m);
    EXPECT_EQ(x.every_m, y.every_m);
    EXPECT_EQ(x.until_m, y.until_m);
    EXPECT_EQ(x.width_m, y.width_m);
    EXPECT_EQ(x.height_m, y.height_m);
    EXPECT_EQ(x.elevation_m, y.elevation_m);
    EXPECT_EQ(x.depth_m, y.depth_m);
    ExpectSameTexture(x.texture, y.texture);
  }
  EXPECT_EQ(a.skirting.enabled, b.skirting.enabled);
  EXPECT_EQ(a.skirting.height_m, b.skirting.height_m);
  EXPECT_EQ(a.skirting.depth_m, b.skirting.depth_m);
  ExpectSameTexture(a.skirting.texture, b.skirting.texture);
  EXPECT_EQ(a.lighting.spacing_m, b.lighting.spacing_m);
  EXPECT_EQ(a.lighting.panel_size_m, b.lighting.panel_size_m);
  EXPECT_EQ(a.lighting.intensity, b.lighting.intensity);
  EXPECT_EQ(a.lighting.ambient, b.lighting.ambient);
}

inline void ExpectSameCamera(const CameraModel& a, const CameraModel& b) {
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  EXPECT_EQ(a.fx, b.fx);
  EXPECT_EQ(a.fy, b.fy);
  EXPECT_EQ(a.cx, b.cx);
  EXPECT_EQ(a.cy, b.cy);
  EXPECT_EQ(a.baseline_m, b.baseline_m);
  EXPECT_EQ(a.fps, b.fps);
  EXPECT_EQ(a.supersampling, b.supersampling);
  EXPECT_EQ(a.exposure_s, b.exposure_s);
  EXPECT_EQ(a.motion_blur, b.motion_blur);
  EXPECT_EQ(a.full_well_e, b.full_well_e);
  EXPECT_EQ(a.read_noise_e, b.read_noise_e);
  EXPECT_EQ(a.exposure_gain, b.exposure_gain);
  EXPECT_EQ(a.gamma, b.gamma);
  EXPECT_EQ(a.vignetting, b.vignetting);
  EXPECT_EQ(a.noise, b.noise);
  EXPECT_EQ(a.mount_height_m, b.mount_height_m);
  EXPECT_EQ(a.mount_forward_m, b.mount_forward_m);
  EXPECT_EQ(a.mount_pitch_rad, b.mount_pitch_rad);
}

inline void ExpectSameLidar(const LidarModel& a, const LidarModel& b) {
  EXPECT_EQ(a.enabled, b.enabled);
  EXPECT_EQ(a.beams, b.beams);
  EXPECT_EQ(a.fov_rad, b.fov_rad);
  EXPECT_EQ(a.range_min_m, b.range_min_m);
  EXPECT_EQ(a.range_max_m, b.range_max_m);
  EXPECT_EQ(a.rate_hz, b.rate_hz);
  EXPECT_EQ(a.sweep_s, b.sweep_s);
  EXPECT_EQ(a.sigma_near_m, b.sigma_near_m);
  EXPECT_EQ(a.sigma_far_m, b.sigma_far_m);
  EXPECT_EQ(a.split_m, b.split_m);
  EXPECT_EQ(a.mount_height_m, b.mount_height_m);
  EXPECT_EQ(a.mount_forward_m, b.mount_forward_m);
  EXPECT_EQ(a.noise, b.noise);
}

inline void ExpectSameRobot(const Robot& a, const Robot& b) {
  EXPECT_EQ(a.mode, b.mode);
  EXPECT_EQ(a.path, b.path);
  EXPECT_EQ(a.start_yaw_rad, b.start_yaw_rad);
  EXPECT_EQ(a.start_yaw_given, b.start_yaw_given);
  EXPECT_EQ(a.speed_mps, b.speed_mps);
  EXPECT_EQ(a.max_accel_mps2, b.max_accel_mps2);
  EXPECT_EQ(a.max_turn_rate_rad_s, b.max_turn_rate_rad_s);
  EXPECT_EQ(a.forward_back_distance_m, b.forward_back_distance_m);
  EXPECT_EQ(a.forward_back_legs, b.forward_back_legs);
  EXPECT_EQ(a.pause_s, b.pause_s);
  EXPECT_EQ(a.body_size, b.body_size);
  EXPECT_EQ(a.start_delay_s, b.start_delay_s);
}

inline void ExpectSameScript(const MoverScript& a, const MoverScript& b) {
  EXPECT_EQ(a.type, b.type);
  EXPECT_EQ(a.start_s, b.start_s);
  EXPECT_EQ(a.end_s, b.end_s);
  EXPECT_EQ(a.speed_mps, b.speed_mps);
  EXPECT_EQ(a.waypoints, b.waypoints);
  EXPECT_EQ(a.gap_min_m, b.gap_min_m);
  EXPECT_EQ(a.gap_max_m, b.gap_max_m);
  EXPECT_EQ(a.gap_period_s, b.gap_period_s);
  EXPECT_EQ(a.centre, b.centre);
  EXPECT_EQ(a.side_m, b.side_m);
  EXPECT_EQ(a.corner_radius_m, b.corner_radius_m);
  EXPECT_EQ(a.yaw_rate_rad_s, b.yaw_rate_rad_s);
  EXPECT_EQ(a.start_yaw_rad, b.start_yaw_rad);
  EXPECT_EQ(a.go_s, b.go_s);
  EXPECT_EQ(a.stop_s, b.stop_s);
  EXPECT_EQ(a.velocity, b.velocity);
  EXPECT_EQ(a.spin_rad_s, b.spin_rad_s);
  EXPECT_EQ(a.drop_height_m, b.drop_height_m);
  EXPECT_EQ(a.mass_kg, b.mass_kg);
  EXPECT_EQ(a.friction, b.friction);
  EXPECT_EQ(a.restitution, b.restitution);
}

inline void ExpectSameScenario(const Scenario& a, const Scenario& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.description, b.description);
  EXPECT_EQ(a.duration_s, b.duration_s);
  EXPECT_EQ(a.seed, b.seed);
  ExpectSameFloorPlan(a.floor_plan, b.floor_plan);
  {
    SCOPED_TRACE("camera");
    ExpectSameCamera(a.camera, b.camera);
  }
  {
    SCOPED_TRACE("lidar");
    ExpectSameLidar(a.lidar, b.lidar);
  }
  {
    SCOPED_TRACE("robot");
    ExpectSameRobot(a.robot, b.robot);
  }
  ASSERT_EQ(a.movers.size(), b.movers.size());
  for (size_t i = 0; i < a.movers.size(); ++i) {
    SCOPED_TRACE("mover " + std::to_string(i));
    EXPECT_EQ(a.movers[i].id, b.movers[i].id);
    EXPECT_EQ(a.movers[i].name, b.movers[i].name);
    EXPECT_EQ(a.movers[i].size, b.movers[i].size);
    ExpectSameTexture(a.movers[i].texture, b.movers[i].texture);
    ExpectSameScript(a.movers[i].script, b.movers[i].script);
  }
}

// Key paths ("floor_plan.corridors[].width_m") in the resolved YAML of a scenario; textures
// count as one key (their own keys are documented once).
inline void CollectKeyPaths(const YAML::Node& node, const std::string& path,
                            std::set<std::string>* out) {
  if (node.IsSequence()) {
    for (const YAML::Node& item : node) CollectKeyPaths(item, path + "[]", out);
    return;
  }
  if (!node.IsMap() || (node["name"] && node["seed"] && node["albedo"])) return;
  for (const auto& pair : node) {
    const std::string key = (path.empty() ? "" : path + ".") + pair.first.Scalar();
    out->insert(key);
    CollectKeyPaths(pair.second, key, out);
  }
}

// Parses `yaml` as "bad.yaml" and checks the ScenarioError: it starts with
// "bad.yaml:<position>: key '<key>': " (no key part when `key` is empty) and contains `fragment`.
inline void ExpectScenarioError(const std::string& yaml, const std::string& position,
                                const std::string& key, const std::string& fragment) {
  try {
    ParseScenario(yaml, "bad.yaml");
    ADD_FAILURE() << "no error for:\n" << yaml;
  } catch (const ScenarioError& e) {
    const std::string what = e.what();
    const std::string prefix =
        "bad.yaml:" + position + ": " + (key.empty() ? "" : "key '" + key + "': ");
    EXPECT_EQ(what.substr(0, prefix.size()), prefix) << what;
    EXPECT_NE(what.find(fragment), std::string::npos) << what;
  }
}

// The minimal valid scenario (8 lines); tests append keys from line 9 on.
inline const std::string kBaseYaml = R"(name: t
duration_s: 5
floor_plan:
  corridors:
    - name: main
      centre_line: [[0, 0], [10, 0]]
robot:
  path: [[1, 0], [9, 0]]
)";

// kBaseYaml with one mover (id 1) whose script body (indented 6) starts at line 12.
inline std::string WithScript(const std::string& script_body) {
  return kBaseYaml + "movers:\n  - id: 1\n    script:\n" + script_body;
}

inline std::vector<std::string> AllKeyPaths(const Scenario& scenario) {
  std::set<std::string> paths;
  CollectKeyPaths(YAML::Load(ScenarioToYaml(scenario)), "", &paths);
  return {paths.begin(), paths.end()};
}

}  // namespace sim
