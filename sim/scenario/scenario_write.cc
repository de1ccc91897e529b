// ScenarioToYaml: the fully resolved scenario, keys in the order of scenario_schema.cc.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>

#include "sim/scenario/scenario_schema.h"
#include "sim/scenario/scenario_yaml.h"
#include "sim/scenario/yaml_fields.h"

namespace sim {
namespace {

using internal::FormatDegrees;
using internal::FormatNumber;

// Strings that YAML would read as something else (a number, a boolean, null) are quoted so
// that other YAML readers see a string too.
bool NeedsQuotes(const std::string& text) {
  if (text.empty() || text == "~") return true;
  std::string lower = text;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  for (const char* word : {"true", "false", "null", "yes", "no", "on", "off", "y", "n"}) {
    if (lower == word) return true;
  }
  const char first = text[0];
  return std::isdigit(static_cast<unsigned char>(first)) || first == '-' || first == '+' ||
         first == '.';
}

class Writer {
 public:
  Writer() { out_.SetIndent(2); }
  std::string Text() const { return std::string(out_.c_str()) + "\n"; }

  void BeginMap(const std::string& key) { Key(key), out_ << YAML::BeginMap; }
  void BeginMap() { out_ << YAML::BeginMap; }
  void EndMap() { out_ << YAML::EndMap; }
  void BeginList(const std::string& key) { Key(key), out_ << YAML::BeginSeq; }
  void EndList() { out_ << YAML::EndSeq; }
  void Comment(const std::string& text) { out_ << YAML::Comment(text); }

  void Number(const std::string& key, double value) { Key(key), out_ << FormatNumber(value); }
  void Degrees(const std::string& key, double rad) { Key(key), out_ << FormatDegrees(rad); }
  void Integer(const std::string& key, int64_t value) { Key(key), out_ << value; }
  void Unsigned(const std::string& key, uint64_t value) { Key(key), out_ << value; }
  void Bool(const std::string& key, bool value) { Key(key), out_ << (value ? "true" : "false"); }
  void String(const std::string& key, const std::string& value) {
    Key(key);
    if (NeedsQuotes(value)) out_ << YAML::DoubleQuoted;
    out_ << value;
  }
  void Point(const std::string& key, const Vec2& p) { Key(key), FlowPoint(p); }
  void Size(const std::string& key, const Vec3& p) {
    Key(key);
    out_ << YAML::Flow << YAML::BeginSeq << FormatNumber(p.x()) << FormatNumber(p.y())
         << FormatNumber(p.z()) << YAML::EndSeq;
  }
  void Points(const std::string& key, const std::vector<Vec2>& points) {
    Key(key);
    out_ << YAML::Flow << YAML::BeginSeq;
    for (const Vec2& p : points) FlowPoint(p);
    out_ << YAML::EndSeq;
  }
  void Texture(const std::string& key, const TextureSpec& spec) {
    Key(key);
    out_ << YAML::Flow << YAML::BeginMap;
    String("name", spec.name);
    Unsigned("seed", spec.seed);
    Number("scale", spec.scale);
    Number("contrast", spec.contrast);
    Number("albedo", spec.albedo);
    out_ << YAML::EndMap;
  }

