// The scenario: everything the simulator needs to build the world, drive the robot and the
// movers, and model the stereo camera. Parsed from YAML by LoadScenario (scenario_yaml.h);
// docs/scenarios.md documents every key. Lengths in metres, angles in degrees in YAML and in
// radians here (suffix _rad), times in seconds.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "mmvo/geometry/pose.h"
#include "sim/texture/texture_spec.h"

namespace sim {

using mmvo::Pose3;
using mmvo::Vec2;
using mmvo::Vec3;

// A corridor: walls either side of a centre-line polyline (L and S shapes are straight segments
// joined at corners). The ends are closed by end walls unless they open into an open area.
struct Corridor {
  std::string where;  // "file:line:column" of its YAML node, for later errors
  std::string name;
  std::vector<Vec2> centre_line;  // >= 2 points in world x, y [m]
  double width_m = 2.0;           // wall to wall [m]
  double height_m = 2.7;          // floor to ceiling [m]
  TextureSpec wall{"plaster", 1};
  TextureSpec floor{"tiles", 2};
  TextureSpec ceiling{"ceiling_tiles", 3};
};

// A rectangular open area (hall, lobby) joined with the corridors it overlaps.
struct OpenArea {
  std::string name;
  Vec2 centre = Vec2::Zero();  // [m]
  Vec2 size = Vec2(6, 6);      // along its own x, y [m]
  double yaw_rad = 0;          // orientation of its x axis
  double height_m = 3.0;       // floor to ceiling [m]
  TextureSpec wall{"plaster", 4};
  TextureSpec floor{"carpet", 5};
  TextureSpec ceiling{"ceiling_tiles", 6};
};

// A prop on a corridor wall. Placed at arc length `at_m` along the corridor's centre line on its
// left or right wall, repeated every `every_m` (0 = once) up to `until_m` (< 0 = corridor end).
struct Prop {
  enum class Type { kDoor, kPoster, kNoticeBoard, kPillar };
  std::string where;  // "file:line:column" of its YAML node, for later errors
  Type type = Type::kPoster;
  std::string corridor;      // name of the corridor it hangs in
  int side = +1;             // +1 = left wall, -1 = right wall (facing along the centre line)
  double at_m = 0;           // arc length of the prop's centre along the centre line [m]
  double every_m = 0;        // repeat spacing [m], 0 = a single prop
  double until_m = -1;       // last arc length for repeats [m], < 0 = the corridor's length
  double width_m = 0.8;      // along the wall [m]
  double height_m = 0.6;     // vertical [m]
  double elevation_m = 1.2;  // height of the prop's centre above the floor [m]
  double depth_m = 0.02;     // how far it stands out of the wall [m]
  TextureSpec texture{"poster", 7};
};

struct Skirting {
  bool enabled = true;
  double height_m = 0.08;  // [m]
  double depth_m = 0.012;  // [m]
  TextureSpec texture{"flat", 8, 1.0, 1.0, 0.25};
};

// Ceiling light panels along every corridor and open area; they are the light sources.
struct Lighting {
  double spacing_m = 3.0;     // between panels along a corridor [m]
  double panel_size_m = 0.6;  // square panel edge [m]
  double intensity = 1.0;     // scale of every panel's emitted power
  double ambient = 0.25;      // uniform irradiance fraction (inter-reflection stand-in)
};

struct FloorPlan {
  std::vector<Corridor> corridors;
  std::vector<OpenArea> open_areas;
  std::vector<Prop> props;
  Skirting skirting;
  Lighting lighting;
};

// The stereo camera: intrinsics of the rectified pair and the sensor model.
struct CameraModel {
  int width = 672;                // [px] ZED VGA
  int height = 376;               // [px]
  double fx = 350.0;              // [px] (ZED VGA: about 87 deg horizontal field of view)
  double fy = 350.0;              // [px]
  double cx = 336.0;              // [px]
  double cy = 188.0;              // [px]
  double baseline_m = 0.12;       // [m] ZED
  double fps = 30.0;              // frame rate [1/s]
  int supersampling = 2;          // n x n stratified samples per pixel (1 = one ray per pixel)
  double exposure_s = 0.01;       // shutter time [s]: the motion-blur window (noise is set by
                                  // full_well_e and exposure_gain)
  bool motion_blur = false;       // sample ray times over the exposure
  double full_well_e = 6000.0;    // electrons at white (sets the shot noise) [e-]
  double read_noise_e = 8.0;      // read noise standard deviation [e-]
  double exposure_gain = 1.0;     // radiance to sensor scale (auto-exposure stand-in)
  double gamma = 2.2;             // output encoding gamma (8-bit = 255 * v^(1/gamma))
  double vignetting = 0.15;       // relative fall-off at the image corner (0 = none)
  bool noise = true;              // false = noise-free images (for tests)
  double mount_height_m = 0.45;   // left optical centre above the floor [m]
  double mount_forward_m = 0.10;  // ahead of the robot base origin [m]
  double mount_pitch_rad = 0.0;   // downward pitch [rad]
};

// The 2D lidar on the robot; defaults are a Hokuyo UTM-30LX, as on the paper's robot. Beams
// sweep counter-clockwise (ROS LaserScan) from angle_min, one every time_increment.
struct LidarModel {
  bool enabled = true;                // write lidar/ (and gt/lidar/) with the dataset
  int beams = 1081;                   // beams per scan
  double fov_rad = 4.71238898038469;  // angle_max - angle_min [rad] (270 deg)
  double range_min_m = 0.1;           // closer returns are reported as -inf (REP 117) [m]
  double range_max_m = 30.0;          // no return within this is +inf (REP 117) [m]
  double rate_hz = 40.0;              // scans per second [1/s]
  double sweep_s = 0.025;             // one turn of the mirror [s]
  double sigma_near_m = 0.01;         // range noise standard deviation up to split_m [m]
  double sigma_far_m = 0.03;          // and beyond it [m]
  double split_m = 10.0;              // [m]
  double mount_height_m = 0.30;       // scan plane above the floor [m]
  double mount_forward_m = 0.15;      // ahead of the robot base origin [m]
  bool noise = true;                  // false = exact ranges (for tests)
  // Angle between beams [rad]: the field of view over beams - 1 gaps, or over `beams` for a
  // full turn (the last beam would repeat the first).
  double AngleIncrement() const {
    return fov_rad >= 2 * M_PI - 1e-12 ? fov_rad / beams : fov_rad / double(beams - 1);
  }
  // Time between beams [s]: the mirror turns once per sweep_s (1/1440 of it at 0.25 deg).
  double TimeIncrement() const { return sweep_s * AngleIncrement() / (2 * M_PI); }
};

// Robot base: a differential drive that follows a path, or drives forward and back.
struct Robot {
  std::string where;  // "file:line:column" of its YAML node, for later errors
  enum class Mode { kFollowPath, kForwardBack };
  Mode mode = Mode::kFollowPath;
  std::vector<Vec2> path;    // waypoints [m]; the first is the start position
  double start_yaw_rad = 0;  // initial heading (default: towards the 2nd waypoint)
  bool start_yaw_given = false;
  double speed_mps = 0.5;                // cruise speed [m/s]
  double max_accel_mps2 = 0.5;           // [m/s^2]
  double max_turn_rate_rad_s = 0.6;      // [rad/s]
  double forward_back_distance_m = 4.5;  // kForwardBack: length of each leg [m]
  int forward_back_legs = 2;             // kForwardBack: number of legs (2 = there and back)
  double pause_s = 1.0;                  // kForwardBack: standstill between legs [s]
  double start_delay_s = 0.0;            // standstill before moving [s]
  Vec3 body_size = Vec3(0.5, 0.4, 0.5);  // the base's box (length, width, height), centred
                                         // on the base origin, on the floor [m]; for the
                                         // Bullet interpenetration check
};

// A scripted motion of a mover. All scripts are smooth pose(t) curves; before start_s the box
// rests at its start pose, after end_s at its last pose.
struct MoverScript {
  enum class Type { kPath, kLead, kSquare, kRotate, kBackForth, kStopGo, kPhysics };
  Type type = Type::kPath;
  double start_s = 0;           // [s]
  double end_s = 1e9;           // [s]
  double speed_mps = 0.5;       // path speed [m/s]
  std::vector<Vec2> waypoints;  // kPath, kStopGo, kBackForth (2 points): path [m]
  // kLead: travel along the robot's own path at a gap ahead of it (a person walking in front).
  double gap_min_m = 1.5;        // [m]
  double gap_max_m = 4.0;        // [m]
  double gap_period_s = 20.0;    // the gap oscillates between min and max with this period [s]
  Vec2 centre = Vec2::Zero();    // kSquare: track centre, kRotate: position [m]
  double side_m = 2.0;           // kSquare: edge length [m]
  double corner_radius_m = 0.3;  // kSquare: rounded corners [m]
  double yaw_rate_rad_s = 0.5;   // kRotate: spin rate [rad/s]
  double start_yaw_rad = 0;      // kRotate: initial yaw [rad]
  double go_s = 3.0;             // kStopGo: moving time per cycle [s]
  double stop_s = 2.0;           // kStopGo: standing time per cycle [s]
  // kPhysics: a rigid body under gravity and friction (Bullet), from `centre` (its footprint
  // centre), `start_yaw_deg` and `drop_height_m` above the floor; at start_s it is given
  // `velocity` and `spin_deg_s`. The robot and scripted boxes push it.
  Vec2 velocity = Vec2::Zero();  // kPhysics: initial horizontal velocity [m/s]
  double spin_rad_s = 0;         // kPhysics: initial spin about the vertical [rad/s]
  double drop_height_m = 0;      // kPhysics: its bottom's height above the floor at t = 0 [m]
  double mass_kg = 20;           // kPhysics [kg]
  double friction = 0.5;         // kPhysics: Coulomb coefficient against the floor and bodies
  double restitution = 0.1;      // kPhysics: bounce (0 = none, 1 = elastic)
};

struct Mover {
  std::string where;  // "file:line:column" of its YAML node, for later errors
  int id = 1;         // instance id in gt/ (1..65535), unique
  std::string name;
  Vec3 size = Vec3(0.6, 0.6, 1.0);  // box edges along its x, y, z [m]; rests on the floor
  TextureSpec texture{"crate", 11};
  MoverScript script;
};

// A bound on one figure `mmvo eval` writes (docs/metrics.md), for `mmvo check`.
struct MetricBound {
  std::string where;   // "file:line:column" of its YAML node, for later errors
  std::string metric;  // a key path of eval's JSON: "robot.rmse_position_m",
                       // "objects[*].rmse_rotation_deg" (every mover), "objects[2]...." (the
                       // mover of id 2), "segmentation.misclassification"
  double max = std::numeric_limits<double>::infinity();   // the figure is at most this
  double min = -std::numeric_limits<double>::infinity();  // and at least this
};

// What a run of the scenario must achieve: the run to make and the bounds its evaluation must
// meet (`mmvo check`, docs/scenarios.md#expectations).
struct Expectations {
  std::string where;           // "file:line:column" of its YAML node
  bool given = false;          // the file has an `expect:` block
  std::string mode = "multi";  // the run's mode: multi or classic
  int frames = 0;              // simulate, run and judge only the first N frames (0: all)
  std::string config;          // run options file, relative to the scenario's folder ("": none)
  std::vector<MetricBound> bounds;
};

struct Scenario {
  std::string name;
  std::string source_path;  // file it was loaded from (for messages)
  std::string description;
  double duration_s = 10.0;  // length of the sequence [s]
  uint64_t seed = 1;  // master seed of sensor noise, pixel jitter and sample times (textures have
                      // their own seeds)
  FloorPlan floor_plan;
  CameraModel camera;
  LidarModel lidar;
  Robot robot;
  std::vector<Mover> movers;
  Expectations expect;
};

}  // namespace sim
