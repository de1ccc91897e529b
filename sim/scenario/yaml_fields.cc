#include "sim/scenario/yaml_fields.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace sim::internal {
namespace {

[[noreturn]] void Throw(const std::string& source, const YAML::Mark& mark, const std::string& path,
                        const std::string& message) {
  std::string text = Where(source, mark) + ": ";
  if (!path.empty()) text += "key '" + path + "': ";
  throw ScenarioError(text + message);
}

std::string ChildPath(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

// Optimal string alignment distance (Levenshtein plus adjacent transpositions), ignoring case.
size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<std::vector<size_t>> d(a.size() + 1, std::vector<size_t>(b.size() + 1));
  for (size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  auto lower = [](char c) { return std::tolower(static_cast<unsigned char>(c)); };
  for (size_t i = 1; i <= a.size(); ++i) {
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) &&
          lower(a[i - 2]) == lower(b[j - 1])) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[a.size()][b.size()];
}

// Parses all of `text` as T (a leading '+' allowed); nullopt unless every character is used.
template <class T>
std::optional<T> ParseWhole(std::string text) {
  if (!text.empty() && text[0] == '+') text.erase(0, 1);
  T value{};
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end || text.empty()) return std::nullopt;
  return value;
}

// "a number > 0": what is expected, with the range when there is one.
std::string WithRange(std::string what, const Range& range) {
  const std::string bounds = range.Describe();
  if (!bounds.empty()) what += " " + bounds;
  return what;
}

}  // namespace

