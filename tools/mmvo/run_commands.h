// `mmvo run` and `mmvo bench run`: flags and the thin code that calls mmvo/pipeline.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace mmvo_cli {

struct RunFlags {
  std::string dataset;
  std::string output;
  std::string mode = "multi";
  std::string config;
  bool print_config = false;
  int frames = -1;
};

struct BenchRunFlags {
  std::string dataset;
  std::string mode = "multi";
  std::string config;
  int frames = 300;
  std::string json;
};

// Register the flags on `app` and return the subcommand; `run` is what RunSelected calls.
CLI::App* AddRunCommand(CLI::App& app, RunFlags& flags);
CLI::App* AddBenchRunCommand(CLI::App& bench, BenchRunFlags& flags);
int RunRun(const RunFlags& flags);
int RunBenchRun(const BenchRunFlags& flags);

}  // namespace mmvo_cli
