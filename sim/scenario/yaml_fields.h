// Strict reading of YAML values for the scenario parser: every value is checked for its type and
// range, every map for unknown and duplicate keys, and every failure throws ScenarioError with
// "file:line:column: key 'a.b[2]': expected ..., got ...". Internal to sim/scenario.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sim/scenario/scenario.h"
#include "sim/scenario/scenario_yaml.h"

namespace sim::internal {

// "file:line:column" (1-based) of a yaml-cpp mark (0-based; a null mark counts as 1:1).
std::string Where(const std::string& source, const YAML::Mark& mark);

// The candidate closest to `word` by edit distance if it is close enough to be a likely typo,
// else "". For "did you mean" hints.
std::string ClosestMatch(const std::string& word, const std::vector<std::string>& candidates);

// Shortest decimal that reads back to exactly `value` ("0.1", "2", "1e+09"). Used by the writer
// and in messages.
std::string FormatNumber(double value);

// Angles are degrees in files and radians in memory; these two are the only conversions. They
// work in extended precision so that every double of radians has a decimal of degrees that
// reads back to it exactly. FormatDegrees gives the shortest such decimal, so a "30" a user wrote
// comes back as "30".
double RadiansFromDegrees(long double deg);
std::string FormatDegrees(double rad);

// A closed or open interval for range checks; the default contains every finite number.
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;
  bool max_open = false;

  static Range Positive() { return {0, std::numeric_limits<double>::infinity(), true, false}; }
  static Range NonNegative() { return {0, std::numeric_limits<double>::infinity()}; }
  static Range Closed(double lo, double hi) { return {lo, hi}; }
  static Range Open(double lo, double hi) { return {lo, hi, true, true}; }
  bool Contains(double v) const;
  std::string Describe() const;  // "> 0", "in [0, 1]"
};

class MapReader;

// One YAML value with the key path and position used in messages.
class Value {
 public:
  Value(YAML::Node node, std::string path, YAML::Mark mark, const std::string* source);

  double Number(const Range& range = {}) const;
  // Degrees in the file (range in degrees), radians returned.
  double Degrees(const Range& range_deg = {}) const;
  int64_t Integer(int64_t min, int64_t max) const;
  uint64_t Unsigned() const;
  bool Bool() const;
  std::string String() const;
  Vec2 Point2(const Range& range = {}) const;
  Vec3 Point3(const Range& range = {}) const;
  // A list of at least `min_points` points [[x, y], ...] without zero-length segments.
  std::vector<Vec2> Polyline(size_t min_points) const;
  std::vector<Value> Items() const;  // of a list
  template <class E>
  E Enum(const std::vector<std::pair<std::string, E>>& names, const std::string& what) const;

  // Throws "where: key 'path': message".
  [[noreturn]] void Fail(const std::string& message) const;
  // Throws "...: expected <what>, got <this value>".
  [[noreturn]] void Expected(const std::string& what) const;

  const YAML::Node& node() const { return node_; }
  const std::string& path() const { return path_; }
  const std::string& source() const { return *source_; }
  const YAML::Mark& mark() const { return mark_; }
  std::string where() const { return Where(*source_, mark_); }
  std::string Describe() const;  // "'abc'", "a list", "a map", "nothing"

 private:
  std::string Scalar(const std::string& what) const;  // plain (unquoted) scalar text
  YAML::Node node_;
  std::string path_;
  YAML::Mark mark_;
  const std::string* source_;
};

// The keys of one YAML map. The constructor rejects anything but a map, duplicate keys and keys
// outside `known` (with a "did you mean" hint), so a typo is reported before a "missing key".
class MapReader {
 public:
  MapReader(const Value& value, std::vector<std::string> known);

  bool Has(const std::string& key) const;
  std::optional<Value> Find(const std::string& key) const;
  Value Get(const std::string& key) const;  // throws if the key is missing
  // The value if present, else the map itself (to point at it in cross-field checks).
  Value At(const std::string& key) const;
  // Rejects present keys outside `allowed`, saying why (e.g. "does not apply to type 'path'").
  void RestrictTo(const std::vector<std::string>& allowed, const std::string& why) const;

  // Each reads the key into *out if present and returns whether it was.
  bool Number(const std::string& key, double* out, const Range& range = {}) const;
  bool Degrees(const std::string& key, double* out_rad, const Range& range_deg = {}) const;
  bool Integer(const std::string& key, int* out, int64_t min, int64_t max) const;
  bool Unsigned(const std::string& key, uint64_t* out) const;
  bool Bool(const std::string& key, bool* out) const;
  bool String(const std::string& key, std::string* out) const;
  bool Point2(const std::string& key, Vec2* out) const;

  const Value& self() const { return value_; }

 private:
  struct Entry {
    std::string key;
    YAML::Node value;
    YAML::Mark key_mark;
  };
  const Entry* FindEntry(const std::string& key) const;
  Value ValueOf(const Entry& entry) const;
  Value value_;
  std::vector<std::string> known_;
  std::vector<Entry> entries_;
};

template <class E>
E Value::Enum(const std::vector<std::pair<std::string, E>>& names, const std::string& what) const {
  const std::string text = String();
  std::vector<std::string> spellings;
  for (const auto& [name, value] : names) {
    if (name == text) return value;
    spellings.push_back(name);
  }
  std::string expected = what + " (one of";
  for (size_t i = 0; i < spellings.size(); ++i) expected += (i ? ", " : " ") + spellings[i];
  expected += ")";
  const std::string hint = ClosestMatch(text, spellings);
  Fail("expected " + expected + ", got " + Describe() +
       (hint.empty() ? "" : "; did you mean '" + hint + "'?"));
}

}  // namespace sim::internal
