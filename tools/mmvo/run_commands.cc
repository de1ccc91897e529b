#include "tools/mmvo/run_commands.h"

#include <cmath>
#include <cstdio>

#include "mmvo/bench/run_benchmark.h"
#include "mmvo/io/text_file.h"
#include "mmvo/pipeline/classic_run.h"
#include "tools/mmvo/progress.h"

namespace mmvo_cli {
namespace {

mmvo::RunOptions Options(const std::string& config) {
  mmvo::RunOptions options;
  if (!config.empty()) mmvo::LoadRunOptions(config, &options);
  return options;
}

}  // namespace

CLI::App* AddRunCommand(CLI::App& app, RunFlags& f) {
  CLI::App* cmd = app.add_subcommand(
      "run",
      "Run the visual odometry on a KITTI-odometry style stereo folder (image_0/, image_1/,\n"
      "calib.txt, times.txt, optional start_pose.tum; nothing under gt/ is read) and write an\n"
      "estimate folder: cam0.tum, objects/, labels/%06d.txt, run.json (config, ms per stage,\n"
      "tracking losses). Written atomically: on failure nothing appears under the output name.");
  cmd->add_option("dataset", f.dataset, "stereo folder (for example written by mmvo simulate)")
      ->check(CLI::ExistingDirectory);
  cmd->add_option("-o,--output", f.output, "estimate folder to write (replaced on success)");
  cmd->add_option("--mode", f.mode,
                  "classic: one stereo VO for the whole image, every feature labelled static\n"
                  "(the paper's 'traditional' baseline)")
      ->capture_default_str()
      ->check(CLI::IsMember({"classic"}));
  cmd->add_option("--config", f.config,
                  "YAML file of options read onto the defaults (see --print-config)")
      ->check(CLI::ExistingFile);
  cmd->add_flag("--print-config", f.print_config,
                "print the complete YAML configuration the run would use, and exit");
  cmd->add_option("--frames", f.frames, "process only the first N frames (default: all)")
      ->check(CLI::PositiveNumber);
  return cmd;
}

CLI::App* AddBenchRunCommand(CLI::App& bench, BenchRunFlags& f) {
  CLI::App* cmd = bench.add_subcommand(
      "run",
      "Frames/s and ms per stage of the classic VO on one thread over a stereo folder;\n"
      "fps counts the processing stages, not reading PNG files (a camera delivers pixels).");
  cmd->add_option("dataset", f.dataset, "stereo folder")->required()->check(CLI::ExistingDirectory);
  cmd->add_option("--config", f.config, "YAML options file, as mmvo run --config")
      ->check(CLI::ExistingFile);
  cmd->add_option("--frames", f.frames, "frames to process from the start")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--json", f.json,
                  "also write the figures to this JSON file: fps, fps_with_reading, ms_per_stage\n"
                  "(read, detect, describe, stereo, match, pnp, pose, keyframe), frames");
  return cmd;
}

int RunRun(const RunFlags& f) {
  const mmvo::RunOptions options = Options(f.config);
  if (f.print_config) {
    std::printf("%s", mmvo::RunOptionsYaml(options).c_str());
    return 0;
  }
  if (f.dataset.empty() || f.output.empty()) {
    throw std::invalid_argument("mmvo run needs DATASET and -o ESTIMATE");
  }
  const mmvo::StereoSequence sequence(f.dataset);
  Progress progress("run " + f.mode);
  mmvo::ClassicRunRequest request;
  request.max_frames = f.frames;
  request.progress = [&](int done, int total) { progress.Update(done, total); };
  const mmvo::ClassicRunSummary summary = mmvo::RunClassic(sequence, f.output, options, request);
  progress.Finish();
  const double ms = summary.times.ProcessingMs() / std::max(1, summary.frames);
  std::printf("wrote %s: %d frames, %d key frames, %zu tracking losses, %.1f ms/frame (%.1f fps)\n",
              f.output.c_str(), summary.frames, summary.keyframes, summary.losses.size(), ms,
              1000.0 / ms);
  return 0;
}

int RunBenchRun(const BenchRunFlags& f) {
  const mmvo::RunBenchmark result =
      mmvo::BenchmarkClassicRun(mmvo::StereoSequence(f.dataset), Options(f.config), f.frames);
  std::printf("%s", result.Table().c_str());
  if (!f.json.empty()) mmvo::WriteTextFile(f.json, result.Json().dump(2) + "\n");
  return 0;
}

}  // namespace mmvo_cli
