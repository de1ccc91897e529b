// Scenario files: strict YAML reading (every key known, every value typed and range-checked,
// errors with file:line:column and the key path) and writing of the fully resolved scenario.
// docs/scenarios.md documents the layout and every key.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

#include "sim/scenario/scenario.h"

namespace sim {

// Bad scenario input. what() is "FILE:LINE:COLUMN: key 'robot.path[2]': expected ..., got ..."
// (line and column 1-based); YAML syntax errors read "FILE:LINE:COLUMN: YAML syntax error: ...".
class ScenarioError : public std::runtime_error {
 public:
  using runtime_error::runtime_error;
};

// Reads and parses a scenario file; messages name the file as given.
Scenario LoadScenario(const std::filesystem::path& path);

// Parses scenario YAML text; `source_name` is the file name used in messages, in the `where`
// fields and in Scenario::source_path.
Scenario ParseScenario(const std::string& yaml_text, const std::string& source_name);

// The fully resolved scenario as YAML: every key that applies, with defaults filled in.
// ParseScenario reads it back to an equal Scenario (apart from `where` and `source_path`).
// Fields that do not apply (a script key of another script type, forward_back keys of a
// follow_path robot) are not written, and start_yaw_deg only when start_yaw_given.
std::string ScenarioToYaml(const Scenario& scenario);

}  // namespace sim
