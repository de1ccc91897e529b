// Emitting the resolved scenario: keys and values in the forms the strict reader reads back
// exactly (shortest round-trip numbers, degrees that read back to the same radians, strings
// quoted where YAML would read something else). Internal to sim/scenario.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>
#include <vector>

#include "sim/scenario/scenario.h"

namespace sim::internal {

class YamlWriter {
 public:
  YamlWriter();
  std::string Text() const;  // the document so far, with a final newline

  void BeginMap(const std::string& key);
  void BeginMap();  // a map as a list item
  void BeginFlowMap(const std::string& key);
  void EndMap();
  void BeginList(const std::string& key);
  void EndList();
  void Comment(const std::string& text);

  void Number(const std::string& key, double value);
  void Degrees(const std::string& key, double rad);
  void Integer(const std::string& key, int64_t value);
  void Unsigned(const std::string& key, uint64_t value);
  void Bool(const std::string& key, bool value);
  void String(const std::string& key, const std::string& value);
  void Point(const std::string& key, const Vec2& p);
  void Size(const std::string& key, const Vec3& p);
  void Points(const std::string& key, const std::vector<Vec2>& points);

 private:
  void Key(const std::string& key);
  void FlowPoint(const Vec2& p);
  YAML::Emitter out_;
};

}  // namespace sim::internal
