// One field table per scenario struct: each YAML key with how it is read (type and range
// checked by yaml_fields.h), how it is written back, when it applies and how docs/scenarios.md
// describes it. The reader, the writer, the known keys of every map and the key tables of the
// docs all come from these lists, so a key is spelled once. Internal to sim/scenario.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "sim/scenario/scenario.h"
#include "sim/scenario/scenario_schema.h"
#include "sim/scenario/yaml_fields.h"
#include "sim/scenario/yaml_writer.h"

namespace sim::internal {

// How docs/scenarios.md describes a key, beyond what its type and range say.
struct FieldDoc {
  std::string unit;          // "m", "deg/s", ... ("" for none)
  std::string meaning;       // one line
  std::string default_text;  // replaces the default shown from the struct's default ("" keeps)
  std::string range;         // replaces the range shown from the checks ("" keeps)
  std::string also;          // appended to the range shown: checks between keys
};

template <class S>
struct Field {
  std::string key;
  std::string type;  // as docs/scenarios.md names it: number, integer, bool, string, point, ...
  bool required = false;
  // Value-level reading of a key that is present (or required): checks and stores it.
  std::function<void(const Value&, S&)> parse;
  // Map-level reading, for keys that need more than their value (context, key restrictions);
  // replaces `parse`. A field with neither is read by the struct's own reader.
  std::function<void(const MapReader&, S&)> read;
  std::function<void(YamlWriter&, const S&)> write;
  std::function<bool(const S&)> applies;  // empty: always; else for the reader and the writer
  std::string range_text;                 // docs: the range the reader checks
  std::function<std::string(const S&)> default_of;  // docs: the default, from S's defaults
  FieldDoc doc;

