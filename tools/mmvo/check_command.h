// `mmvo check`: flags and the thin code that calls tools/check.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace mmvo_cli {

struct CheckFlags {
  std::vector<std::string> scenarios;
  std::string keep;
  std::string json;
  int threads = 0;
};

CLI::App* AddCheckCommand(CLI::App& app, CheckFlags& flags);
// 0 when every bound of every scenario holds, 1 when one fails.
int RunCheck(const CheckFlags& flags);

}  // namespace mmvo_cli
