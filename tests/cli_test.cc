// The mmvo command line as a user meets it: bad input exits with status 2, a message naming the
// file, line and key, and writes nothing; --help explains the flags.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "mmvo/io/image.h"

namespace {

namespace fs = std::filesystem;

struct Result {
  int status;
  std::string output;
};

Result RunMmvo(const std::string& arguments) {
  const std::string command = std::string(MMVO_BINARY) + " " + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  std::string output;
  std::array<char, 4096> buffer;
  while (fgets(buffer.data(), buffer.size(), pipe)) output += buffer.data();
  const int status = pclose(pipe);
  return {WEXITSTATUS(status), output};
}

fs::path WriteScenario(const std::string& name, const std::string& text) {
  const fs::path path = fs::temp_directory_path() / name;
  std::ofstream(path) << text;
  return path;
}

const char* kGood =
    "name: cli\nduration_s: 0.2\nfloor_plan:\n  corridors:\n    - name: main\n"
    "      centre_line: [[0, 0], [10, 0]]\nrobot:\n  path: [[2, 0], [8, 0]]\n";

TEST(Cli, SimulateWritesADataset) {
  const fs::path out = fs::temp_directory_path() / "mmvo_cli_ok";
  fs::remove_all(out);
  const Result r = RunMmvo("simulate " + WriteScenario("cli_ok.yaml", kGood).string() + " -o " +
                           out.string() + " --frames 2");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(out / "image_0" / "000001.png"));
}

