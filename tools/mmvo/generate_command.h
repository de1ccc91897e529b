// `mmvo generate`: flags and the thin code that calls sim/generate.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "sim/generate/scenario_generator.h"

namespace mmvo_cli {

struct GenerateFlags {
  std::string shape = "L";
  std::string kinds;  // comma-separated; empty: all kinds in turn
  std::string output;
  std::string name;
  sim::GenerateOptions options;
};

CLI::App* AddGenerateCommand(CLI::App& app, GenerateFlags& flags);
int RunGenerate(const GenerateFlags& flags);

}  // namespace mmvo_cli
