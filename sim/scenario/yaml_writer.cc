#include "sim/scenario/yaml_writer.h"

#include <algorithm>
#include <cctype>

#include "sim/scenario/yaml_fields.h"

namespace sim::internal {
namespace {

// Strings that YAML would read as something else (a number, a boolean, null) are quoted so
// that other YAML readers see a string too.
bool NeedsQuotes(const std::string& text) {
  if (text.empty() || text == "~") return true;
  std::string lower = text;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  for (const char* word : {"true", "false", "null", "yes", "no", "on", "off", "y", "n"}) {
    if (lower == word) return true;
  }
  const char first = text[0];
  return std::isdigit(static_cast<unsigned char>(first)) || first == '-' || first == '+' ||
         first == '.';
}

}  // namespace

YamlWriter::YamlWriter() { out_.SetIndent(2); }

std::string YamlWriter::Text() const { return std::string(out_.c_str()) + "\n"; }

void YamlWriter::BeginMap(const std::string& key) { Key(key), out_ << YAML::BeginMap; }
void YamlWriter::BeginMap() { out_ << YAML::BeginMap; }
void YamlWriter::BeginFlowMap(const std::string& key) {
  Key(key), out_ << YAML::Flow << YAML::BeginMap;
}
void YamlWriter::EndMap() { out_ << YAML::EndMap; }
void YamlWriter::BeginList(const std::string& key) { Key(key), out_ << YAML::BeginSeq; }
void YamlWriter::EndList() { out_ << YAML::EndSeq; }
void YamlWriter::Comment(const std::string& text) { out_ << YAML::Comment(text); }

void YamlWriter::Number(const std::string& key, double value) {
  Key(key), out_ << FormatNumber(value);
}
void YamlWriter::Degrees(const std::string& key, double rad) {
  Key(key), out_ << FormatDegrees(rad);
}
void YamlWriter::Integer(const std::string& key, int64_t value) { Key(key), out_ << value; }
void YamlWriter::Unsigned(const std::string& key, uint64_t value) { Key(key), out_ << value; }
void YamlWriter::Bool(const std::string& key, bool value) {
  Key(key), out_ << (value ? "true" : "false");
}
void YamlWriter::String(const std::string& key, const std::string& value) {
  Key(key);
  if (NeedsQuotes(value)) out_ << YAML::DoubleQuoted;
  out_ << value;
}
void YamlWriter::Point(const std::string& key, const Vec2& p) { Key(key), FlowPoint(p); }
void YamlWriter::Size(const std::string& key, const Vec3& p) {
  Key(key);
  out_ << YAML::Flow << YAML::BeginSeq << FormatNumber(p.x()) << FormatNumber(p.y())
       << FormatNumber(p.z()) << YAML::EndSeq;
}
void YamlWriter::Points(const std::string& key, const std::vector<Vec2>& points) {
  Key(key);
  out_ << YAML::Flow << YAML::BeginSeq;
  for (const Vec2& p : points) FlowPoint(p);
  out_ << YAML::EndSeq;
}

void YamlWriter::Key(const std::string& key) { out_ << YAML::Key << key << YAML::Value; }
void YamlWriter::FlowPoint(const Vec2& p) {
  out_ << YAML::Flow << YAML::BeginSeq << FormatNumber(p.x()) << FormatNumber(p.y())
       << YAML::EndSeq;
}

}  // namespace sim::internal