TEST(Cli, UnknownKeyExitsWithStatus2NamingFileLineAndKey) {
  const std::string text = std::string(kGood) + "  sped_mps: 0.5\n";
  const fs::path out = fs::temp_directory_path() / "mmvo_cli_bad";
  fs::remove_all(out);
  const Result r =
      RunMmvo("simulate " + WriteScenario("cli_bad.yaml", text).string() + " -o " + out.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("cli_bad.yaml:9:3"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("speed_mps"), std::string::npos) << r.output;  // the suggestion
  EXPECT_FALSE(fs::exists(out));
}

TEST(Cli, MoverInsideAWallExitsWithStatus2AndWritesNothing) {
  const std::string text = std::string(kGood) +
                           "movers:\n  - id: 1\n    name: stuck\n    script: {type: rotate, "
                           "centre: [5, 0.9]}\n";
  const fs::path out = fs::temp_directory_path() / "mmvo_cli_wall";
  fs::remove_all(out);
  const Result r =
      RunMmvo("simulate " + WriteScenario("cli_wall.yaml", text).string() + " -o " + out.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("cli_wall.yaml:10:5"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("inside a wall"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(Cli, EvalOfAMalformedEstimateExitsWithStatus2NamingFileAndLine) {
  const fs::path root = fs::temp_directory_path() / "mmvo_cli_eval";
  fs::remove_all(root);
  fs::create_directories(root / "data" / "gt");
  fs::create_directories(root / "est");
  std::ofstream(root / "data" / "gt" / "cam0.tum") << "0 0 0 0 0 0 0 1\n";
  std::ofstream(root / "est" / "cam0.tum") << "0 0 0 0 0 0 0 1\n0.1 1 2\n";
  const Result r = RunMmvo("eval " + (root / "data").string() + " " + (root / "est").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("cam0.tum:2"), std::string::npos) << r.output;
}

TEST(Cli, EvalTableOfSeveralRuns) {
  const fs::path root = fs::temp_directory_path() / "mmvo_cli_table";
  fs::remove_all(root);
  fs::create_directories(root);
  std::ofstream(root / "a.json") << R"({"scenario": "seq_a", "robot": {"rmse_position_m": 0.05,
      "rmse_rotation_deg": 0.4, "failed": false, "distance_m": 31},
      "objects": [{"gt_id": 1, "label": 3, "rmse_position_m": 0.07, "rmse_rotation_deg": 1.5,
                   "failed": false}]})";
  std::ofstream(root / "b.json") << R"({"scenario": "seq_b", "robot": {"failed": true}})";
  const Result r =
      RunMmvo("eval --table " + (root / "a.json").string() + " " + (root / "b.json").string());
  EXPECT_EQ(r.status, 0) << r.output;
  for (const char* text : {"seq_a (31 m)", "0.0500", "Object_1", "0.0700", "seq_b", "FAILED"}) {
    EXPECT_NE(r.output.find(text), std::string::npos) << text << " in\n" << r.output;
  }
  std::ofstream(root / "c.json") << "{}";
  EXPECT_EQ(RunMmvo("eval --table " + (root / "c.json").string()).status, 2);
  EXPECT_EQ(RunMmvo("eval").status, 2) << "neither folders nor --table";
}

TEST(Cli, BadFlagsExitWithStatus2) {
  EXPECT_EQ(RunMmvo("simulate").status, 2);
  EXPECT_EQ(RunMmvo("simulate no_such_file.yaml -o /tmp/x").status, 2);
  EXPECT_EQ(RunMmvo("frobnicate").status, 2);
  EXPECT_EQ(
      RunMmvo("simulate scenarios/paper/seq1_l_shaped_static.yaml -o /tmp/x --frames 0").status, 2);
}

TEST(Cli, HelpExplainsEveryFlag) {
  const Result r = RunMmvo("simulate --help");
  EXPECT_EQ(r.status, 0);
  for (const char* flag :
       {"--output", "--frames", "--threads", "--seed", "--gt-only", "--overview"}) {
    EXPECT_NE(r.output.find(flag), std::string::npos) << flag;
  }
  const Result bench = RunMmvo("bench render --help");
  for (const char* flag : {"--frames", "--threads", "--json"}) {
    EXPECT_NE(bench.output.find(flag), std::string::npos) << flag;
  }
}

TEST(Cli, TrafficWritesACollisionFreeScenarioThatSimulates) {
  const fs::path out = fs::temp_directory_path() / "mmvo_cli_traffic.yaml";
  fs::remove(out);
  const Result r =
      RunMmvo("traffic scenarios/stress/traffic_base.yaml --movers 4 --seed 3 -o " + out.string());
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("4 movers, collision-free"), std::string::npos) << r.output;
  const fs::path data = fs::temp_directory_path() / "mmvo_cli_traffic_data";
  const Result sim =
      RunMmvo("simulate " + out.string() + " -o " + data.string() + " --gt-only --overview");
  EXPECT_EQ(sim.status, 0) << sim.output;
  EXPECT_TRUE(fs::exists(data / "overview.png"));
  const Result full = RunMmvo("traffic scenarios/stress/traffic_base.yaml --movers 5000 -o " +
                              out.string() + "_full");
  EXPECT_EQ(full.status, 1) << full.output;
  EXPECT_NE(full.output.find("no room for box"), std::string::npos) << full.output;
  EXPECT_FALSE(fs::exists(out.string() + "_full"));
  const Result help = RunMmvo("traffic --help");
  for (const char* flag : {"--output", "--movers", "--seed", "--clearance", "--max-speed"}) {
    EXPECT_NE(help.output.find(flag), std::string::npos) << flag;
  }
}

TEST(Cli, GenerateWritesTheSameScenarioForTheSameSeedAndItSimulates) {
  const fs::path out = fs::temp_directory_path() / "mmvo_cli_generate.yaml";
  fs::remove(out);
  const std::string args =
      "generate --shape S --length 22 --movers 3 --mover-kinds "
      "crossing,rotate --seed 4 -o " +
      out.string();
  const Result r = RunMmvo(args);
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(out);
  std::string first_line;
  std::getline(in, first_line);
  EXPECT_EQ(first_line, "# Written by: mmvo " + args);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find("mover 3 (crossing)"), std::string::npos) << text.str();
  const fs::path again = fs::temp_directory_path() / "mmvo_cli_generate_again.yaml";
  ASSERT_EQ(RunMmvo("generate --shape S --length 22 --movers 3 --mover-kinds crossing,rotate "
                    "--seed 4 -o " +
                    again.string())
                .status,
            0);
  std::ifstream a(out), b(again);
  std::stringstream ta, tb;
  ta << a.rdbuf(), tb << b.rdbuf();
  // Byte for byte apart from the output name in the first line.
  EXPECT_EQ(ta.str().substr(ta.str().find('\n')), tb.str().substr(tb.str().find('\n')));
  const fs::path data = fs::temp_directory_path() / "mmvo_cli_generate_data";
  const Result sim = RunMmvo("simulate " + out.string() + " -o " + data.string() + " --gt-only");
  EXPECT_EQ(sim.status, 0) << sim.output;
  // Bad input: status 2 naming what is wrong, nothing written.
  const fs::path bad = fs::temp_directory_path() / "mmvo_cli_generate_bad.yaml";
  fs::remove(bad);
  const Result kind = RunMmvo("generate --mover-kinds walker -o " + bad.string());
  EXPECT_EQ(kind.status, 2) << kind.output;
  EXPECT_NE(kind.output.find("unknown mover kind 'walker'"), std::string::npos) << kind.output;
  const Result shortest = RunMmvo("generate --shape U --length 9 -o " + bad.string());
  EXPECT_EQ(shortest.status, 2) << shortest.output;
  EXPECT_NE(shortest.output.find("length_m"), std::string::npos) << shortest.output;
  // No room: status 1 naming the mover.
  const Result full = RunMmvo(
      "generate --shape straight --length 8 --movers 40 --mover-kinds "
      "rotate -o " +
      bad.string());
  EXPECT_EQ(full.status, 1) << full.output;
  EXPECT_NE(full.output.find("(rotate) found no clear place"), std::string::npos) << full.output;
  EXPECT_FALSE(fs::exists(bad));
  const Result help = RunMmvo("generate --help");
  for (const char* flag : {"--shape", "--length", "--movers", "--mover-kinds", "--seed", "--width",
                           "--max-width", "--clearance", "--name", "--output"}) {
    EXPECT_NE(help.output.find(flag), std::string::npos) << flag;
  }
}

