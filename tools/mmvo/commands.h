#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <utility>
#include <vector>

namespace mmvo_cli {

// The subcommands: each Add* registers its flags on the app; RunSelected runs the one parsed.
class CommandTable {
 public:
  CommandTable();
  ~CommandTable();
  void AddSimulate(CLI::App& app);
  void AddTraffic(CLI::App& app);
  void AddGenerate(CLI::App& app);
  void AddCheck(CLI::App& app);
  void AddRun(CLI::App& app);
  void AddEval(CLI::App& app);
  void AddBench(CLI::App& app);
  // Runs the subcommand the user chose; returns the exit status.
  int RunSelected() const;

 private:
  struct Flags;
  std::unique_ptr<Flags> flags_;
  std::vector<std::pair<const CLI::App*, std::function<int()>>> runners_;
};

}  // namespace mmvo_cli
