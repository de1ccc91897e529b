// ParseScenario and LoadScenario, with the field tables of the robot, the movers' scripts, the
// movers and the top level, and their checks between keys (the floor plan is in
// floor_plan_parse.cc, cameras, lidars and textures in scenario_fields.cc).
#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

#include "sim/scenario/scenario_fields.h"
#include "sim/scenario/scenario_schema.h"
#include "sim/scenario/scenario_yaml.h"

namespace sim {
namespace internal {
namespace {

using Type = MoverScript::Type;

bool ForwardBack(const Robot& robot) { return robot.mode == Robot::Mode::kForwardBack; }

std::function<bool(const MoverScript&)> ScriptTypes(std::vector<Type> types) {
  return [types](const MoverScript& s) {
    return std::find(types.begin(), types.end(), s.type) != types.end();
  };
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

Mover ReadMover(const Value& value, const std::vector<Mover>& previous) {
  const MapReader map(value, KeysOf(MoverFields()));
  Mover mover;
  mover.where = value.where();
  map.Integer("id", &mover.id, 1, 65535);
  for (const Mover& other : previous) {
    if (other.id == mover.id) {
      map.At("id").Fail("expected an id not used by another mover, got " +
                        std::to_string(mover.id) + " again (first at " + other.where + ")");
    }
  }
  ReadFields(map, MoverFields(), &mover);
  return mover;
}

}  // namespace

const FieldTable<Robot>& RobotFields() {
  using R = Robot;
  static const FieldTable<R> table = {
      EnumField<R>("mode", &R::mode, RobotModeNames(), "a robot mode", {})
          .ReadBy([](const MapReader& map, R& robot) {
            if (const std::optional<Value> mode = map.Find("mode")) {
              robot.mode = mode->Enum(RobotModeNames(), "a robot mode");
            }
            map.RestrictTo(KeysThatApply(RobotFields(), robot),
                           "does not apply to mode '" + NameOf(RobotModeNames(), robot.mode) +
                               "' (only to forward_back)");
          }),
      // forward_back needs only the start position; its heading may come from start_yaw_deg.
      PointsField<R>("path", &R::path, [](const R& r) { return ForwardBack(r) ? 1 : 2; },
                     {.unit = "m",
                      .meaning = "waypoints; the first is the start position",
                      .range = ">= 2 points (`forward_back`: >= 1), no zero-length segment"}),
      [] {
        Field<R> f =
            DegreesField<R>("start_yaw_deg", &R::start_yaw_rad, {},
                            {.unit = "deg",
                             .meaning = "initial heading; giving it sets `start_yaw_given`",
                             .default_text = "towards the 2nd waypoint"});
        f.parse = [](const Value& v, R& r) {
          r.start_yaw_rad = v.Degrees();
          r.start_yaw_given = true;
        };
        // Without it the heading comes from the path; writing it would fix the heading.
        f.write = [](YamlWriter& w, const R& r) {
          if (r.start_yaw_given) w.Degrees("start_yaw_deg", r.start_yaw_rad);
        };
        return f;
      }(),
      NumberField<R>("speed_mps", &R::speed_mps, Range::Positive(),
                     {.unit = "m/s", .meaning = "cruise speed"}),
      NumberField<R>("max_accel_mps2", &R::max_accel_mps2, Range::Positive(), {.unit = "m/s^2"}),
      DegreesField<R>("max_turn_rate_deg_s", &R::max_turn_rate_rad_s, Range::Positive(),
                      {.unit = "deg/s"}),
      NumberField<R>("start_delay_s", &R::start_delay_s, Range::NonNegative(),
                     {.unit = "s", .meaning = "standstill before moving"}),
      SizeField<R>("body_size", &R::body_size, Range::Positive(),
                   {.unit = "m",
                    .meaning = "the base's box (length, width, height) around the base origin, "
                               "on the floor: the body of the Bullet interpenetration check"}),
      NumberField<R>("forward_back_distance_m", &R::forward_back_distance_m, Range::Positive(),
                     {.unit = "m", .meaning = "`forward_back` only: length of each leg"})
          .When(ForwardBack),
      IntegerField<R>("forward_back_legs", &R::forward_back_legs, 1, 1000,
                      {.meaning = "`forward_back` only: number of legs (2 = there and back)"})
          .When(ForwardBack),
      NumberField<R>("pause_s", &R::pause_s, Range::NonNegative(),
                     {.unit = "s", .meaning = "`forward_back` only: standstill between legs"})
          .When(ForwardBack),
  };
  return table;
}

const FieldTable<MoverScript>& ScriptFields() {
  using S = MoverScript;
  const auto along_path = ScriptTypes({Type::kPath, Type::kBackForth, Type::kStopGo});
  const auto at_centre = ScriptTypes({Type::kSquare, Type::kRotate, Type::kPhysics});
  const auto physics = ScriptTypes({Type::kPhysics});
  static const FieldTable<S> table = {
      EnumField<S>("type", &S::type, ScriptTypeNames(), "a script type", {.range = "a type above"})
          .Required()
          .ReadBy([](const MapReader& map, S& script) {
            script.type = map.Get("type").Enum(ScriptTypeNames(), "a script type");
            map.RestrictTo(
                KeysThatApply(ScriptFields(), script),
                "does not apply to script type '" + NameOf(ScriptTypeNames(), script.type) + "'");
          }),
      NumberField<S>("start_s", &S::start_s, Range::NonNegative(),
                     {.unit = "s", .meaning = "start of the motion"}),
      // A physics box moves until it comes to rest: there is no end to its script.
      NumberField<S>("end_s", &S::end_s, {},
                     {.unit = "s", .meaning = "end of the motion", .also = "> `start_s`"})
          .When([](const S& s) { return s.type != Type::kPhysics; }),
      NumberField<S>("speed_mps", &S::speed_mps, Range::Positive(),
                     {.unit = "m/s", .meaning = "path speed"})
          .When(ScriptTypes({Type::kPath, Type::kBackForth, Type::kSquare, Type::kStopGo})),
      [&along_path] {
        Field<S> f = PointsField<S>("waypoints", &S::waypoints, [](const S&) { return 2; },
                                    {.unit = "m",
                                     .meaning = "path",
                                     .default_text = "- (where it applies)",
                                     .range = "see the types, no zero-length segment"});
        f.parse = [](const Value& v, S& s) {
          s.waypoints = v.Polyline(2);
          if (s.type == Type::kBackForth && s.waypoints.size() != 2) {
            v.Fail("expected exactly 2 points (the two ends), got " +
                   std::to_string(s.waypoints.size()));
          }
        };
        return f.When(along_path);
      }(),
      NumberField<S>(
          "gap_min_m", &S::gap_min_m, Range::Positive(),
          {.unit = "m", .meaning = "smallest gap ahead of the robot", .also = "<= `gap_max_m`"})
          .When(ScriptTypes({Type::kLead})),
      NumberField<S>("gap_max_m", &S::gap_max_m, Range::Positive(),
                     {.unit = "m", .meaning = "largest gap"})
          .When(ScriptTypes({Type::kLead})),
      NumberField<S>("gap_period_s", &S::gap_period_s, Range::Positive(),
                     {.unit = "s", .meaning = "period of the gap's oscillation"})
          .When(ScriptTypes({Type::kLead})),
      PointField<S>(
          "centre", &S::centre, {},
          {.unit = "m", .meaning = "`square`: track centre, `rotate` and `physics`: position"})
          .When(at_centre),
      NumberField<S>("side_m", &S::side_m, Range::Positive(),
                     {.unit = "m", .meaning = "`square`: edge length"})
          .When(ScriptTypes({Type::kSquare})),
      NumberField<S>(
          "corner_radius_m", &S::corner_radius_m, Range::NonNegative(),
          {.unit = "m", .meaning = "`square`: rounded corners", .range = "[0, `side_m` / 2]"})
          .When(ScriptTypes({Type::kSquare})),
      DegreesField<S>("yaw_rate_deg_s", &S::yaw_rate_rad_s, {},
                      {.unit = "deg/s", .meaning = "`rotate`: spin rate"})
          .When(ScriptTypes({Type::kRotate})),
      DegreesField<S>("start_yaw_deg", &S::start_yaw_rad, {},
                      {.unit = "deg", .meaning = "`rotate`, `physics`: initial yaw"})
          .When(ScriptTypes({Type::kRotate, Type::kPhysics})),
      NumberField<S>("go_s", &S::go_s, Range::Positive(),
                     {.unit = "s", .meaning = "`stop_and_go`: moving time per cycle"})
          .When(ScriptTypes({Type::kStopGo})),
      NumberField<S>("stop_s", &S::stop_s, Range::NonNegative(),
                     {.unit = "s", .meaning = "`stop_and_go`: standing time per cycle"})
          .When(ScriptTypes({Type::kStopGo})),
      PointField<S>("velocity", &S::velocity, {},
                    {.unit = "m/s", .meaning = "`physics`: horizontal velocity given at `start_s`"})
          .When(physics),
      DegreesField<S>(
          "spin_deg_s", &S::spin_rad_s, {},
          {.unit = "deg/s", .meaning = "`physics`: spin about the vertical given at `start_s`"})
          .When(physics),
      NumberField<S>(
          "drop_height_m", &S::drop_height_m, Range::NonNegative(),
          {.unit = "m", .meaning = "`physics`: height of its bottom above the floor at t = 0"})
          .When(physics),
      NumberField<S>("mass_kg", &S::mass_kg, Range::Positive(),
                     {.unit = "kg", .meaning = "`physics`"})
          .When(physics),
      NumberField<S>("friction", &S::friction, Range::NonNegative(),
                     {.meaning = "`physics`: Coulomb coefficient (Bullet multiplies the two "
                                 "bodies'; the floor and walls have 1, the robot and scripted "
                                 "boxes 0.3)"})
          .When(physics),
      NumberField<S>("restitution", &S::restitution, Range::Closed(0, 1),
                     {.meaning = "`physics`: bounce (multiplied by the other body's: 1 for the "
                                 "floor, walls, robot and scripted boxes)"})
          .When(physics),
  };
  return table;
}

MoverScript ReadScript(const Value& value) {
  return ReadMap(value, ScriptFields(), MoverScript{}, CheckScript);
}

Robot ReadRobot(const Value& value) {
  Robot robot;
  robot.where = value.where();
  return ReadMap(value, RobotFields(), robot);
}

const FieldTable<Mover>& MoverFields() {
  using M = Mover;
  static const FieldTable<M> table = {
      IntegerField<M>("id", &M::id, 1, 65535, {.meaning = "instance id", .also = "unique"})
          .ReadElsewhere(),
      StringField<M>("name", &M::name, {}),
      SizeField<M>("size", &M::size, Range::Positive(),
                   {.unit = "m", .meaning = "box edges along its x, y, z"}),
      TextureField<M>("texture", &M::texture, {}),
      MapSection<M, MoverScript>("script", &M::script, true, ReadScript, ScriptFields(),
                                 {.meaning = "the motion, below"}),
  };
  return table;
}

// A bound's max or min: read when given, written when finite.
Field<MetricBound> BoundLimit(const std::string& key, double MetricBound::*m, std::string meaning) {
  Field<MetricBound> f{key, "number"};
  f.read = [key, m](const MapReader& map, MetricBound& b) { map.Number(key, &(b.*m)); };
  f.write = [key, m](YamlWriter& w, const MetricBound& b) {
    if (std::isfinite(b.*m)) w.Number(key, b.*m);
  };
  f.doc = {.meaning = std::move(meaning), .default_text = "none"};
  return f;
}

const FieldTable<MetricBound>& BoundFields() {
  using B = MetricBound;
  static const FieldTable<B> table = {
      StringField<B>("metric", &B::metric,
                     {.meaning = "a key path of `mmvo eval --json`: `robot.rmse_position_m`, "
                                 "`objects[*].coverage_after_detection` (every mover), "
                                 "`objects[2].rmse_rotation_deg` (the mover of id 2), "
                                 "`segmentation.misclassification`",
                      .range = "non-empty"})
          .Required(),
      BoundLimit("max", &B::max, "the figure must be at most this"),
      BoundLimit("min", &B::min, "the figure must be at least this"),
  };
  return table;
}

void CheckBound(const MapReader& map, const MetricBound& b) {
  if (b.metric.empty()) map.Get("metric").Expected("a metric's key path");
  if (!map.Has("max") && !map.Has("min")) map.self().Fail("a bound needs max, min or both");
  if (b.min > b.max) map.At("min").Fail("min must not exceed max");
}

MetricBound ReadBound(const Value& value) {
  MetricBound b;
  b.where = value.where();
  return ReadMap(value, BoundFields(), b, CheckBound);
}

const FieldTable<Expectations>& ExpectFields() {
  using E = Expectations;
  static const FieldTable<E> table = {
      StringField<E>("mode", &E::mode, {.meaning = "the run's mode", .range = "multi, classic"})
          .ReadBy([](const MapReader& map, E& e) {
            if (const std::optional<Value> v = map.Find("mode")) {
              e.mode = v->String();
              if (e.mode != "multi" && e.mode != "classic") v->Expected("multi or classic");
            }
          }),
      IntegerField<E>("frames", &E::frames, 0, 10000000,
                      {.meaning = "simulate, run and judge the first N frames (0: all)"}),
      StringField<E>("config", &E::config,
                     {.meaning = "run options file (`mmvo run --config`), relative to the "
                                 "scenario's folder; \"\": the defaults"}),
      ListSection<E, MetricBound>(
          "bounds", &E::bounds, [](const Value& item, const E&) { return ReadBound(item); },
          BoundFields(),
          {.meaning = "bounds on the evaluation's figures, below", .range = "at least one"}),
  };
  return table;
}

Expectations ReadExpect(const Value& value) {
  Expectations e;
  e.where = value.where();
  e.given = true;
  return ReadMap(value, ExpectFields(), e, [](const MapReader& map, const Expectations& read) {
    if (read.bounds.empty()) map.At("bounds").Fail("expected at least one bound");
  });
}

const FieldTable<Scenario>& ScenarioFields() {
  using S = Scenario;
  static const FieldTable<S> table = {
      StringField<S>("name", &S::name, {.meaning = "scenario name", .range = "non-empty"})
          .Required()
          .ReadBy([](const MapReader& map, S& s) {
            const Value name = map.Get("name");
            s.name = name.String();
            if (s.name.empty()) name.Expected("a non-empty name");
          }),
      StringField<S>("description", &S::description, {.meaning = "free text"}),
      NumberField<S>("duration_s", &S::duration_s, Range::Positive(),
                     {.unit = "s", .meaning = "length of the sequence"})
          .Required(),
      UnsignedField<S>("seed", &S::seed,
                       {.meaning = "master seed (noise, textures not seeded explicitly)"}),
      MapSection<S, FloorPlan>("floor_plan", &S::floor_plan, true, ReadFloorPlan, FloorPlanFields(),
                               {.meaning = "[floor plan](#floor-plan)"}),
      MapSection<S, CameraModel>("camera", &S::camera, false, ReadCamera, CameraFields(),
                                 {.meaning = "[camera](#camera)", .default_text = "all defaults"}),
      MapSection<S, LidarModel>("lidar", &S::lidar, false, ReadLidar, LidarFields(),
                                {.meaning = "[lidar](#lidar)", .default_text = "all defaults"}),
      MapSection<S, Robot>("robot", &S::robot, true, ReadRobot, RobotFields(),
                           {.meaning = "[robot](#robot)"}),
      ListSection<S, Mover>("movers", &S::movers,
                            [](const Value& item, const S& s) { return ReadMover(item, s.movers); },
                            MoverFields(), {.meaning = "[movers](#movers)"}),
      NestedField<S>(
          "expect", "map",
          [](const MapReader& map, S& s) {
            if (const std::optional<Value> v = map.Find("expect")) s.expect = ReadExpect(*v);
          },
          [](YamlWriter& w, const S& s) {
            if (s.expect.given) WriteMap(w, "expect", ExpectFields(), s.expect);
          },
          {.meaning = "[expectations](#expectations) for `mmvo check`", .default_text = "none"}),
  };
  return table;
}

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
    Scenario scenario;
    scenario.source_path = source_name;
    return internal::ReadMap(internal::Value(root, "", root.Mark(), &source_name),
                             internal::ScenarioFields(), scenario);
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