// The gate scenario's first 20 frames with one bound on the robot's error.
fs::path CheckScenario(const std::string& name, const std::string& bound) {
  std::ifstream in("tests/data/scenarios/gate_l_turn_static.yaml");
  std::stringstream text;
  text << in.rdbuf();
  return WriteScenario(name,
                       text.str() + "expect:\n  frames: 20\n  bounds:\n    - " + bound + "\n");
}

TEST(Cli, CheckExitsOneNamingTheBoundJustBelowTheFigureAndZeroJustAbove) {
  const fs::path keep = fs::temp_directory_path() / "mmvo_cli_check_keep";
  fs::remove_all(keep);
  const fs::path loose =
      CheckScenario("mmvo_cli_check.yaml", "{metric: robot.rmse_position_m, max: 1}");
  const fs::path json = fs::temp_directory_path() / "mmvo_cli_check.json";
  const Result first =
      RunMmvo("check " + loose.string() + " --keep " + keep.string() + " --json " + json.string());
  ASSERT_EQ(first.status, 0) << first.output;
  EXPECT_TRUE(fs::exists(keep / "gate_l_turn_static" / "eval.json"));
  std::ifstream in(json);
  std::stringstream text;
  text << in.rdbuf();
  const size_t at = text.str().find("\"value\": ");
  ASSERT_NE(at, std::string::npos) << text.str();
  const double value = std::stod(text.str().substr(at + 9));
  ASSERT_GT(value, 0);
  // Without --keep the frames stream from the renderer into the pipeline: the same figures.
  const fs::path streamed_json = fs::temp_directory_path() / "mmvo_cli_check_streamed.json";
  const Result streamed = RunMmvo("check " + loose.string() + " --json " + streamed_json.string());
  ASSERT_EQ(streamed.status, 0) << streamed.output;
  std::ifstream streamed_in(streamed_json);
  std::stringstream streamed_text;
  streamed_text << streamed_in.rdbuf();
  EXPECT_EQ(streamed_text.str(), text.str()) << "streamed and from-disk figures differ";
  char bound[160];
  std::snprintf(bound, sizeof bound, "{metric: robot.rmse_position_m, max: %.17g}", value * 0.999);
  const Result below =
      RunMmvo("check " + CheckScenario("mmvo_cli_check_below.yaml", bound).string());
  EXPECT_EQ(below.status, 1) << below.output;
  EXPECT_NE(below.output.find("FAIL robot.rmse_position_m"), std::string::npos) << below.output;
  std::snprintf(bound, sizeof bound, "{metric: robot.rmse_position_m, max: %.17g}", value * 1.001);
  const Result above =
      RunMmvo("check " + CheckScenario("mmvo_cli_check_above.yaml", bound).string());
  EXPECT_EQ(above.status, 0) << above.output;
  EXPECT_NE(above.output.find("PASS robot.rmse_position_m"), std::string::npos) << above.output;
  // Bad input: status 2 naming the line.
  const Result unknown =
      RunMmvo("check " +
              CheckScenario("mmvo_cli_check_bad.yaml", "{metric: robot.speed, max: 1}").string());
  EXPECT_EQ(unknown.status, 2) << unknown.output;
  EXPECT_NE(unknown.output.find("metric 'robot.speed' is not a figure"), std::string::npos)
      << unknown.output;
  const Result none = RunMmvo("check tests/data/scenarios/gate_l_turn_static.yaml");
  EXPECT_EQ(none.status, 2) << none.output;
  EXPECT_NE(none.output.find("no expect: block"), std::string::npos) << none.output;
  const Result help = RunMmvo("check --help");
  for (const char* flag : {"--keep", "--json", "--threads"}) {
    EXPECT_NE(help.output.find(flag), std::string::npos) << flag;
  }
}