std::string Where(const std::string& source, const YAML::Mark& mark) {
  if (mark.is_null() || mark.line < 0) return source + ":1:1";
  return source + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

std::string ClosestMatch(const std::string& word, const std::vector<std::string>& candidates) {
  // Close enough to be a typo: one edit for short words, up to three for long ones.
  const size_t limit = std::clamp<size_t>(word.size() / 3, 1, 3);
  std::string best;
  size_t best_distance = limit + 1;
  for (const std::string& candidate : candidates) {
    const size_t distance = EditDistance(word, candidate);
    if (distance < best_distance) {
      best = candidate;
      best_distance = distance;
    }
  }
  return best;
}

std::string FormatNumber(double value) {
  char buffer[64];
  // Integral values in plain digits ("1000000000", not "1e+09"); others shortest round-trip.
  const bool integral = std::abs(value) < 1e15 && value == std::trunc(value);
  const auto result =
      integral ? std::to_chars(buffer, buffer + sizeof(buffer), value, std::chars_format::fixed)
               : std::to_chars(buffer, buffer + sizeof(buffer), value);
  std::string text(buffer, result.ptr);
  return text == "-0" ? "0" : text;
}

double RadiansFromDegrees(long double deg) {
  return static_cast<double>(deg * (std::numbers::pi_v<long double> / 180));
}

std::string FormatDegrees(double rad) {
  const long double deg = rad * (180 / std::numbers::pi_v<long double>);
  char buffer[64];
  // 21 significant digits identify an 80-bit long double, so the loop always ends with a match.
  for (int precision = 1; precision <= 21; ++precision) {
    const auto result =
        std::to_chars(buffer, buffer + sizeof(buffer), deg, std::chars_format::general, precision);
    const std::string text(buffer, result.ptr);
    const std::optional<long double> candidate = ParseWhole<long double>(text);
    if (candidate && RadiansFromDegrees(*candidate) == rad) {
      // Prefer the plain form when it reads back the same ("30", not "3e+01").
      const std::string plain = FormatNumber(static_cast<double>(*candidate));
      const std::optional<long double> again = ParseWhole<long double>(plain);
      return again && RadiansFromDegrees(*again) == rad ? plain : text;
    }
  }
  return FormatNumber(static_cast<double>(deg));
}

bool Range::Contains(double v) const {
  const bool above = min_open ? v > min : v >= min;
  const bool below = max_open ? v < max : v <= max;
  return above && below;
}

std::string Range::Describe() const {
  const bool has_min = std::isfinite(min);
  const bool has_max = std::isfinite(max);
  if (has_min && has_max) {
    return std::string("in ") + (min_open ? "(" : "[") + FormatNumber(min) + ", " +
           FormatNumber(max) + (max_open ? ")" : "]");
  }
  if (has_min) return (min_open ? "> " : ">= ") + FormatNumber(min);
  if (has_max) return (max_open ? "< " : "<= ") + FormatNumber(max);
  return "";
}

Value::Value(YAML::Node node, std::string path, YAML::Mark mark, const std::string* source)
    : node_(std::move(node)), path_(std::move(path)), mark_(mark), source_(source) {}

void Value::Fail(const std::string& message) const { Throw(*source_, mark_, path_, message); }

void Value::Expected(const std::string& what) const {
  Fail("expected " + what + ", got " + Describe());
}

std::string Value::Describe() const {
  if (node_.IsNull()) return "nothing";
  if (node_.IsSequence()) return "a list";
  if (node_.IsMap()) return "a map";
  std::string text = node_.Scalar();
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  return (node_.Tag() == "!" ? "the quoted string '" : "'") + text + "'";
}

std::string Value::Scalar(const std::string& what) const {
  // A quoted scalar is a string in YAML: "3" is not the number 3.
  if (!node_.IsScalar() || node_.Tag() == "!") Expected(what);
  return node_.Scalar();
}

double Value::Number(const Range& range) const {
  const std::string what = WithRange("a number", range);
  const std::optional<double> value = ParseWhole<double>(Scalar(what));
  if (!value || !std::isfinite(*value) || !range.Contains(*value)) Expected(what);
  return *value;
}

double Value::Degrees(const Range& range_deg) const {
  Number(range_deg);  // checks syntax and range
  return RadiansFromDegrees(*ParseWhole<long double>(node_.Scalar()));
}

int64_t Value::Integer(int64_t min, int64_t max) const {
  const std::string what =
      "an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
  const std::optional<int64_t> value = ParseWhole<int64_t>(Scalar(what));
  if (!value || *value < min || *value > max) Expected(what);
  return *value;
}

uint64_t Value::Unsigned() const {
  const std::string what = "a non-negative integer";
  const std::optional<uint64_t> value = ParseWhole<uint64_t>(Scalar(what));
  if (!value) Expected(what);
  return *value;
}

bool Value::Bool() const {
  const std::string text = Scalar("true or false");
  if (text == "true" || text == "True" || text == "TRUE") return true;
  if (text == "false" || text == "False" || text == "FALSE") return false;
  Expected("true or false");
}

std::string Value::String() const {
  if (!node_.IsScalar()) Expected("a string");
  return node_.Scalar();
}

std::vector<Value> Value::Items() const {
  if (!node_.IsSequence()) Expected("a list");
  std::vector<Value> items;
  for (size_t i = 0; i < node_.size(); ++i) {
    const YAML::Node item = node_[i];
    const YAML::Mark mark = item.Mark().is_null() ? mark_ : item.Mark();
    items.emplace_back(item, path_ + "[" + std::to_string(i) + "]", mark, source_);
  }
  return items;
}

Vec2 Value::Point2(const Range& range) const {
  if (!node_.IsSequence() || node_.size() != 2) {
    Expected(WithRange("two numbers [x, y]", range));
  }
  const std::vector<Value> items = Items();
  return Vec2(items[0].Number(range), items[1].Number(range));
}

Vec3 Value::Point3(const Range& range) const {
  if (!node_.IsSequence() || node_.size() != 3) {
    Expected(WithRange("three numbers [x, y, z]", range));
  }
  const std::vector<Value> items = Items();
  return Vec3(items[0].Number(range), items[1].Number(range), items[2].Number(range));
}

std::vector<Vec2> Value::Polyline(size_t min_points) const {
  const std::string what =
      "a list of at least " + std::to_string(min_points) + " points [[x, y], ...]";
  if (!node_.IsSequence()) Expected(what);
  if (node_.size() < min_points) {
    Fail("expected " + what + ", got " + std::to_string(node_.size()) + " point" +
         (node_.size() == 1 ? "" : "s"));
  }
  const std::vector<Value> items = Items();
  std::vector<Vec2> points;
  for (const Value& item : items) {
    points.push_back(item.Point2());
    if (points.size() > 1 && (points.back() - points[points.size() - 2]).norm() < 1e-9) {
      item.Fail(
          "expected a point different from the previous one, got the same point again "
          "(a zero-length segment)");
    }
  }
  return points;
}

MapReader::MapReader(const Value& value, std::vector<std::string> known)
    : value_(value), known_(std::move(known)) {
  if (!value_.node().IsMap()) value_.Expected("a map");
  for (const auto& pair : value_.node()) {
    const YAML::Node& key = pair.first;
    if (!key.IsScalar()) {
      Throw(value_.source(), key.Mark(), value_.path(), "expected a key name, got a list or map");
    }
    const std::string name = key.Scalar();
    const std::string path = ChildPath(value_.path(), name);
    if (const Entry* first = FindEntry(name)) {
      Throw(value_.source(), key.Mark(), path,
            "duplicate key (first given at " + Where(value_.source(), first->key_mark) + ")");
    }
    if (std::find(known_.begin(), known_.end(), name) == known_.end()) {
      const std::string hint = ClosestMatch(name, known_);
      std::string message = "unknown key";
      if (!hint.empty()) {
        message += "; did you mean '" + hint + "'?";
      } else {
        message += " (expected one of:";
        for (const std::string& k : known_) message += " " + k;
        message += ")";
      }
      Throw(value_.source(), key.Mark(), path, message);
    }
    entries_.push_back({name, pair.second, key.Mark()});
  }
}

const MapReader::Entry* MapReader::FindEntry(const std::string& key) const {
  for (const Entry& entry : entries_) {
    if (entry.key == key) return &entry;
  }
  return nullptr;
}

Value MapReader::ValueOf(const Entry& entry) const {
  // An empty value ("key:") has the position of whatever follows; point at the key instead.
  const bool use_key = entry.value.IsNull() || entry.value.Mark().is_null();
  return Value(entry.value, ChildPath(value_.path(), entry.key),
               use_key ? entry.key_mark : entry.value.Mark(), &value_.source());
}

bool MapReader::Has(const std::string& key) const { return FindEntry(key) != nullptr; }

std::optional<Value> MapReader::Find(const std::string& key) const {
  if (std::find(known_.begin(), known_.end(), key) == known_.end()) {
    throw std::logic_error("MapReader: key '" + key + "' read but not declared");
  }
  const Entry* entry = FindEntry(key);
  if (entry == nullptr) return std::nullopt;
  return ValueOf(*entry);
}

Value MapReader::Get(const std::string& key) const {
  std::optional<Value> value = Find(key);
  if (!value) {
    Throw(value_.source(), value_.mark(), ChildPath(value_.path(), key), "missing required key");
  }
  return *value;
}

Value MapReader::At(const std::string& key) const { return Find(key).value_or(value_); }

void MapReader::RestrictTo(const std::vector<std::string>& allowed, const std::string& why) const {
  for (const Entry& entry : entries_) {
    if (std::find(allowed.begin(), allowed.end(), entry.key) == allowed.end()) {
      Throw(value_.source(), entry.key_mark, ChildPath(value_.path(), entry.key), why);
    }
  }
}

bool MapReader::Number(const std::string& key, double* out, const Range& range) const {
  const std::optional<Value> value = Find(key);
  if (value) *out = value->Number(range);
  return value.has_value();
}

bool MapReader::Degrees(const std::string& key, double* out_rad, const Range& range_deg) const {
  const std::optional<Value> value = Find(key);
  if (value) *out_rad = value->Degrees(range_deg);
  return value.has_value();
}

bool MapReader::Integer(const std::string& key, int* out, int64_t min, int64_t max) const {
  const std::optional<Value> value = Find(key);
  if (value) *out = static_cast<int>(value->Integer(min, max));
  return value.has_value();
}

bool MapReader::Unsigned(const std::string& key, uint64_t* out) const {
  const std::optional<Value> value = Find(key);
  if (value) *out = value->Unsigned();
  return value.has_value();
}

bool MapReader::Bool(const std::string& key, bool* out) const {
  const std::optional<Value> value = Find(key);
  if (value) *out = value->Bool();
  return value.has_value();
}

bool MapReader::String(const std::string& key, std::string* out) const {
  const std::optional<Value> value = Find(key);
  if (value) *out = value->String();
  return value.has_value();
}

bool MapReader::Point2(const std::string& key, Vec2* out) const {
  const std::optional<Value> value = Find(key);
  if (value) *out = value->Point2();
  return value.has_value();
}

}  // namespace sim::internal
