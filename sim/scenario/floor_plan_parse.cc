// Reading of the floor_plan section: corridors, open areas, props, skirting and lighting.
#include <algorithm>
#include <optional>

#include "sim/scenario/scenario_parse.h"
#include "sim/scenario/scenario_schema.h"
#include "sim/texture/texture.h"

namespace sim::internal {
namespace {

std::string OneOf(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

// A name that is not empty, for things other entries refer to.
std::string ReadName(const Value& value) {
  const std::string name = value.String();
  if (name.empty()) value.Expected("a non-empty name");
  return name;
}

double PolylineLength(const std::vector<Vec2>& points) {
  double length = 0;
  for (size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).norm();
  return length;
}

Corridor ReadCorridor(const Value& value, const std::vector<Corridor>& previous) {
  MapReader map(value, keys::kCorridor);
  Corridor corridor;
  corridor.where = value.where();
  const Value name = map.Get("name");
  corridor.name = ReadName(name);
  for (const Corridor& other : previous) {
    if (other.name == corridor.name) {
      name.Fail("expected a name not used by another corridor, got '" + corridor.name +
                "' again (first at " + other.where + ")");
    }
  }
  corridor.centre_line = map.Get("centre_line").Polyline(2);
  map.Number("width_m", &corridor.width_m, Range::Positive());
  map.Number("height_m", &corridor.height_m, Range::Positive());
  ReadTextureKey(map, "wall", &corridor.wall);
  ReadTextureKey(map, "floor", &corridor.floor);
  ReadTextureKey(map, "ceiling", &corridor.ceiling);
  return corridor;
}

OpenArea ReadOpenArea(const Value& value) {
  MapReader map(value, keys::kOpenArea);
  OpenArea area;
  map.String("name", &area.name);
  map.Point2("centre", &area.centre);
  if (const std::optional<Value> size = map.Find("size"))
    area.size = size->Point2(Range::Positive());
  map.Degrees("yaw_deg", &area.yaw_rad);
  map.Number("height_m", &area.height_m, Range::Positive());
  ReadTextureKey(map, "wall", &area.wall);
  ReadTextureKey(map, "floor", &area.floor);
  ReadTextureKey(map, "ceiling", &area.ceiling);
  return area;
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
  MapReader map(value, keys::kProp);
  const Prop::Type type = map.Get("type").Enum(PropTypeNames(), "a prop type");
  const Value corridor_value = map.Get("corridor");
  const Corridor& corridor = FindCorridor(corridor_value, corridors);
  // Type defaults first, then whatever the file says.
  Prop prop = PropDefaults(type, corridor.height_m);
  prop.where = value.where();
  prop.corridor = corridor.name;
  if (const std::optional<Value> side = map.Find("side")) {
    prop.side = side->Enum(NameTable<int>{{"left", +1}, {"right", -1}}, "a wall side");
  }
  map.Number("at_m", &prop.at_m, Range::NonNegative());
  map.Number("every_m", &prop.every_m, Range::NonNegative());
  map.Number("until_m", &prop.until_m);
  map.Number("width_m", &prop.width_m, Range::Positive());
  map.Number("height_m", &prop.height_m, Range::Positive());
  if (!map.Number("elevation_m", &prop.elevation_m, Range::NonNegative()) && StandsOnFloor(type)) {
    prop.elevation_m = prop.height_m / 2;
  }
  map.Number("depth_m", &prop.depth_m, Range::Positive());
  ReadTextureKey(map, "texture", &prop.texture);
  CheckPropFits(map, prop, corridor);
  return prop;
}

Skirting ReadSkirting(const Value& value) {
  MapReader map(value, keys::kSkirting);
  Skirting skirting;
  map.Bool("enabled", &skirting.enabled);
  map.Number("height_m", &skirting.height_m, Range::Positive());
  map.Number("depth_m", &skirting.depth_m, Range::Positive());
  ReadTextureKey(map, "texture", &skirting.texture);
  return skirting;
}

Lighting ReadLighting(const Value& value) {
  MapReader map(value, keys::kLighting);
  Lighting lighting;
  map.Number("spacing_m", &lighting.spacing_m, Range::Positive());
  map.Number("panel_size_m", &lighting.panel_size_m, Range::Positive());
  map.Number("intensity", &lighting.intensity, Range::NonNegative());
  map.Number("ambient", &lighting.ambient, Range::Closed(0, 1));
  if (lighting.panel_size_m > lighting.spacing_m) {
    map.At("panel_size_m")
        .Fail("expected panel_size_m <= spacing_m (" + FormatNumber(lighting.spacing_m) +
              " m), got " + FormatNumber(lighting.panel_size_m));
  }
  return lighting;
}

std::string ReadTextureName(const Value& value) {
  const std::string name = value.String();
  if (IsTextureName(name)) return name;
  const std::string hint = ClosestMatch(name, TextureNames());
  value.Fail("expected a texture name (one of " + OneOf(TextureNames()) + "), got " +
             value.Describe() + (hint.empty() ? "" : "; did you mean '" + hint + "'?"));
}

}  // namespace

TextureSpec ReadTexture(const Value& value, TextureSpec spec) {
  if (value.node().IsScalar()) {
    spec.name = ReadTextureName(value);
    return spec;
  }
  if (!value.node().IsMap()) value.Expected("a texture name or a map {name, seed, ...}");
  MapReader map(value, keys::kTexture);
  if (const std::optional<Value> name = map.Find("name")) spec.name = ReadTextureName(*name);
  map.Unsigned("seed", &spec.seed);
  map.Number("scale", &spec.scale, Range::Positive());
  map.Number("contrast", &spec.contrast, Range::NonNegative());
  map.Number("albedo", &spec.albedo, Range::Closed(0, 1));
  return spec;
}

void ReadTextureKey(const MapReader& map, const std::string& key, TextureSpec* spec) {
  if (const std::optional<Value> value = map.Find(key)) *spec = ReadTexture(*value, *spec);
}

FloorPlan ReadFloorPlan(const Value& value) {
  MapReader map(value, keys::kFloorPlan);
  FloorPlan plan;
  if (const std::optional<Value> list = map.Find("corridors")) {
    for (const Value& item : list->Items())
      plan.corridors.push_back(ReadCorridor(item, plan.corridors));
  }
  if (const std::optional<Value> list = map.Find("open_areas")) {
    for (const Value& item : list->Items()) plan.open_areas.push_back(ReadOpenArea(item));
  }
  if (plan.corridors.empty() && plan.open_areas.empty()) {
    value.Fail("expected at least one corridor or open area (keys 'corridors', 'open_areas')");
  }
  // Props after corridors: they refer to corridors by name, whatever the key order.
  if (const std::optional<Value> list = map.Find("props")) {
    for (const Value& item : list->Items()) plan.props.push_back(ReadProp(item, plan.corridors));
  }
  if (const std::optional<Value> skirting = map.Find("skirting")) {
    plan.skirting = ReadSkirting(*skirting);
  }
  if (const std::optional<Value> lighting = map.Find("lighting")) {
    plan.lighting = ReadLighting(*lighting);
  }
  return plan;
}

}  // namespace sim::internal