// A short rendered dataset for the run tests (12 frames of the gate scenario), written once
// per test run by this build (a folder left by an older build may differ in format).
fs::path ShortDataset() {
  const fs::path out = fs::temp_directory_path() / "mmvo_cli_run_dataset";
  static bool written = false;
  if (!written) {
    written = true;
    fs::remove_all(out);
    const Result r = RunMmvo("simulate tests/data/scenarios/gate_l_turn_static.yaml -o " +
                             out.string() + " --frames 12");
    EXPECT_EQ(r.status, 0) << r.output;
  }
  return out;
}

TEST(Cli, RunWritesAnEstimateFolderAndBenchReportsStages) {
  const fs::path dataset = ShortDataset(), estimate = fs::temp_directory_path() / "mmvo_cli_est";
  fs::remove_all(estimate);
  const Result r = RunMmvo("run " + dataset.string() + " -o " + estimate.string());
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream cam0(estimate / "cam0.tum");
  int lines = 0;
  for (std::string line; std::getline(cam0, line);) ++lines;
  EXPECT_EQ(lines, 12);
  EXPECT_TRUE(fs::exists(estimate / "labels" / "000011.txt"));
  std::ifstream run_json(estimate / "run.json");
  const std::string json((std::istreambuf_iterator<char>(run_json)), {});
  for (const char* key : {"\"config\"", "\"ms_per_stage\"", "\"tracking_losses\"", "\"fps\""}) {
    EXPECT_NE(json.find(key), std::string::npos) << key;
  }
  const fs::path bench_json = fs::temp_directory_path() / "mmvo_cli_bench_run.json";
  const Result bench =
      RunMmvo("bench run " + dataset.string() + " --frames 6 --json " + bench_json.string());
  EXPECT_EQ(bench.status, 0) << bench.output;
  std::ifstream bench_in(bench_json);
  const std::string bench_text((std::istreambuf_iterator<char>(bench_in)), {});
  EXPECT_NE(bench_text.find("\"ms_per_stage\""), std::string::npos);
  EXPECT_NE(bench_text.find("\"fps\""), std::string::npos);
  const nlohmann::json bench_figures = nlohmann::json::parse(bench_text);
  EXPECT_GT(bench_figures["peak_rss_mb"].get<double>(), 1) << "a process holds more than 1 MiB";
  EXPECT_GE(bench_figures["objects_tracked"].get<int>(), 0);
  EXPECT_GE(bench_figures["ms_per_object_frame"].get<double>(), 0);
  // Per frame: its processing time (they add up to the frames/s) and the live objects.
  ASSERT_EQ(bench_figures["frame_ms"].size(), 6u);
  ASSERT_EQ(bench_figures["frame_objects"].size(), 6u);
  double total_ms = 0;
  for (const auto& ms : bench_figures["frame_ms"]) total_ms += ms.get<double>();
  EXPECT_NEAR(6 * 1000 / total_ms, bench_figures["fps"].get<double>(),
              1e-6 * bench_figures["fps"].get<double>());
}

