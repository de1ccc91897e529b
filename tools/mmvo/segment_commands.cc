#include "tools/mmvo/segment_commands.h"

#include <cmath>
#include <cstdio>

#include "mmvo/bench/segmentation_suite.h"
#include "mmvo/io/text_file.h"
#include "tools/mmvo/progress.h"

namespace mmvo_cli {

CLI::App* AddSegmentCommand(CLI::App& app, SegmentFlags& f) {
  CLI::App* cmd = app.add_subcommand(
      "segment",
      "Motion segmentation of 3D-3D correspondences: reads one per line, `x y z x' y' z'\n"
      "[sigma [sigma_ray]]` (the same point in two frames [m]; sigma the noise of the\n"
      "difference across the viewing ray [m], default 0.01; sigma_ray along it, default\n"
      "sigma; `#` comments allowed) and prints one label per line (-1 = outlier), then one\n"
      "line per motion: `motion K: tx ty tz qx qy qz qw` (to = motion * from).");
  cmd->add_option("file", f.file, "correspondence file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--method", f.method,
                  "permutation (the paper's permutation-preference multi-model fitting),\n"
                  "sequential_ransac, j_linkage or t_linkage (baselines); see\n"
                  "docs/segmentation.md")
      ->capture_default_str()
      ->check(CLI::IsMember(mmvo::SegmenterNames()));
  return cmd;
}

CLI::App* AddBenchSegmentationCommand(CLI::App& bench, BenchSegmentationFlags& f) {
  CLI::App* cmd = bench.add_subcommand(
      "segmentation",
      "Misclassification, share of cases with the right number of motions, and ms per call\n"
      "on 1000 points (one thread) of each segmentation method on seeded synthetic\n"
      "correspondence sets: 1-6 motions, 0-30 % outliers, slightly different motions, a\n"
      "20-point object beside a 1000-point background, an object rotating in place.");
  cmd->add_option("--methods", f.methods, "methods to score")
      ->capture_default_str()
      ->check(CLI::IsMember(mmvo::SegmenterNames()));
  cmd->add_option("--seeds", f.seeds, "variants of every kind of case")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--depth-sigma-at-1m", f.depth_sigma_at_1m,
                  "point noise along the viewing ray at 1 m [m], growing with depth squared\n"
                  "(0.003: 12 cm baseline, f 350 px, 0.13 px disparity noise)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--lateral-sigma-at-1m", f.lateral_sigma_at_1m,
                  "point noise across the ray at 1 m [m], growing with depth (0.0005: 0.18 px\n"
                  "image noise at f 350 px)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--timing-repeats", f.timing_repeats, "calls timed on 1000 points (median)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--dataset", f.datasets,
                  "also score key-frame pairs of this rendered dataset (mmvo simulate output,\n"
                  "e.g. paper sequence V): features by the real stereo front end, matched by\n"
                  "descriptor; gt/ only labels them for scoring (repeatable)")
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--pairs", f.pairs, "key-frame pairs (5 frames apart) per dataset")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--observable-sigmas", f.observable_sigmas,
                  "in key-frame pairs, a mover whose true motion differs from the ground's by\n"
                  "less than this many stated sigmas at its points (median) is scored as ground\n"
                  "(0: every moving box is a motion to find)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--per-case", f.per_case,
                "also print every case: misclassification, motions found and true, ms");
  cmd->add_option("--json", f.json,
                  "also write methods.<name>.{mean_misclassification, worst_misclassification,\n"
                  "worst_case, right_count_share, ms_1000_points, cases} over all cases\n"
                  "(misclassification in percent of points), and the same per set under\n"
                  "sets.synthetic and sets.rendered:<dataset folder name>");
  return cmd;
}

int RunSegment(const SegmentFlags& f) {
  const std::vector<mmvo::Correspondence> correspondences = mmvo::ReadCorrespondences(f.file);
  const mmvo::Segmentation s = mmvo::MakeSegmenter(f.method)->Segment(correspondences);
  for (int label : s.labels) std::printf("%d\n", label);
  for (size_t k = 0; k < s.motions.size(); ++k) {
    const mmvo::Vec3 t = s.motions[k].translation();
    mmvo::Quat q(s.motions[k].linear());
    if (q.w() < 0) q.coeffs() *= -1;
    // Round-off below the printed precision would print as "-0.000000".
    auto clean = [](double v) { return std::abs(v) < 5e-10 ? 0.0 : v; };
    std::printf("motion %zu: %.6f %.6f %.6f %.9f %.9f %.9f %.9f\n", k, clean(t.x()), clean(t.y()),
                clean(t.z()), clean(q.x()), clean(q.y()), clean(q.z()), clean(q.w()));
  }
  return 0;
}

int RunBenchSegmentation(const BenchSegmentationFlags& f) {
  mmvo::SegmentationSuiteOptions options;
  options.methods = f.methods;
  options.seeds = f.seeds;
  options.noise = {f.depth_sigma_at_1m, f.lateral_sigma_at_1m};
  options.timing_repeats = f.timing_repeats;
  options.datasets.assign(f.datasets.begin(), f.datasets.end());
  options.pairs.pairs = f.pairs;
  options.pairs.observable_sigmas = f.observable_sigmas;
  options.per_case = f.per_case;
  TaskProgress progress;
  mmvo::SegmentationSuiteCallbacks callbacks;
  callbacks.progress = [&](const std::string& task, const std::string& unit, int done, int total) {
    progress.Update(task, unit, done, total);
  };
  callbacks.text = [](const std::string& text) {
    std::fputs(text.c_str(), stdout);
    std::fflush(stdout);
  };
  const nlohmann::json json = mmvo::RunSegmentationSuite(options, callbacks);
  if (!f.json.empty()) mmvo::WriteTextFile(f.json, json.dump(2) + "\n");
  return 0;
}

}  // namespace mmvo_cli
