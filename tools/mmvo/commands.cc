#include "tools/mmvo/commands.h"

#include <cstdio>
#include <fstream>
#include <functional>
#include <map>
#include <optional>

#include "mmvo/eval/evaluate.h"
#include "mmvo/eval/paper_table.h"
#include "mmvo/eval/report.h"
#include "mmvo/io/text_file.h"
#include "sim/dataset/render_bench.h"
#include "sim/dataset/simulate.h"
#include "sim/physics/traffic.h"
#include "sim/scenario/scenario_yaml.h"
#include "sim/source/frame_source.h"
#include "tools/mmvo/check_command.h"
#include "tools/mmvo/generate_command.h"
#include "tools/mmvo/progress.h"
#include "tools/mmvo/run_commands.h"
#include "tools/mmvo/segment_commands.h"

namespace mmvo_cli {
namespace {

struct SimulateFlags {
  std::string scenario;
  std::string output;
  int frames = -1;
  int threads = 0;
  std::optional<uint64_t> seed;
  bool gt_only = false;
  bool overview = false;
};

struct BenchRenderFlags {
  std::string scenario = "scenarios/paper/seq3_l_shaped_one_box.yaml";
  int frames = 30;
  int first_frame = 0;
  int threads = 2;
  std::string json;
};

struct TrafficFlags {
  std::string base;
  std::string output;
  sim::TrafficOptions options;
  std::string name;
};

struct EvalFlags {
  std::string dataset;
  std::string estimate;
  std::string json;
  std::string report;
  std::string objects = "objects";
  mmvo::ApparentMotionOptions detect;
  std::vector<std::string> table;
  std::vector<std::string> paper;
  std::string markdown;
};

}  // namespace

// Flag storage lives as long as the command table (CLI11 binds options to it).
struct CommandTable::Flags {
  SimulateFlags simulate;
  TrafficFlags traffic;
  GenerateFlags generate;
  CheckFlags check;
  BenchRenderFlags bench_render;
  EvalFlags eval;
  RunFlags run;
  BenchRunFlags bench_run;
  SegmentFlags segment;
  BenchSegmentationFlags bench_segmentation;
};

namespace {

int RunSimulate(const SimulateFlags& f) {
  const sim::Scenario scenario = sim::LoadScenario(f.scenario);
  sim::SimulateOptions options;
  options.max_frames = f.frames;
  options.threads = f.threads;
  options.seed = f.seed;
  options.gt_only = f.gt_only;
  options.overview = f.overview;
  Progress progress("simulate " + scenario.name);
  options.progress = [&](int done, int total) { progress.Update(done, total); };
  const auto start = std::chrono::steady_clock::now();
  const sim::SimulateSummary summary = sim::Simulate(scenario, f.output, options);
  progress.Finish();
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("wrote %s: %d frames over %.2f s, robot path %.2f m, %.1f s wall (%.1f frames/s)\n",
              f.output.c_str(), summary.frames, summary.duration_s, summary.path_length_m, wall,
              summary.frames / wall);
  return 0;
}

int RunEval(const EvalFlags& f) {
  if (!f.paper.empty()) {
    const mmvo::PaperTable table =
        mmvo::MakePaperTable(std::vector<std::filesystem::path>(f.paper.begin(), f.paper.end()));
    std::printf("%s", table.markdown.c_str());
    if (!f.markdown.empty()) mmvo::WriteTextFile(f.markdown, table.markdown);
    if (!f.json.empty()) mmvo::WriteTextFile(f.json, table.json.dump(2) + "\n");
    return 0;
  }
  if (!f.table.empty()) {
    std::vector<std::filesystem::path> runs(f.table.begin(), f.table.end());
    std::printf("%s", mmvo::CombinedTable(runs).c_str());
    return 0;
  }
  if (f.dataset.empty() || f.estimate.empty()) {
    throw std::invalid_argument("mmvo eval needs DATASET and ESTIMATE (or --table RUN...)");
  }
  mmvo::EvaluationOptions options;
  options.objects = f.objects;
  options.detect = f.detect;
  const mmvo::Evaluation evaluation = mmvo::Evaluate(f.dataset, f.estimate, options);
  std::printf("%s", evaluation.Table().c_str());
  if (!f.json.empty()) mmvo::WriteTextFile(f.json, evaluation.Json());
  if (!f.report.empty()) {
    mmvo::WriteReport(evaluation, f.dataset, f.estimate, f.report);
    std::printf("report: %s/index.html\n", f.report.c_str());
  }
  return 0;
}

int RunBenchRender(const BenchRenderFlags& f) {
  sim::RenderBenchOptions options;
  options.frames = f.frames;
  options.first_frame = f.first_frame;
  options.threads = f.threads;
  const sim::RenderBenchResult result = sim::BenchRender(sim::LoadScenario(f.scenario), options);
  std::printf("%s", result.Table().c_str());
  if (!f.json.empty()) mmvo::WriteTextFile(f.json, result.Json());
  return 0;
}

}  // namespace

CommandTable::CommandTable() : flags_(std::make_unique<Flags>()) {}
CommandTable::~CommandTable() = default;

void CommandTable::AddSimulate(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "simulate",
      "Render a scenario into a dataset folder (KITTI-style images, calib.txt, times.txt,\n"
      "poses.txt, lidar scans under lidar/, and exact ground truth under gt/). Written\n"
      "atomically: on failure nothing appears under the output name.");
  SimulateFlags& f = flags_->simulate;
  cmd->add_option("scenario", f.scenario, "scenario YAML file (see docs/scenarios.md)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", f.output, "dataset folder to write (replaced on success)")
      ->required();
  cmd->add_option("--frames", f.frames, "write only the first N frames (default: all)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--threads", f.threads,
                  "worker threads (default 0 = all cores); output bytes do not depend on it")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--seed", f.seed, "override the scenario's seed (sensor noise, pixel jitter)");
  cmd->add_flag("--gt-only", f.gt_only,
                "write poses and metadata only, no images or lidar scans (fast, for planning\n"
                "paths)");
  cmd->add_flag("--overview", f.overview,
                "also write overview.png: a bird's-eye picture of the floor plan, the robot's and\n"
                "the movers' paths and their poses at six times (works with --gt-only)");
  runners_.emplace_back(cmd, [&f] { return RunSimulate(f); });
}

