#include "sim/testing/test_scenarios.h"

namespace sim::testing {

Scenario StraightCorridor(double length, double width, double height, double robot_x) {
  Scenario s;
  s.name = "test_corridor";
  s.duration_s = 1.0;
  Corridor c;
  c.name = "main";
  c.centre_line = {Vec2(0, 0), Vec2(length, 0)};
  c.width_m = width;
  c.height_m = height;
  c.wall = TextureSpec{"poster", 21};
  c.floor = TextureSpec{"tiles", 22};
  c.ceiling = TextureSpec{"ceiling_tiles", 23};
  s.floor_plan.corridors.push_back(c);
  s.floor_plan.skirting.enabled = false;
  s.camera.noise = false;
  s.camera.vignetting = 0;
  s.camera.mount_pitch_rad = 0;
  s.robot.mode = Robot::Mode::kFollowPath;
  // A path the robot never starts on: it waits for longer than the test lasts.
  s.robot.path = {Vec2(robot_x, 0), Vec2(robot_x + 1.0, 0)};
  s.robot.start_delay_s = 100.0;
  s.duration_s = 1.0;
  return s;
}

void AddStaticBox(Scenario& scenario, int id, const Vec2& xy, const Vec3& size, double yaw_rad) {
  Mover m;
  m.id = id;
  m.name = "box" + std::to_string(id);
  m.size = size;
  m.texture = TextureSpec{"crate", uint64_t(30 + id)};
  m.script.type = MoverScript::Type::kRotate;
  m.script.centre = xy;
  m.script.yaw_rate_rad_s = 0.0;
  m.script.start_yaw_rad = yaw_rad;
  m.script.start_s = 0;
  m.script.end_s = 1e9;
  scenario.movers.push_back(m);
}

}  // namespace sim::testing
