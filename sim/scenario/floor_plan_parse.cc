// The floor_plan section: the field tables of corridors, open areas, props and the floor plan,
// and the checks that need more than one key (unique corridor names, props that refer to a
// corridor and fit in it, at least one corridor or open area).
#include <algorithm>
#include <optional>

#include "sim/scenario/scenario_fields.h"
#include "sim/scenario/scenario_schema.h"

namespace sim::internal {
namespace {

double PolylineLength(const std::vector<Vec2>& points) {
  double length = 0;
  for (size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).norm();
  return length;
}

const NameTable<int>& SideNames() {
  static const NameTable<int> table = {{"left", +1}, {"right", -1}};
  return table;
}

Corridor ReadCorridor(const Value& value, const std::vector<Corridor>& previous) {
  const MapReader map(value, KeysOf(CorridorFields()));
  Corridor corridor;
  corridor.where = value.where();
  const Value name = map.Get("name");
  corridor.name = name.String();
  if (corridor.name.empty()) name.Expected("a non-empty name");
  for (const Corridor& other : previous) {
    if (other.name == corridor.name) {
      name.Fail("expected a name not used by another corridor, got '" + corridor.name +
                "' again (first at " + other.where + ")");
    }
  }
  ReadFields(map, CorridorFields(), &corridor);
  return corridor;
}

const Corridor& FindCorridor(const Value& value, const std::vector<Corridor>& corridors) {
  const std::string name = value.String();
  std::vector<std::string> names;
  for (const Corridor& corridor : corridors) {
    if (corridor.name == name) return corridor;
    names.push_back(corridor.name);
  }
  const std::string hint = ClosestMatch(name, names);
  value.Fail("expected the name of a corridor (" +
             (names.empty() ? std::string("there are none") : "one of " + OneOf(names)) +
             "), got " + value.Describe() + (hint.empty() ? "" : "; did you mean '" + hint + "'?"));
}

// Range checks that involve the prop's corridor.
void CheckPropFits(const MapReader& map, const Prop& prop, const Corridor& corridor) {
  const double length = PolylineLength(corridor.centre_line);
  if (prop.at_m > length) {
    map.At("at_m").Fail("expected at_m within the corridor's length (" + FormatNumber(length) +
                        " m), got " + FormatNumber(prop.at_m));
  }
  if (prop.until_m >= 0 && (prop.until_m < prop.at_m || prop.until_m > length)) {
    map.At("until_m").Fail("expected until_m < 0 (the corridor's end) or in [at_m, length] = [" +
                           FormatNumber(prop.at_m) + ", " + FormatNumber(length) + "], got " +
                           FormatNumber(prop.until_m));
  }
  const double bottom = prop.elevation_m - prop.height_m / 2;
  const double top = prop.elevation_m + prop.height_m / 2;
  constexpr double kTolerance = 1e-9;
  if (bottom < -kTolerance || top > corridor.height_m + kTolerance) {
    map.At(map.Has("elevation_m") ? "elevation_m" : "height_m")
        .Fail("expected the prop between floor and ceiling (0 to " +
              FormatNumber(corridor.height_m) + " m), got elevation_m +- height_m / 2 = " +
              FormatNumber(bottom) + " to " + FormatNumber(top));
  }
  if (prop.depth_m >= corridor.width_m / 2) {
    map.At("depth_m").Fail("expected depth_m below half the corridor's width (" +
                           FormatNumber(corridor.width_m / 2) + " m), got " +
                           FormatNumber(prop.depth_m));
  }
}

Prop ReadProp(const Value& value, const std::vector<Corridor>& corridors) {
  const MapReader map(value, KeysOf(PropFields()));
  const Prop::Type type = map.Get("type").Enum(PropTypeNames(), "a prop type");
  const Corridor& corridor = FindCorridor(map.Get("corridor"), corridors);
  // Type defaults first, then whatever the file says.
  Prop prop = PropDefaults(type, corridor.height_m);
  prop.where = value.where();
  prop.corridor = corridor.name;
  ReadFields(map, PropFields(), &prop);
  if (!map.Has("elevation_m") && StandsOnFloor(type)) prop.elevation_m = prop.height_m / 2;
  CheckPropFits(map, prop, corridor);
  return prop;
}

// Before the props: they need a corridor to hang in, and an empty plan is the first mistake.
void CheckSomeFloor(const MapReader& map, const FloorPlan& plan) {
  if (plan.corridors.empty() && plan.open_areas.empty()) {
    map.self().Fail("expected at least one corridor or open area (keys 'corridors', 'open_areas')");
  }
}

}  // namespace

const FieldTable<Corridor>& CorridorFields() {
  using C = Corridor;
  static const FieldTable<C> table = {
      StringField<C>("name", &C::name,
                     {.meaning = "props refer to it", .range = "non-empty, unique among corridors"})
          .Required()
          .ReadElsewhere(),
      PointsField<C>("centre_line", &C::centre_line, [](const C&) { return 2; },
                     {.unit = "m", .meaning = "centre line"}),
      NumberField<C>("width_m", &C::width_m, Range::Positive(),
                     {.unit = "m", .meaning = "wall to wall"}),
      NumberField<C>("height_m", &C::height_m, Range::Positive(),
                     {.unit = "m", .meaning = "floor to ceiling"}),
      TextureField<C>("wall", &C::wall, {.meaning = "both walls and end walls"}),
      TextureField<C>("floor", &C::floor, {}),
      TextureField<C>("ceiling", &C::ceiling, {}),
  };
  return table;
}

const FieldTable<OpenArea>& OpenAreaFields() {
  using A = OpenArea;
  static const FieldTable<A> table = {
      StringField<A>("name", &A::name, {.meaning = "for messages"}),
      PointField<A>("centre", &A::centre, {}, {.unit = "m", .meaning = "centre of the rectangle"}),
      PointField<A>("size", &A::size, Range::Positive(),
                    {.unit = "m", .meaning = "edges along its own x, y"}),
      DegreesField<A>("yaw_deg", &A::yaw_rad, {},
                      {.unit = "deg", .meaning = "orientation of its x axis"}),
      NumberField<A>("height_m", &A::height_m, Range::Positive(),
                     {.unit = "m", .meaning = "floor to ceiling"}),
      TextureField<A>("wall", &A::wall, {}),
      TextureField<A>("floor", &A::floor, {}),
      TextureField<A>("ceiling", &A::ceiling, {}),
  };
  return table;
}

const FieldTable<Prop>& PropFields() {
  using P = Prop;
  const FieldDoc by_type = {.unit = "m", .default_text = "by type"};
  auto with = [](FieldDoc doc, std::string meaning, std::string also = "") {
    doc.meaning = std::move(meaning);
    doc.also = std::move(also);
    return doc;
  };
  static const FieldTable<P> table = {
      EnumField<P>("type", &P::type, PropTypeNames(), "a prop type", {}).Required().ReadElsewhere(),
      StringField<P>("corridor", &P::corridor,
                     {.meaning = "the corridor it is in", .range = "a corridor's name"})
          .Required()
          .ReadElsewhere(),
      EnumField<P>("side", &P::side, SideNames(), "a wall side",
                   {.meaning = "wall, facing along the centre line"}),
      NumberField<P>("at_m", &P::at_m, Range::NonNegative(),
                     {.unit = "m",
                      .meaning = "arc length of the (first) prop's centre",
                      .range = "[0, corridor length]"}),
      NumberField<P>("every_m", &P::every_m, Range::NonNegative(),
                     {.unit = "m", .meaning = "repeat spacing, 0 = a single prop"}),
      NumberField<P>("until_m", &P::until_m, {},
                     {.unit = "m",
                      .meaning = "last arc length for repeats, < 0 = corridor end",
                      .range = "< 0, or [`at_m`, corridor length]"}),
      NumberField<P>("width_m", &P::width_m, Range::Positive(), with(by_type, "along the wall")),
      NumberField<P>("height_m", &P::height_m, Range::Positive(), with(by_type, "vertical")),
      NumberField<P>("elevation_m", &P::elevation_m, Range::NonNegative(),
                     with(by_type, "height of the prop's centre above the floor",
                          "prop between floor and ceiling")),
      NumberField<P>("depth_m", &P::depth_m, Range::Positive(),
                     with(by_type, "how far it stands out of the wall", "< corridor width / 2")),
      TextureField<P>("texture", &P::texture, {.default_text = "by type, seed 7"}),
  };
  return table;
}

const FieldTable<FloorPlan>& FloorPlanFields() {
  using F = FloorPlan;
  static const FieldTable<F> table = [] {
    Field<F> open_areas = ListSection<F, OpenArea>(
        "open_areas", &F::open_areas,
        [](const Value& item, const F&) { return ReadMap(item, OpenAreaFields()); },
        OpenAreaFields(), {.meaning = "rectangular halls joined with the corridors they overlap"});
    open_areas.read = [read = open_areas.read](const MapReader& map, F& plan) {
      read(map, plan);
      CheckSomeFloor(map, plan);
    };
    return FieldTable<F>{
        ListSection<F, Corridor>(
            "corridors", &F::corridors,
            [](const Value& item, const F& plan) { return ReadCorridor(item, plan.corridors); },
            CorridorFields(),
            {.meaning = "corridors", .range = "at least one corridor or open area in all"}),
        open_areas,
        // After the corridors in the table: whatever the order of the file's keys, a prop can
        // refer to every corridor.
        ListSection<F, Prop>(
            "props", &F::props,
            [](const Value& item, const F& plan) { return ReadProp(item, plan.corridors); },
            PropFields(), {.meaning = "[props](#props) on corridor walls"}),
        MapSection<F, Skirting>(
            "skirting", &F::skirting, false, ReadSkirting, SkirtingFields(),
            {.meaning = "skirting boards along every wall", .default_text = "see below"}),
        MapSection<F, Lighting>(
            "lighting", &F::lighting, false, ReadLighting, LightingFields(),
            {.meaning = "ceiling light panels (the light sources)", .default_text = "see below"}),
    };
  }();
  return table;
}

FloorPlan ReadFloorPlan(const Value& value) { return ReadMap(value, FloorPlanFields()); }

}  // namespace sim::internal