TEST(Cli, RunWithABadConfigExitsWithStatus2AndWritesNothing) {
  const fs::path estimate = fs::temp_directory_path() / "mmvo_cli_est_bad";
  fs::remove_all(estimate);
  const fs::path config = WriteScenario("cli_run_bad.yaml", "odometry:\n  keyframe_intervall: 3\n");
  const Result r = RunMmvo("run " + ShortDataset().string() + " -o " + estimate.string() +
                           " --config " + config.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("cli_run_bad.yaml:2:3: key 'odometry.keyframe_intervall'"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(estimate));
}

TEST(Cli, RunOnAFolderWithoutCalibrationExitsWithStatus2) {
  const fs::path folder = fs::temp_directory_path() / "mmvo_cli_run_no_calib";
  fs::remove_all(folder);
  fs::copy(ShortDataset(), folder, fs::copy_options::recursive);
  fs::remove(folder / "calib.txt");
  const Result r = RunMmvo("run " + folder.string() + " -o /tmp/mmvo_cli_est_none");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("calib.txt"), std::string::npos) << r.output;
}

TEST(Cli, RunPrintsItsConfigAndExplainsEveryFlag) {
  const Result config = RunMmvo("run --print-config");
  EXPECT_EQ(config.status, 0);
  EXPECT_NE(config.output.find("keyframe_interval: 5"), std::string::npos) << config.output;
  EXPECT_NE(config.output.find("keyframe_min_matches: 500"), std::string::npos);
  const Result help = RunMmvo("run --help");
  for (const char* flag : {"--output", "--mode", "--config", "--print-config", "--frames"}) {
    EXPECT_NE(help.output.find(flag), std::string::npos) << flag;
  }
  const Result bench = RunMmvo("bench run --help");
  for (const char* flag : {"--mode", "--config", "--frames", "--json"}) {
    EXPECT_NE(bench.output.find(flag), std::string::npos) << flag;
  }
  const Result bad_mode = RunMmvo("run --mode single " + ShortDataset().string() + " -o /tmp/x");
  EXPECT_EQ(bad_mode.status, 2);
  EXPECT_NE(bad_mode.output.find("multi"), std::string::npos) << bad_mode.output;
}