 private:
  void Key(const std::string& key) { out_ << YAML::Key << key << YAML::Value; }
  void FlowPoint(const Vec2& p) {
    out_ << YAML::Flow << YAML::BeginSeq << FormatNumber(p.x()) << FormatNumber(p.y())
         << YAML::EndSeq;
  }
  YAML::Emitter out_;
};

void WriteCorridor(Writer& w, const Corridor& c) {
  w.BeginMap();
  w.String("name", c.name);
  w.Points("centre_line", c.centre_line);
  w.Number("width_m", c.width_m);
  w.Number("height_m", c.height_m);
  w.Texture("wall", c.wall);
  w.Texture("floor", c.floor);
  w.Texture("ceiling", c.ceiling);
  w.EndMap();
}

void WriteOpenArea(Writer& w, const OpenArea& a) {
  w.BeginMap();
  w.String("name", a.name);
  w.Point("centre", a.centre);
  w.Point("size", a.size);
  w.Degrees("yaw_deg", a.yaw_rad);
  w.Number("height_m", a.height_m);
  w.Texture("wall", a.wall);
  w.Texture("floor", a.floor);
  w.Texture("ceiling", a.ceiling);
  w.EndMap();
}

void WriteProp(Writer& w, const Prop& p) {
  w.BeginMap();
  w.String("type", NameOf(PropTypeNames(), p.type));
  w.String("corridor", p.corridor);
  w.String("side", p.side > 0 ? "left" : "right");
  w.Number("at_m", p.at_m);
  w.Number("every_m", p.every_m);
  w.Number("until_m", p.until_m);
  w.Number("width_m", p.width_m);
  w.Number("height_m", p.height_m);
  w.Number("elevation_m", p.elevation_m);
  w.Number("depth_m", p.depth_m);
  w.Texture("texture", p.texture);
  w.EndMap();
}

void WriteFloorPlan(Writer& w, const FloorPlan& plan) {
  w.BeginMap("floor_plan");
  w.BeginList("corridors");
  for (const Corridor& corridor : plan.corridors) WriteCorridor(w, corridor);
  w.EndList();
  w.BeginList("open_areas");
  for (const OpenArea& area : plan.open_areas) WriteOpenArea(w, area);
  w.EndList();
  w.BeginList("props");
  for (const Prop& prop : plan.props) WriteProp(w, prop);
  w.EndList();
  w.BeginMap("skirting");
  w.Bool("enabled", plan.skirting.enabled);
  w.Number("height_m", plan.skirting.height_m);
  w.Number("depth_m", plan.skirting.depth_m);
  w.Texture("texture", plan.skirting.texture);
  w.EndMap();
  w.BeginMap("lighting");
  w.Number("spacing_m", plan.lighting.spacing_m);
  w.Number("panel_size_m", plan.lighting.panel_size_m);
  w.Number("intensity", plan.lighting.intensity);
  w.Number("ambient", plan.lighting.ambient);
  w.EndMap();
  w.EndMap();
}

void WriteCamera(Writer& w, const CameraModel& c) {
  w.BeginMap("camera");
  w.Integer("width", c.width);
  w.Integer("height", c.height);
  w.Number("fx", c.fx);
  w.Number("fy", c.fy);
  w.Number("cx", c.cx);
  w.Number("cy", c.cy);
  w.Number("baseline_m", c.baseline_m);
  w.Number("fps", c.fps);
  w.Integer("supersampling", c.supersampling);
  w.Number("exposure_s", c.exposure_s);
  w.Bool("motion_blur", c.motion_blur);
  w.Number("full_well_e", c.full_well_e);
  w.Number("read_noise_e", c.read_noise_e);
  w.Number("exposure_gain", c.exposure_gain);
  w.Number("gamma", c.gamma);
  w.Number("vignetting", c.vignetting);
  w.Bool("noise", c.noise);
  w.Number("mount_height_m", c.mount_height_m);
  w.Number("mount_forward_m", c.mount_forward_m);
  w.Degrees("mount_pitch_deg", c.mount_pitch_rad);
  w.EndMap();
}

void WriteLidar(Writer& w, const LidarModel& l) {
  w.BeginMap("lidar");
  w.Bool("enabled", l.enabled);
  w.Integer("beams", l.beams);
  w.Degrees("fov_deg", l.fov_rad);
  w.Number("range_min_m", l.range_min_m);
  w.Number("range_max_m", l.range_max_m);
  w.Number("rate_hz", l.rate_hz);
  w.Number("sweep_s", l.sweep_s);
  w.Number("sigma_near_m", l.sigma_near_m);
  w.Number("sigma_far_m", l.sigma_far_m);
  w.Number("split_m", l.split_m);
  w.Number("mount_height_m", l.mount_height_m);
  w.Number("mount_forward_m", l.mount_forward_m);
  w.Bool("noise", l.noise);
  w.EndMap();
}

void WriteRobot(Writer& w, const Robot& r) {
  w.BeginMap("robot");
  w.String("mode", NameOf(RobotModeNames(), r.mode));
  w.Points("path", r.path);
  // Without start_yaw_deg the heading is derived from the path; writing it would fix it.
  if (r.start_yaw_given) w.Degrees("start_yaw_deg", r.start_yaw_rad);
  w.Number("speed_mps", r.speed_mps);
  w.Number("max_accel_mps2", r.max_accel_mps2);
  w.Degrees("max_turn_rate_deg_s", r.max_turn_rate_rad_s);
  w.Number("start_delay_s", r.start_delay_s);
  w.Size("body_size", r.body_size);
  if (r.mode == Robot::Mode::kForwardBack) {
    w.Number("forward_back_distance_m", r.forward_back_distance_m);
    w.Integer("forward_back_legs", r.forward_back_legs);
    w.Number("pause_s", r.pause_s);
  }
  w.EndMap();
}

void WriteScriptKey(Writer& w, const MoverScript& s, const std::string& key) {
  if (key == "type") w.String(key, NameOf(ScriptTypeNames(), s.type));
  if (key == "start_s") w.Number(key, s.start_s);
  if (key == "end_s") w.Number(key, s.end_s);
  if (key == "speed_mps") w.Number(key, s.speed_mps);
  if (key == "waypoints") w.Points(key, s.waypoints);
  if (key == "gap_min_m") w.Number(key, s.gap_min_m);
  if (key == "gap_max_m") w.Number(key, s.gap_max_m);
  if (key == "gap_period_s") w.Number(key, s.gap_period_s);
  if (key == "centre") w.Point(key, s.centre);
  if (key == "side_m") w.Number(key, s.side_m);
  if (key == "corner_radius_m") w.Number(key, s.corner_radius_m);
  if (key == "yaw_rate_deg_s") w.Degrees(key, s.yaw_rate_rad_s);
  if (key == "start_yaw_deg") w.Degrees(key, s.start_yaw_rad);
  if (key == "go_s") w.Number(key, s.go_s);
  if (key == "stop_s") w.Number(key, s.stop_s);
  if (key == "velocity") w.Point(key, s.velocity);
  if (key == "spin_deg_s") w.Degrees(key, s.spin_rad_s);
  if (key == "drop_height_m") w.Number(key, s.drop_height_m);
  if (key == "mass_kg") w.Number(key, s.mass_kg);
  if (key == "friction") w.Number(key, s.friction);
  if (key == "restitution") w.Number(key, s.restitution);
}

void WriteMover(Writer& w, const Mover& m) {
  w.BeginMap();
  w.Integer("id", m.id);
  w.String("name", m.name);
  w.Size("size", m.size);
  w.Texture("texture", m.texture);
  w.BeginMap("script");
  for (const std::string& key : ScriptKeys(m.script.type)) WriteScriptKey(w, m.script, key);
  w.EndMap();
  w.EndMap();
}

}  // namespace

std::string ScenarioToYaml(const Scenario& scenario) {
  Writer w;
  w.Comment("Resolved scenario: every key with its value, defaults filled in (docs/scenarios.md)");
  w.BeginMap();
  w.String("name", scenario.name);
  w.String("description", scenario.description);
  w.Number("duration_s", scenario.duration_s);
  w.Unsigned("seed", scenario.seed);
  WriteFloorPlan(w, scenario.floor_plan);
  WriteCamera(w, scenario.camera);
  WriteLidar(w, scenario.lidar);
  WriteRobot(w, scenario.robot);
  w.BeginList("movers");
  for (const Mover& mover : scenario.movers) WriteMover(w, mover);
  w.EndList();
  w.EndMap();
  return w.Text();
}

}  // namespace sim
