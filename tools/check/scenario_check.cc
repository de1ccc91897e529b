#include "tools/check/scenario_check.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "mmvo/eval/evaluate.h"
#include "mmvo/io/text_file.h"
#include "mmvo/pipeline/run_options.h"
#include "mmvo/pipeline/sequence_run.h"
#include "mmvo/pipeline/stereo_sequence.h"
#include "sim/dataset/simulate.h"
#include "sim/scenario/scenario_yaml.h"
#include "tools/check/rendered_images.h"

namespace mmvo_check {
namespace {

using nlohmann::json;

// Splits "objects[*].rmse_rotation_deg" into its dotted parts.
std::vector<std::string> Parts(const std::string& path) {
  std::vector<std::string> parts;
  size_t start = 0;
  while (true) {
    const size_t dot = path.find('.', start);
    parts.push_back(path.substr(start, dot - start));
    if (dot == std::string::npos) return parts;
    start = dot + 1;
  }
}

[[noreturn]] void Unknown(const sim::MetricBound& bound, const std::string& why) {
  throw std::invalid_argument(bound.where + ": metric '" + bound.metric +
                              "' is not a figure mmvo eval writes (" + why +
                              "; the keys are in docs/metrics.md)");
}

// The figures under `node` that parts[k...] name, with their resolved paths.
// A missed mover (label -1) has no error figures: eval writes zeros for them.
bool NoFigureOfAMissedMover(const json& item, const std::string& key) {
  return item.contains("label") && item.at("label") == -1 && key != "coverage" &&
         key != "coverage_after_detection" && key != "failed" && key != "gt_id" && key != "label";
}

void Resolve(const json& node, const std::vector<std::string>& parts, size_t k,
             const std::string& resolved, const sim::MetricBound& bound,
             std::vector<std::pair<std::string, const json*>>* out) {
  static const json kNoFigure = nullptr;
  if (k == parts.size()) {
    out->emplace_back(resolved, &node);
    return;
  }
  std::string key = parts[k], selector;
  if (const size_t open = key.find('['); open != std::string::npos) {
    if (key.back() != ']') Unknown(bound, "'" + key + "' lacks its closing ']'");
    selector = key.substr(open + 1, key.size() - open - 2);
    key = key.substr(0, open);
  }
  if (!node.is_object() || !node.contains(key)) Unknown(bound, "no key '" + key + "'");
  const json& child = node.at(key);
  const std::string here = resolved + (resolved.empty() ? "" : ".") + key;
  if (selector.empty()) {
    if (child.is_array()) Unknown(bound, "'" + key + "' is a list: give [*] or [ID]");
    Resolve(child, parts, k + 1, here, bound, out);
    return;
  }
  if (!child.is_array()) Unknown(bound, "'" + key + "' is not a list");
  for (const json& item : child) {
    const std::string id = item.contains("gt_id") ? item.at("gt_id").dump() : "";
    if (selector != "*" && selector != id) continue;
    if (k + 2 == parts.size() && item.contains(parts[k + 1]) &&
        NoFigureOfAMissedMover(item, parts[k + 1])) {
      out->emplace_back(here + "[" + id + "]." + parts[k + 1], &kNoFigure);
      continue;
    }
    Resolve(item, parts, k + 1, here + "[" + id + "]", bound, out);
  }
  if (selector != "*" && out->empty()) Unknown(bound, "no mover of id " + selector);
}

// The bound's result for the figure at `path`, before its value is read: none, failed.
BoundResult NoFigureYet(const sim::MetricBound& bound, const std::string& path) {
  BoundResult r;
  r.where = bound.where;
  r.metric = path;
  r.max = bound.max;
  r.min = bound.min;
  return r;
}

}  // namespace

double BoundResult::Margin() const {
  if (!has_value) return -std::numeric_limits<double>::infinity();
  return std::min(max - value, value - min);
}

std::string BoundResult::Line() const {
  char text[320];
  std::string limits;
  if (std::isfinite(max)) limits += "max " + mmvo::FormatShortest(max);
  if (std::isfinite(min))
    limits += std::string(limits.empty() ? "" : ", ") + "min " + mmvo::FormatShortest(min);
  if (!has_value) {
    std::snprintf(text, sizeof text, "FAIL %s: no figure (%s)  [%s]", metric.c_str(),
                  limits.c_str(), where.c_str());
  } else {
    std::snprintf(text, sizeof text, "%s %s = %.6g (%s, margin %.3g)  [%s]",
                  passed ? "PASS" : "FAIL", metric.c_str(), value, limits.c_str(), Margin(),
                  where.c_str());
  }
  return text;
}

std::vector<BoundResult> JudgeBound(const json& evaluation, const sim::MetricBound& bound) {
  std::vector<std::pair<std::string, const json*>> figures;
  Resolve(evaluation, Parts(bound.metric), 0, "", bound, &figures);
  std::vector<BoundResult> results;
  if (figures.empty()) {  // objects[*] of an evaluation without movers: nothing meets it
    results.push_back(NoFigureYet(bound, bound.metric));
  }
  for (const auto& [path, figure] : figures) {
    if (!figure->is_number() && !figure->is_boolean() && !figure->is_null()) {
      Unknown(bound, "'" + path + "' is not a number");
    }
    BoundResult r = NoFigureYet(bound, path);
    r.has_value = !figure->is_null();
    if (r.has_value) {
      r.value = figure->is_boolean() ? double(figure->get<bool>()) : figure->get<double>();
      r.passed = std::isfinite(r.value) && r.value <= r.max && r.value >= r.min;
    }
    results.push_back(r);
  }
  return results;
}

bool CheckResult::Passed() const {
  for (const BoundResult& b : bounds) {
    if (!b.passed) return false;
  }
  return !bounds.empty();
}

json CheckResult::Json() const {
  json j;
  j["scenario"] = scenario;
  j["passed"] = Passed();
  j["bounds"] = json::array();
  for (const BoundResult& b : bounds) {
    json r;
    r["metric"] = b.metric;
    r["where"] = b.where;
    r["value"] = b.has_value ? json(b.value) : json(nullptr);
    if (std::isfinite(b.max)) r["max"] = b.max;
    if (std::isfinite(b.min)) r["min"] = b.min;
    r["passed"] = b.passed;
    j["bounds"].push_back(r);
  }
  return j;
}

CheckResult CheckScenario(const std::filesystem::path& scenario_file, const CheckOptions& o) {
  const sim::Scenario scenario = sim::LoadScenario(scenario_file);
  const sim::Expectations& expect = scenario.expect;
  if (!expect.given) {
    throw std::invalid_argument(scenario_file.string() +
                                ": no expect: block to check (docs/scenarios.md#expectations)");
  }
  mmvo::RunOptions run_options;
  if (!expect.config.empty()) {
    mmvo::LoadRunOptions(scenario_file.parent_path() / expect.config, &run_options);
  }
  const mmvo::RunMode mode = mmvo::ParseRunMode(expect.mode);
  namespace fs = std::filesystem;
  const bool keep = !o.keep.empty();
  const fs::path work =
      keep ? o.keep / scenario.name
           : fs::temp_directory_path() /
                 ("mmvo_check_" + std::to_string(::getpid()) + "_" + scenario.name);
  fs::create_directories(work);
  struct Cleanup {
    fs::path dir;
    bool active;
    ~Cleanup() {
      std::error_code ignored;
      if (active) fs::remove_all(dir, ignored);
    }
  } cleanup{work, !keep};
  sim::SimulateOptions simulate;
  simulate.max_frames = expect.frames > 0 ? expect.frames : -1;
  simulate.threads = o.threads;
  mmvo::RunRequest request;
  request.mode = mode;
  if (o.progress) request.progress = [&](int d, int t) { o.progress("run", d, t); };
  if (keep) {
    // The dataset on disk for inspection, and the run from it as `mmvo run` would.
    if (o.progress) simulate.progress = [&](int d, int t) { o.progress("simulate", d, t); };
    sim::Simulate(scenario, work / "dataset", simulate);
    mmvo::RunSequence(mmvo::StereoSequence(work / "dataset"), work / "estimate", run_options,
                      request);
  } else {
    // Streamed: the ground truth and metadata on disk (no images), the frames straight from
    // the renderer into the pipeline.
    simulate.gt_only = true;
    sim::Simulate(scenario, work / "dataset", simulate);
    RenderedImages images(scenario, work / "dataset", simulate.max_frames, o.threads);
    request.images = &images;
    mmvo::RunSequence(mmvo::StereoSequence(work / "dataset", images.size()), work / "estimate",
                      run_options, request);
  }
  const mmvo::Evaluation evaluation = mmvo::Evaluate(work / "dataset", work / "estimate", {});
  const json figures = json::parse(evaluation.Json());
  if (keep) mmvo::WriteTextFile(work / "eval.json", evaluation.Json());
  CheckResult result;
  result.scenario = scenario_file.string();
  for (const sim::MetricBound& bound : expect.bounds) {
    for (BoundResult& r : JudgeBound(figures, bound)) result.bounds.push_back(std::move(r));
  }
  return result;
}

}  // namespace mmvo_check
