#include "sim/scenario/scenario_schema.h"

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
