#include "tools/mmvo/check_command.h"

#include <cstdio>

#include "mmvo/io/text_file.h"
#include "tools/check/scenario_check.h"
#include "tools/mmvo/progress.h"

namespace mmvo_cli {

CLI::App* AddCheckCommand(CLI::App& app, CheckFlags& f) {
  CLI::App* cmd = app.add_subcommand(
      "check",
      "Check scenarios against their expect: blocks (docs/scenarios.md#expectations): simulate\n"
      "each, run the pipeline on it in the block's mode and judge it, then print one line per\n"
      "bound (figure, limits, margin). The frames stream from the renderer into the pipeline\n"
      "(no images written or read; the same figures as from a dataset folder). Exit status 0\n"
      "when every bound holds, 1 when one fails, 2 for bad input (a scenario without expect:,\n"
      "an unknown metric, a bad config).");
  cmd->add_option("scenarios", f.scenarios, "scenario YAML files with an expect: block")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--keep", f.keep,
                  "write each scenario's whole dataset (images too), estimate and eval.json under\n"
                  "DIR/NAME/ for inspection, the pipeline reading the dataset as mmvo run does\n"
                  "(default: streamed, the ground truth in a temporary folder, removed after)");
  cmd->add_option("--json", f.json, "also write every bound's result to this JSON file");
  cmd->add_option("--threads", f.threads, "renderer threads (0: all cores)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  return cmd;
}

int RunCheck(const CheckFlags& f) {
  nlohmann::json all = nlohmann::json::array();
  bool passed = true;
  for (const std::string& file : f.scenarios) {
    mmvo_check::CheckOptions options;
    options.keep = f.keep;
    options.threads = f.threads;
    std::string stage;
    std::unique_ptr<Progress> progress;
    options.progress = [&](const std::string& now, int done, int total) {
      if (now != stage) {
        if (progress) progress->Finish();
        stage = now;
        progress = std::make_unique<Progress>(now + " " + file);
      }
      progress->Update(done, total);
    };
    const mmvo_check::CheckResult result = mmvo_check::CheckScenario(file, options);
    if (progress) progress->Finish();
    std::printf("%s: %s\n", file.c_str(), result.Passed() ? "passed" : "FAILED");
    for (const mmvo_check::BoundResult& b : result.bounds) std::printf("  %s\n", b.Line().c_str());
    passed = passed && result.Passed();
    all.push_back(result.Json());
  }
  if (!f.json.empty()) mmvo::WriteTextFile(f.json, all.dump(2) + "\n");
  return passed ? 0 : 1;
}

}  // namespace mmvo_cli