namespace {

int RunTraffic(const TrafficFlags& f) {
  const sim::Scenario base = sim::LoadScenario(f.base);
  Progress progress("traffic " + base.name, stderr, "boxes");
  sim::Scenario s = sim::GenerateTraffic(
      base, f.options, [&](int done, int total) { progress.Update(done, total); });
  progress.Finish();
  s.name = f.name.empty() ? base.name + "_traffic_" + std::to_string(f.options.movers) : f.name;
  s.description = std::to_string(f.options.movers) + " traffic boxes (seed " +
                  std::to_string(f.options.seed) + ") added to " + base.name;
  // What Simulate would refuse is refused here: the Bullet sweep and the floor checks.
  sim::FrameSource check(s, /*render=*/false);
  std::string command = "mmvo traffic " + f.base + " --movers " + std::to_string(f.options.movers) +
                        " --seed " + std::to_string(f.options.seed);
  const sim::TrafficOptions defaults;
  if (f.options.clearance_m != defaults.clearance_m) {
    command += " --clearance " + mmvo::FormatShortest(f.options.clearance_m);
  }
  if (f.options.max_speed_mps != defaults.max_speed_mps) {
    command += " --max-speed " + mmvo::FormatShortest(f.options.max_speed_mps);
  }
  if (!f.name.empty()) command += " --name " + f.name;
  const std::string header = "# Written by: " + command + " -o " + f.output + "\n";
  mmvo::WriteTextFile(f.output, header + sim::ScenarioToYaml(s));
  std::printf("wrote %s: %zu movers, collision-free\n", f.output.c_str(), s.movers.size());
  return 0;
}

}  // namespace

void CommandTable::AddTraffic(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "traffic",
      "Add seeded traffic to a scenario: boxes of random sizes and textures that patrol random\n"
      "straight stretches of its corridors at random speeds, placed one by one so that none\n"
      "comes within --clearance of a wall, the robot or another box; writes the resolved\n"
      "scenario, checked by the same Bullet sweep as mmvo simulate.");
  TrafficFlags& f = flags_->traffic;
  cmd->add_option("base", f.base, "scenario YAML file to add the boxes to")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", f.output, "scenario YAML file to write")->required();
  cmd->add_option("--movers", f.options.movers, "boxes to add")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--seed", f.options.seed, "seed of sizes, textures, speeds and stretches")
      ->capture_default_str();
  cmd->add_option("--clearance", f.options.clearance_m,
                  "kept between any two bodies and from the walls at every 0.05 s [m]")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--max-speed", f.options.max_speed_mps, "fastest box [m/s] (slowest: 0.2)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--name", f.name, "scenario name (default: BASE-NAME_traffic_N)");
  runners_.emplace_back(cmd, [&f] { return RunTraffic(f); });
}

void CommandTable::AddGenerate(CLI::App& app) {
  CLI::App* cmd = AddGenerateCommand(app, flags_->generate);
  runners_.emplace_back(cmd, [this] { return RunGenerate(flags_->generate); });
}

void CommandTable::AddCheck(CLI::App& app) {
  CLI::App* cmd = AddCheckCommand(app, flags_->check);
  runners_.emplace_back(cmd, [this] { return RunCheck(flags_->check); });
}

