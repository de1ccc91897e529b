// mmvo: the one command-line program. Subcommands are thin: parse flags, call a library,
// print. Exit status: 0 success, 1 runtime failure, 2 bad input (flags, scenario, data).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "mmvo/io/input_error.h"
#include "sim/scenario/scenario_yaml.h"
#include "tools/mmvo/commands.h"

namespace {

// Bad data, scenario or arguments (exit status 2), as opposed to a failure while running (1).
bool IsBadInput(const std::exception& e) {
  return dynamic_cast<const mmvo::InputError*>(&e) || dynamic_cast<const sim::ScenarioError*>(&e) ||
         dynamic_cast<const std::invalid_argument*>(&e);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "mmvo: stereo multi-motion visual odometry and its ray-traced proving ground.\n"
      "Run 'mmvo SUBCOMMAND --help' for the flags of each subcommand."};
  app.require_subcommand(1);
  mmvo_cli::CommandTable commands;
  commands.AddSimulate(app);
  commands.AddTraffic(app);
  commands.AddGenerate(app);
  commands.AddRun(app);
  commands.AddEval(app);
  commands.AddCheck(app);
  commands.AddBench(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    return commands.RunSelected();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return IsBadInput(e) ? 2 : 1;
  }
}
