// ScenarioToYaml: the fully resolved scenario, every key of the field tables that applies, in
// their order.
#include "sim/scenario/scenario_fields.h"
#include "sim/scenario/scenario_yaml.h"

namespace sim {

std::string ScenarioToYaml(const Scenario& scenario) {
  internal::YamlWriter w;
  w.Comment("Resolved scenario: every key with its value, defaults filled in (docs/scenarios.md)");
  w.BeginMap();
  internal::WriteFields(w, internal::ScenarioFields(), scenario);
  w.EndMap();
  return w.Text();
}

}  // namespace sim