  bool AppliesTo(const S& s) const { return !applies || applies(s); }
  Field Required() const {
    Field f = *this;
    f.required = true;
    return f;
  }
  Field When(std::function<bool(const S&)> condition) const {
    Field f = *this;
    f.applies = std::move(condition);
    return f;
  }
  // Read by the struct's own reader (context-dependent checks), written and documented here.
  Field ReadElsewhere() const {
    Field f = *this;
    f.parse = nullptr;
    f.read = nullptr;
    return f;
  }
  Field ReadBy(std::function<void(const MapReader&, S&)> reader) const {
    Field f = *this;
    f.read = std::move(reader);
    return f;
  }
};

template <class S>
using FieldTable = std::vector<Field<S>>;

// The keys of a table, in its order (the order the writer emits).
template <class S>
std::vector<std::string> KeysOf(const FieldTable<S>& table) {
  std::vector<std::string> keys;
  for (const Field<S>& f : table) keys.push_back(f.key);
  return keys;
}

// The keys that apply to `s` (e.g. the script keys of its type).
template <class S>
std::vector<std::string> KeysThatApply(const FieldTable<S>& table, const S& s) {
  std::vector<std::string> keys;
  for (const Field<S>& f : table) {
    if (f.AppliesTo(s)) keys.push_back(f.key);
  }
  return keys;
}

// Reads every field of the table that applies, in table order, into *s: required keys must be
// present, others keep their value when absent.
template <class S>
void ReadFields(const MapReader& map, const FieldTable<S>& table, S* s) {
  for (const Field<S>& f : table) {
    if (!f.AppliesTo(*s)) continue;
    if (f.read) {
      f.read(map, *s);
    } else if (f.parse && f.required) {
      f.parse(map.Get(f.key), *s);
    } else if (f.parse) {
      if (const std::optional<Value> value = map.Find(f.key)) f.parse(*value, *s);
    }
  }
}

template <class S>
void WriteFields(YamlWriter& w, const FieldTable<S>& table, const S& s) {
  for (const Field<S>& f : table) {
    if (f.AppliesTo(s) && f.write) f.write(w, s);
  }
}

// Reads a YAML map with a table onto `s`: unknown and duplicate keys are refused, every field
// that applies is read, then `check` runs (checks between keys; either key may be the one left
// at its default, so they come after all keys are read).
template <class S>
S ReadMap(const Value& value, const FieldTable<S>& table, S s = {},
          const std::function<void(const MapReader&, const std::type_identity_t<S>&)>& check = {}) {
  const MapReader map(value, KeysOf(table));
  ReadFields(map, table, &s);
  if (check) check(map, s);
  return s;
}

template <class S>
void WriteMap(YamlWriter& w, const std::string& key, const FieldTable<S>& table, const S& s) {
  w.BeginMap(key);
  WriteFields(w, table, s);
  w.EndMap();
}

// The range as the docs show it: "> 0", "[0, 1)", "" for none.
std::string DocRange(const Range& range);
// The default as the docs show it: numbers in shortest form, angles in degrees (with the
// radians when the degrees are not round).
std::string DocDegrees(double rad, const std::string& unit);
std::string DocTexture(const TextureSpec& spec);

// Textures: a name ("plaster") or a map of TextureFields(); fields not given keep `spec`'s.
TextureSpec ReadTexture(const Value& value, TextureSpec spec);
void WriteTexture(YamlWriter& w, const std::string& key, const TextureSpec& spec);

// Field factories: the key, its member, its checks and its docs.

// The common form: a member of type T, parsed from a value, written under the key, its default
// shown by `show` in the docs.
template <class S, class T>
Field<S> MemberField(std::string key, std::string type, T S::*m,
                     std::function<T(const Value&)> parse,
                     std::function<void(YamlWriter&, const std::string&, const T&)> write,
                     std::function<std::string(const T&)> show, std::string range_text,
                     FieldDoc doc) {
  Field<S> f{key, std::move(type)};
  f.parse = [m, parse](const Value& v, S& s) { s.*m = parse(v); };
  f.write = [m, key, write](YamlWriter& w, const S& s) { write(w, key, s.*m); };
  f.range_text = std::move(range_text);
  if (show) f.default_of = [m, show](const S& s) { return show(s.*m); };
  f.doc = std::move(doc);
  return f;
}

// "a, b, c": names for messages.
std::string OneOf(const std::vector<std::string>& names);

std::string DocPoint(const Vec2& p);
std::string DocSize(const Vec3& p);
std::string DocString(const std::string& text);
// "each > 0" for points and sizes whose coordinates have a range, else "".
std::string DocEach(const Range& range);

template <class S>
Field<S> NumberField(std::string key, double S::*m, Range range, FieldDoc doc) {
  return MemberField<S, double>(
      key, "number", m, [range](const Value& v) { return v.Number(range); },
      [](YamlWriter& w, const std::string& k, const double& x) { w.Number(k, x); },
      [](const double& x) { return FormatNumber(x); }, DocRange(range), std::move(doc));
}

template <class S>
Field<S> DegreesField(std::string key, double S::*m, Range range_deg, FieldDoc doc) {
  const std::string unit = doc.unit;
  return MemberField<S, double>(
      key, "number", m, [range_deg](const Value& v) { return v.Degrees(range_deg); },
      [](YamlWriter& w, const std::string& k, const double& rad) { w.Degrees(k, rad); },
      [unit](const double& rad) { return DocDegrees(rad, unit); }, DocRange(range_deg),
      std::move(doc));
}

template <class S>
Field<S> IntegerField(std::string key, int S::*m, int64_t min, int64_t max, FieldDoc doc) {
  return MemberField<S, int>(
      key, "integer", m,
      [min, max](const Value& v) { return static_cast<int>(v.Integer(min, max)); },
      [](YamlWriter& w, const std::string& k, const int& x) { w.Integer(k, x); },
      [](const int& x) { return std::to_string(x); },
      "[" + std::to_string(min) + ", " + std::to_string(max) + "]", std::move(doc));
}

template <class S>
Field<S> UnsignedField(std::string key, uint64_t S::*m, FieldDoc doc) {
  return MemberField<S, uint64_t>(
      key, "integer", m, [](const Value& v) { return v.Unsigned(); },
      [](YamlWriter& w, const std::string& k, const uint64_t& x) { w.Unsigned(k, x); },
      [](const uint64_t& x) { return std::to_string(x); }, "0 to 2^64 - 1", std::move(doc));
}

template <class S>
Field<S> BoolField(std::string key, bool S::*m, FieldDoc doc) {
  return MemberField<S, bool>(
      key, "bool", m, [](const Value& v) { return v.Bool(); },
      [](YamlWriter& w, const std::string& k, const bool& x) { w.Bool(k, x); },
      [](const bool& x) { return std::string(x ? "true" : "false"); }, "", std::move(doc));
}

template <class S>
Field<S> StringField(std::string key, std::string S::*m, FieldDoc doc) {
  return MemberField<S, std::string>(
      key, "string", m, [](const Value& v) { return v.String(); },
      [](YamlWriter& w, const std::string& k, const std::string& x) { w.String(k, x); }, DocString,
      "", std::move(doc));
}

template <class S>
Field<S> PointField(std::string key, Vec2 S::*m, Range range, FieldDoc doc) {
  return MemberField<S, Vec2>(
      key, "point", m, [range](const Value& v) { return v.Point2(range); },
      [](YamlWriter& w, const std::string& k, const Vec2& p) { w.Point(k, p); }, DocPoint,
      DocEach(range), std::move(doc));
}

template <class S>
Field<S> SizeField(std::string key, Vec3 S::*m, Range range, FieldDoc doc) {
  return MemberField<S, Vec3>(
      key, "[x, y, z]", m, [range](const Value& v) { return v.Point3(range); },
      [](YamlWriter& w, const std::string& k, const Vec3& p) { w.Size(k, p); }, DocSize,
      DocEach(range), std::move(doc));
}

// A polyline of at least min_points(s) points without zero-length segments; required.
template <class S>
Field<S> PointsField(std::string key, std::vector<Vec2> S::*m,
                     std::function<size_t(const S&)> min_points, FieldDoc doc) {
  Field<S> f = MemberField<S, std::vector<Vec2>>(
      key, "points", m, nullptr,
      [](YamlWriter& w, const std::string& k, const std::vector<Vec2>& p) { w.Points(k, p); },
      nullptr, ">= " + std::to_string(min_points(S{})) + " points, no zero-length segment",
      std::move(doc));
  // The minimum may depend on keys read before (the robot's mode).
  f.parse = [m, min_points](const Value& v, S& s) { s.*m = v.Polyline(min_points(s)); };
  return f.Required();
}

// A texture given as a name or a map; keys not given keep the slot's default.
template <class S>
Field<S> TextureField(std::string key, TextureSpec S::*m, FieldDoc doc) {
  Field<S> f = MemberField<S, TextureSpec>(
      key, "texture", m, nullptr,
      [](YamlWriter& w, const std::string& k, const TextureSpec& t) { WriteTexture(w, k, t); },
      DocTexture, "", std::move(doc));
  f.parse = [m](const Value& v, S& s) { s.*m = ReadTexture(v, s.*m); };
  return f;
}

template <class S, class E>
Field<S> EnumField(std::string key, E S::*m, const NameTable<E>& names, std::string what,
                   FieldDoc doc) {
  std::string spellings;
  for (const auto& [name, value] : names)
    spellings += (spellings.empty() ? "`" : ", `") + name + "`";
  return MemberField<S, E>(
      key, "string", m, [&names, what](const Value& v) { return v.Enum(names, what); },
      [&names](YamlWriter& w, const std::string& k, const E& x) { w.String(k, NameOf(names, x)); },
      [&names](const E& x) { return "`" + NameOf(names, x) + "`"; }, spellings, std::move(doc));
}

// A nested map or list, read and written by the given functions.
template <class S>
Field<S> NestedField(std::string key, std::string type,
                     std::function<void(const MapReader&, S&)> read,
                     std::function<void(YamlWriter&, const S&)> write, FieldDoc doc) {
  Field<S> f{key, std::move(type)};
  f.read = std::move(read);
  f.write = std::move(write);
  f.doc = std::move(doc);
  return f;
}

// A struct M under `key`, read by `read` (its table and checks), written with its table;
// required or kept at its default when absent.
template <class S, class M>
Field<S> MapSection(std::string key, M S::*m, bool required, M (*read)(const Value&),
                    const FieldTable<M>& table, FieldDoc doc) {
  Field<S> f = NestedField<S>(
      key, "map",
      [key, m, required, read](const MapReader& map, S& s) {
        if (required) {
          s.*m = read(map.Get(key));
        } else if (const std::optional<Value> v = map.Find(key)) {
          s.*m = read(*v);
        }
      },
      [key, m, &table](YamlWriter& w, const S& s) { WriteMap(w, key, table, s.*m); },
      std::move(doc));
  f.required = required;
  return f;
}

// A list of structs Item under `key`, each read by `read_item` (which sees the items read so
// far in `s`, for uniqueness and references) and written as a block map with its table.
template <class S, class Item>
Field<S> ListSection(std::string key, std::vector<Item> S::*m,
                     std::function<Item(const Value&, const S&)> read_item,
                     const FieldTable<Item>& table, FieldDoc doc) {
  if (doc.default_text.empty()) doc.default_text = "`[]`";
  return NestedField<S>(
      key, "list",
      [key, m, read_item](const MapReader& map, S& s) {
        if (const std::optional<Value> list = map.Find(key)) {
          for (const Value& item : list->Items()) (s.*m).push_back(read_item(item, s));
        }
      },
      [key, m, &table](YamlWriter& w, const S& s) {
        w.BeginList(key);
        for (const Item& item : s.*m) {
          w.BeginMap();
          WriteFields(w, table, item);
          w.EndMap();
        }
        w.EndList();
      },
      std::move(doc));
}

// The tables, one per struct of scenario.h that is a YAML map.
const FieldTable<TextureSpec>& TextureFields();
const FieldTable<Corridor>& CorridorFields();
const FieldTable<OpenArea>& OpenAreaFields();
const FieldTable<Prop>& PropFields();
const FieldTable<Skirting>& SkirtingFields();
const FieldTable<Lighting>& LightingFields();
const FieldTable<FloorPlan>& FloorPlanFields();
const FieldTable<CameraModel>& CameraFields();
const FieldTable<LidarModel>& LidarFields();
const FieldTable<Robot>& RobotFields();
const FieldTable<MoverScript>& ScriptFields();
const FieldTable<Mover>& MoverFields();
const FieldTable<MetricBound>& BoundFields();
const FieldTable<Expectations>& ExpectFields();
const FieldTable<Scenario>& ScenarioFields();

// The readers of the sections: the table's fields, then the checks between keys.
CameraModel ReadCamera(const Value& value);
LidarModel ReadLidar(const Value& value);
Skirting ReadSkirting(const Value& value);
Lighting ReadLighting(const Value& value);
FloorPlan ReadFloorPlan(const Value& value);  // floor_plan_parse.cc

}  // namespace sim::internal