void CommandTable::AddEval(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "eval",
      "Compare an estimate folder with a dataset's ground truth and print a Table-I style\n"
      "result: robot (RMSE after aligning the first pose, ATE, RPE, drift), every mover\n"
      "(matched to a label by Hungarian assignment) and the segmentation. See docs/metrics.md.");
  EvalFlags& f = flags_->eval;
  cmd->add_option("dataset", f.dataset, "dataset folder written by mmvo simulate (reads gt/)")
      ->check(CLI::ExistingDirectory);
  cmd->add_option("estimate", f.estimate,
                  "estimate folder (reads cam0.tum, objects/<label>.tum, labels/%06d.txt)")
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--table", f.table,
                  "instead: print one Table-I style table for several runs, each a --json file\n"
                  "or a --report folder")
      ->check(CLI::ExistingPath);
  cmd->add_option("--paper", f.paper,
                  "instead: the paper's Table I from --json files of runs (a sequence in one\n"
                  "mode each), ours beside the paper's figures, as Markdown (docs/table1.md)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--markdown", f.markdown, "with --paper: also write the Markdown to this file");
  cmd->add_option("--json", f.json,
                  "also write the figures to this JSON file: robot.{...}, objects[].{...},\n"
                  "segmentation.{...} (every key is listed in docs/metrics.md); with --paper,\n"
                  "the table's JSON");
  cmd->add_option("--report", f.report,
                  "also write a self-contained HTML page DIR/index.html: the table, a top-down\n"
                  "plot of ground truth and estimate, error over time, labelled left images");
  cmd->add_option("--objects", f.objects,
                  "the estimate's folder of object trajectories to judge, e.g.\n"
                  "object_variants/surface_centroid_online (default: objects)")
      ->capture_default_str();
  cmd->add_option("--detect-window-s", f.detect.window_s,
                  "frames_to_detect counts from the first frame a mover is visible and its\n"
                  "motion over this many seconds moved a corner of its box in the images by\n"
                  "--detect-min-px (docs/metrics.md) [s]")
      ->capture_default_str();
  cmd->add_option("--detect-min-px", f.detect.min_px,
                  "see --detect-window-s: the least change in u, v or disparity [px]")
      ->capture_default_str();
  runners_.emplace_back(cmd, [&f] { return RunEval(f); });
}

void CommandTable::AddBench(CLI::App& app) {
  CLI::App* bench = app.add_subcommand("bench", "Benchmarks (speed figures of the project)");
  bench->require_subcommand(1);
  CLI::App* render = bench->add_subcommand(
      "render",
      "Stereo frames/s and Mrays/s of the renderer at 1 and 4 samples per pixel, beside a raw\n"
      "Embree coherent-ray cast of the same scene and view in the same run; then the lidar's\n"
      "scans/s on one thread (4 scans per frame of --frames).");
  BenchRenderFlags& f = flags_->bench_render;
  render->add_option("scenario", f.scenario, "scenario YAML file")
      ->capture_default_str()
      ->check(CLI::ExistingFile);
  render->add_option("--frames", f.frames, "frames per configuration")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  render->add_option("--first-frame", f.first_frame, "index of the first frame rendered")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  render->add_option("--threads", f.threads, "worker threads")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  render->add_option("--json", f.json,
                     "also write the figures to this JSON file: stereo_fps_1spp, stereo_fps_4spp,\n"
                     "mrays_per_s_1spp, mrays_per_s_4spp, raw_embree_mrays_per_s, ratio (1 spp),\n"
                     "ratio_4spp, lidar_scans_per_s, and width, height, threads, frames");
  runners_.emplace_back(render, [&f] { return RunBenchRender(f); });
  CLI::App* run = AddBenchRunCommand(*bench, flags_->bench_run);
  runners_.emplace_back(run, [this] { return RunBenchRun(flags_->bench_run); });
  CLI::App* segmentation = AddBenchSegmentationCommand(*bench, flags_->bench_segmentation);
  runners_.emplace_back(segmentation,
                        [this] { return RunBenchSegmentation(flags_->bench_segmentation); });
}

void CommandTable::AddRun(CLI::App& app) {
  CLI::App* cmd = AddRunCommand(app, flags_->run);
  runners_.emplace_back(cmd, [this] { return RunRun(flags_->run); });
  CLI::App* segment = AddSegmentCommand(app, flags_->segment);
  runners_.emplace_back(segment, [this] { return RunSegment(flags_->segment); });
}

int CommandTable::RunSelected() const {
  for (const auto& [cmd, run] : runners_) {
    if (cmd->parsed()) return run();
  }
  return 2;
}

}  // namespace mmvo_cli
