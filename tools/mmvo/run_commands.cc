#include "tools/mmvo/run_commands.h"

#include <cmath>
#include <cstdio>

#include "mmvo/bench/run_benchmark.h"
#include "mmvo/io/text_file.h"
#include "mmvo/pipeline/sequence_run.h"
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
      "estimate folder: cam0.tum, objects/<label>.tum and object_variants/ (mode multi),\n"
      "labels/%06d.txt, run.json (config, ms per stage, tracking losses). Written atomically:\n"
      "on failure nothing appears under the output name.");
  cmd->add_option("dataset", f.dataset, "stereo folder (for example written by mmvo simulate)")
      ->check(CLI::ExistingDirectory);
  cmd->add_option("-o,--output", f.output, "estimate folder to write (replaced on success)");
  cmd->add_option("--mode", f.mode,
                  "multi: the paper's method, a motion label for every feature (-1 = none), the\n"
                  "robot's odometry on the static world (docs/tracking.md) and one odometry per\n"
                  "mover, written to objects/ in the ground frame (docs/objects.md); classic: one\n"
                  "stereo VO for the whole image, every feature labelled static (the paper's\n"
                  "'traditional' baseline)")
      ->capture_default_str()
      ->check(CLI::IsMember({"multi", "classic"}));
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
      "Frames/s and ms per stage of the pipeline on one thread over a stereo folder;\n"
      "fps counts the processing stages, not reading PNG files (a camera delivers pixels).");
  cmd->add_option("--mode", f.mode, "multi or classic, as mmvo run --mode")
      ->capture_default_str()
      ->check(CLI::IsMember({"multi", "classic"}));
  cmd->add_option("dataset", f.dataset, "stereo folder")->required()->check(CLI::ExistingDirectory);
  cmd->add_option("--config", f.config, "YAML options file, as mmvo run --config")
      ->check(CLI::ExistingFile);
  cmd->add_option("--frames", f.frames, "frames to process from the start")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--json", f.json,
                  "also write the figures to this JSON file: fps, fps_with_reading, ms_per_stage\n"
                  "(read, detect, describe, stereo, match, pnp, pose, keyframe; in multi mode\n"
                  "also label_match, segmentation, vote, association, objects), frames,\n"
                  "objects_tracked, ms_per_object_frame (the objects' odometry per body and\n"
                  "frame it was live in), peak_rss_mb (the process's peak memory), and per\n"
                  "frame frame_ms (its processing time) and frame_objects (the object labels\n"
                  "live after it)");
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
  mmvo::RunRequest request;
  request.mode = mmvo::ParseRunMode(f.mode);
  request.max_frames = f.frames;
  request.progress = [&](int done, int total) { progress.Update(done, total); };
  const mmvo::RunSummary summary = mmvo::RunSequence(sequence, f.output, options, request);
  progress.Finish();
  const double ms = summary.times.ProcessingMs() / std::max(1, summary.frames);
  std::printf("wrote %s: %d frames, %d key frames, %zu tracking losses, %.1f ms/frame (%.1f fps)\n",
              f.output.c_str(), summary.frames, summary.keyframes, summary.losses.size(), ms,
              1000.0 / ms);
  if (summary.mode == mmvo::RunMode::kMulti) {
    // The longest-lived labels; run.json lists them all.
    std::vector<std::pair<int, int>> by_length;
    for (const auto& [label, stats] : summary.labels) {
      by_length.push_back({stats.last_frame - stats.first_frame, label});
    }
    std::sort(by_length.rbegin(), by_length.rend());
    std::string longest;
    for (size_t k = 0; k < by_length.size() && k < 5; ++k) {
      const mmvo::LabelStats& s = summary.labels.at(by_length[k].second);
      longest += (k ? ", " : "") + std::to_string(by_length[k].second) + " (frames " +
                 std::to_string(s.first_frame) + "-" + std::to_string(s.last_frame) + ")";
    }
    std::printf("%zu motion labels, the longest %s; %.1f features per frame without a label\n",
                summary.labels.size(), longest.c_str(), summary.mean_unlabelled);
  }
  return 0;
}

int RunBenchRun(const BenchRunFlags& f) {
  const mmvo::RunBenchmark result = mmvo::BenchmarkRun(
      mmvo::StereoSequence(f.dataset), Options(f.config), mmvo::ParseRunMode(f.mode), f.frames);
  std::printf("%s", result.Table().c_str());
  if (!f.json.empty()) mmvo::WriteTextFile(f.json, result.Json().dump(2) + "\n");
  return 0;
}

}  // namespace mmvo_cli
