#include "tools/mmvo/generate_command.h"

#include <cstdio>
#include <sstream>

#include "mmvo/io/text_file.h"
#include "tools/mmvo/progress.h"

namespace mmvo_cli {
namespace {

std::vector<sim::MoverKind> ParseKinds(const std::string& list) {
  std::vector<sim::MoverKind> kinds;
  std::stringstream in(list);
  for (std::string name; std::getline(in, name, ',');) {
    if (!name.empty()) kinds.push_back(sim::ParseKind(name));
  }
  return kinds;
}

// The command line that writes the same file (defaults left out).
std::string Command(const GenerateFlags& f) {
  const sim::GenerateOptions defaults;
  const sim::GenerateOptions& o = f.options;
  std::string command = "mmvo generate --shape " + f.shape + " --length " +
                        mmvo::FormatShortest(o.length_m) + " --movers " + std::to_string(o.movers);
  if (!f.kinds.empty()) command += " --mover-kinds " + f.kinds;
  command += " --seed " + std::to_string(o.seed);
  if (o.min_width_m != defaults.min_width_m || o.max_width_m != defaults.max_width_m) {
    command += " --width " + mmvo::FormatShortest(o.min_width_m) + " --max-width " +
               mmvo::FormatShortest(o.max_width_m);
  }
  if (o.clearance_m != defaults.clearance_m) {
    command += " --clearance " + mmvo::FormatShortest(o.clearance_m);
  }
  if (!f.name.empty()) command += " --name " + f.name;
  return command + " -o " + f.output;
}

}  // namespace

CLI::App* AddGenerateCommand(CLI::App& app, GenerateFlags& f) {
  CLI::App* cmd = app.add_subcommand(
      "generate",
      "Write a seeded scenario: a corridor of the given shape (legs, widths, textures and props\n"
      "drawn within the ranges of docs/scenarios.md), the robot driving its centre line, and\n"
      "movers of the given kinds placed where the robot will see them, each clear of the walls,\n"
      "the robot and the others at every 0.05 s; the scenario is checked as mmvo simulate\n"
      "checks it before it is written. Same arguments, same bytes.");
  cmd->add_option("--shape", f.shape, "corridor shape: straight, L, S or U")
      ->capture_default_str()
      ->check(CLI::IsMember({"straight", "L", "S", "U"}));
  cmd->add_option("--length", f.options.length_m,
                  "the robot's path length along the corridor [m] (S and U: at least 2 legs of\n"
                  "4 m and a middle leg of 4 m)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--movers", f.options.movers, "number of movers (0-50)")
      ->capture_default_str()
      ->check(CLI::Range(0, 50));
  cmd->add_option(
      "--mover-kinds", f.kinds,
      "comma-separated kinds, used in turn: lead (walks the robot's path ahead of\n"
      "it), crossing (crosses the corridor ahead), oncoming (comes down a leg towards\n"
      "the robot), square (a square track in a hall at the path's end), rotate (spins\n"
      "beside the path), stop_and_go (goes and stops along a leg ahead), physics (a\n"
      "loose box beside the lane, pushed along the corridor; Bullet); default: all, in\n"
      "this order");
  cmd->add_option("--seed", f.options.seed,
                  "seed of every draw: layout, textures, props, movers and the sensor noise")
      ->capture_default_str();
  cmd->add_option("--width", f.options.min_width_m, "narrowest corridor leg [m]")
      ->capture_default_str();
  cmd->add_option("--max-width", f.options.max_width_m, "widest corridor leg [m]")
      ->capture_default_str();
  cmd->add_option("--clearance", f.options.clearance_m,
                  "kept between any two bodies and from the walls [m]")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--name", f.name, "scenario name (default: generated_SHAPE_seedS)");
  cmd->add_option("-o,--output", f.output, "scenario YAML file to write")->required();
  return cmd;
}

int RunGenerate(const GenerateFlags& f) {
  sim::GenerateOptions options = f.options;
  options.shape = sim::ParseShape(f.shape);
  options.kinds = ParseKinds(f.kinds);
  Progress progress("generate " + f.shape, stderr, "movers");
  sim::GeneratedScenario g =
      sim::GenerateScenario(options, [&](int done, int total) { progress.Update(done, total); });
  progress.Finish();
  if (!f.name.empty()) g.scenario.name = f.name;
  mmvo::WriteTextFile(f.output, g.Yaml(Command(f)));
  std::printf("wrote %s: %s, %zu movers, %.0f s\n", f.output.c_str(),
              g.scenario.description.c_str(), g.scenario.movers.size(), g.scenario.duration_s);
  return 0;
}

}  // namespace mmvo_cli
