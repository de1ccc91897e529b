#include "sim/scenario/scenario_schema.h"

#include <algorithm>

namespace sim {

const NameTable<Prop::Type>& PropTypeNames() {
  static const NameTable<Prop::Type> table = {{"door", Prop::Type::kDoor},
                                              {"poster", Prop::Type::kPoster},
                                              {"notice_board", Prop::Type::kNoticeBoard},
                                              {"pillar", Prop::Type::kPillar}};
  return table;
}

const NameTable<Robot::Mode>& RobotModeNames() {
  static const NameTable<Robot::Mode> table = {{"follow_path", Robot::Mode::kFollowPath},
                                               {"forward_back", Robot::Mode::kForwardBack}};
  return table;
}

const NameTable<MoverScript::Type>& ScriptTypeNames() {
  using T = MoverScript::Type;
  static const NameTable<T> table = {{"path", T::kPath},
                                     {"lead", T::kLead},
                                     {"square", T::kSquare},
                                     {"rotate", T::kRotate},
                                     {"back_and_forth", T::kBackForth},
                                     {"stop_and_go", T::kStopGo},
                                     {"physics", T::kPhysics}};
  return table;
}

namespace keys {
const std::vector<std::string> kScenario = {"name",  "description", "duration_s",
                                            "seed",  "floor_plan",  "camera",
                                            "lidar", "robot",       "movers"};
const std::vector<std::string> kLidar = {
    "enabled",        "beams",           "fov_deg",      "range_min_m", "range_max_m",
    "rate_hz",        "sweep_s",         "sigma_near_m", "sigma_far_m", "split_m",
    "mount_height_m", "mount_forward_m", "noise"};
const std::vector<std::string> kFloorPlan = {"corridors", "open_areas", "props", "skirting",
                                             "lighting"};
const std::vector<std::string> kCorridor = {"name", "centre_line", "width_m", "height_m",
                                            "wall", "floor",       "ceiling"};
const std::vector<std::string> kOpenArea = {"name",     "centre", "size",  "yaw_deg",
                                            "height_m", "wall",   "floor", "ceiling"};
const std::vector<std::string> kProp = {"type",        "corridor", "side",    "at_m",
                                        "every_m",     "until_m",  "width_m", "height_m",
                                        "elevation_m", "depth_m",  "texture"};
const std::vector<std::string> kSkirting = {"enabled", "height_m", "depth_m", "texture"};
const std::vector<std::string> kLighting = {"spacing_m", "panel_size_m", "intensity", "ambient"};
const std::vector<std::string> kTexture = {"name", "seed", "scale", "contrast", "albedo"};
const std::vector<std::string> kCamera = {"width",
                                          "height",
                                          "fx",
                                          "fy",
                                          "cx",
                                          "cy",
                                          "baseline_m",
                                          "fps",
                                          "supersampling",
                                          "exposure_s",
                                          "motion_blur",
                                          "full_well_e",
                                          "read_noise_e",
                                          "exposure_gain",
                                          "gamma",
                                          "vignetting",
                                          "noise",
                                          "mount_height_m",
                                          "mount_forward_m",
                                          "mount_pitch_deg"};
const std::vector<std::string> kRobot = {"mode",
                                         "path",
                                         "start_yaw_deg",
                                         "speed_mps",
                                         "max_accel_mps2",
                                         "max_turn_rate_deg_s",
                                         "start_delay_s",
                                         "body_size",
                                         "forward_back_distance_m",
                                         "forward_back_legs",
                                         "pause_s"};
const std::vector<std::string> kMover = {"id", "name", "size", "texture", "script"};
const std::vector<std::string> kScript = {
    "type",          "start_s",      "end_s",     "speed_mps", "waypoints",       "gap_min_m",
    "gap_max_m",     "gap_period_s", "centre",    "side_m",    "corner_radius_m", "yaw_rate_deg_s",
    "start_yaw_deg", "go_s",         "stop_s",    "velocity",  "drop_height_m",   "mass_kg",
    "friction",      "restitution",  "spin_deg_s"};
}  // namespace keys

std::vector<std::string> RobotKeys(Robot::Mode mode) {
  if (mode == Robot::Mode::kForwardBack) return keys::kRobot;
  std::vector<std::string> result = keys::kRobot;
  for (const char* key : {"forward_back_distance_m", "forward_back_legs", "pause_s"}) {
    result.erase(std::find(result.begin(), result.end(), key));
  }
  return result;
}

std::vector<std::string> ScriptKeys(MoverScript::Type type) {
  std::vector<std::string> result = {"type", "start_s", "end_s"};
  std::vector<std::string> specific;
  switch (type) {
    case MoverScript::Type::kPath:
    case MoverScript::Type::kBackForth:
      specific = {"speed_mps", "waypoints"};
      break;
    case MoverScript::Type::kLead:
      specific = {"gap_min_m", "gap_max_m", "gap_period_s"};
      break;
    case MoverScript::Type::kSquare:
      specific = {"speed_mps", "centre", "side_m", "corner_radius_m"};
      break;
    case MoverScript::Type::kRotate:
      specific = {"centre", "yaw_rate_deg_s", "start_yaw_deg"};
      break;
    case MoverScript::Type::kStopGo:
      specific = {"speed_mps", "waypoints", "go_s", "stop_s"};
      break;
    case MoverScript::Type::kPhysics:
      specific = {"centre",        "start_yaw_deg", "velocity", "spin_deg_s",
                  "drop_height_m", "mass_kg",       "friction", "restitution"};
      break;
  }
  result.insert(result.end(), specific.begin(), specific.end());
  // A physics box moves until it comes to rest: there is no end to its script.
  if (type == MoverScript::Type::kPhysics) std::erase(result, std::string("end_s"));
  return result;
}

Prop PropDefaults(Prop::Type type, double corridor_height_m) {
  Prop prop;
  prop.type = type;
  auto set = [&prop](double width, double height, double elevation, double depth,
                     const char* texture) {
    prop.width_m = width;
    prop.height_m = height;
    prop.elevation_m = elevation;
    prop.depth_m = depth;
    prop.texture.name = texture;
  };
  switch (type) {
    case Prop::Type::kDoor:
      set(0.9, 2.05, 1.025, 0.04, "wood");
      break;
    case Prop::Type::kPoster:
      set(0.6, 0.85, 1.5, 0.003, "poster");
      break;
    case Prop::Type::kNoticeBoard:
      set(1.2, 0.9, 1.4, 0.03, "noticeboard");
      break;
    case Prop::Type::kPillar:
      set(0.4, corridor_height_m, corridor_height_m / 2, 0.3, "concrete");
      break;
  }
  return prop;
}

bool StandsOnFloor(Prop::Type type) {
  return type == Prop::Type::kDoor || type == Prop::Type::kPillar;
}

}  // namespace sim