// Two black frames in the middle (a covered lens): the run reports the loss in run.json, keeps
// a pose for every frame and tracks again afterwards.
TEST(Cli, RunRecordsATrackingLossAndCarriesOn) {
  const fs::path folder = fs::temp_directory_path() / "mmvo_cli_run_blind";
  fs::remove_all(folder);
  fs::copy(ShortDataset(), folder, fs::copy_options::recursive);
  for (const char* camera : {"image_0", "image_1"}) {
    for (const char* frame : {"000005.png", "000006.png"}) {
      mmvo::WritePng(folder / camera / frame, mmvo::Image8(672, 376));  // all black
    }
  }
  const fs::path estimate = fs::temp_directory_path() / "mmvo_cli_est_blind";
  fs::remove_all(estimate);
  const Result r = RunMmvo("run " + folder.string() + " -o " + estimate.string());
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream run_json(estimate / "run.json");
  const std::string json((std::istreambuf_iterator<char>(run_json)), {});
  const std::string losses = json.substr(json.find("tracking_losses"));
  EXPECT_NE(losses.find("\"frame\": 5"), std::string::npos) << losses;
  EXPECT_EQ(losses.find("\"frame\"", losses.find("\"frame\"") + 1), std::string::npos)
      << "exactly one loss: the second blank frame restarts without a new report\n"
      << losses;
  std::ifstream cam0(estimate / "cam0.tum");
  int lines = 0;
  for (std::string line; std::getline(cam0, line);) ++lines;
  EXPECT_EQ(lines, 12);
}

TEST(Cli, RunRefusesToReplaceTheDatasetOrAForeignFolder) {
  const fs::path dataset = ShortDataset();
  Result r = RunMmvo("run " + dataset.string() + " -o " + dataset.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("contains the dataset"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(dataset / "calib.txt"));
  const fs::path foreign = fs::temp_directory_path() / "mmvo_cli_foreign";
  fs::create_directories(foreign);
  std::ofstream(foreign / "notes.txt") << "keep me\n";
  r = RunMmvo("run " + dataset.string() + " -o " + foreign.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("is not an estimate folder"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(foreign / "notes.txt"));
}

TEST(Cli, SegmentPrintsALabelPerLineAndTheMotions) {
  std::string text = "# one rigid motion: 0.1 m along z\n";
  for (int i = 0; i < 12; ++i) {
    const double x = i % 4, y = (i / 4) % 3, z = 1 + (i * 7) % 5;
    text += std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(z) + " " +
            std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(z + 0.1) + "\n";
  }
  const fs::path file = WriteScenario("cli_segment.txt", text);
  for (const char* method :
       {"", " --method sequential_ransac", " --method j_linkage", " --method t_linkage"}) {
    const Result r = RunMmvo("segment " + file.string() + method);
    ASSERT_EQ(r.status, 0) << method << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 13) << method << r.output;
    EXPECT_NE(r.output.find("motion 0: 0.000000 0.000000 0.100000"), std::string::npos)
        << method << r.output;
  }
  EXPECT_EQ(RunMmvo("segment " + file.string() + " --method spectral").status, 2);
  const Result bad =
      RunMmvo("segment " + WriteScenario("cli_segment_bad.txt", "1 2 3 4 5 6\n1 2\n").string());
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.output.find("cli_segment_bad.txt:2: only 2 numbers"), std::string::npos)
      << bad.output;
}

TEST(Cli, BenchSegmentationPrintsTheTableAndWritesTheJson) {
  const fs::path json_path = fs::temp_directory_path() / "mmvo_cli_bench_segmentation.json";
  fs::remove(json_path);
  const Result r = RunMmvo(
      "bench segmentation --seeds 1 --timing-repeats 1 --methods permutation "
      "sequential_ransac --json " +
      json_path.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("13 cases"), std::string::npos) << r.output;
  std::ifstream in(json_path);
  const std::string json((std::istreambuf_iterator<char>(in)), {});
  for (const char* key :
       {"\"permutation\"", "\"sequential_ransac\"", "\"mean_misclassification\"",
        "\"worst_misclassification\"", "\"right_count_share\"", "\"ms_1000_points\""}) {
    EXPECT_NE(json.find(key), std::string::npos) << key;
  }
  const Result help = RunMmvo("bench segmentation --help");
  for (const char* flag : {"--methods", "--seeds", "--depth-sigma-at-1m", "--lateral-sigma-at-1m",
                           "--timing-repeats", "--per-case", "--json"}) {
    EXPECT_NE(help.output.find(flag), std::string::npos) << flag;
  }
}

}  // namespace
