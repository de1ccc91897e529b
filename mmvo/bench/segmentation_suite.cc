#include "mmvo/bench/segmentation_suite.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <stdexcept>

#include "mmvo/io/check_options.h"

namespace mmvo {
namespace {

void Emit(const SegmentationSuiteCallbacks& callbacks, const std::string& text) {
  if (callbacks.text) callbacks.text(text);
}

std::string CaseLine(const std::string& method, const CaseScore& c) {
  char line[256];
  std::snprintf(line, sizeof(line), "%-18s %-36s %7.2f %% wrong  %d/%d motions  %7.2f ms\n",
                method.c_str(), c.name.c_str(), c.misclassification, c.found_motions,
                c.true_motions, c.ms);
  return line;
}

std::vector<MethodScore> ScoreSet(const std::string& set,
                                  const std::vector<SegmentationCase>& cases,
                                  const SegmentationSuiteOptions& o,
                                  const SegmentationSuiteCallbacks& callbacks) {
  std::vector<MethodScore> scores;
  for (const std::string& name : o.methods) {
    const std::string task = "bench segmentation " + set + " " + name;
    scores.push_back(ScoreMethod(*MakeSegmenter(name), cases, [&](int done, int total) {
      if (callbacks.progress) callbacks.progress(task, "cases", done, total);
    }));
    if (!o.per_case) continue;
    std::string lines;
    for (const CaseScore& c : scores.back().per_case) lines += CaseLine(name, c);
    Emit(callbacks, lines);
  }
  return scores;
}

// The case sets by name: "synthetic", then "rendered:<folder>" per dataset.
std::map<std::string, std::vector<SegmentationCase>> CaseSets(
    const SegmentationSuiteOptions& o, const SegmentationSuiteCallbacks& callbacks) {
  std::map<std::string, std::vector<SegmentationCase>> sets;
  sets["synthetic"] = SyntheticSegmentationCases(o.seeds, o.noise);
  for (const std::filesystem::path& dataset : o.datasets) {
    const std::string task = "key-frame pairs of " + dataset.string();
    sets["rendered:" + dataset.filename().string()] =
        KeyframePairCases(dataset, o.pairs, [&](int done, int total) {
          if (callbacks.progress) callbacks.progress(task, "pairs", done, total);
        });
  }
  return sets;
}

}  // namespace

std::string SegmentationSuiteOptions::Check() const {
  if (methods.empty()) return "methods: at least one method expected";
  const std::vector<std::string>& known = SegmenterNames();
  for (const std::string& name : methods) {
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      return "methods: unknown method '" + name + "'";
    }
  }
  if (seeds < 1 || timing_repeats < 1) return "seeds and timing_repeats must be >= 1";
  if (!(noise.depth_at_1m >= 0 && noise.lateral_at_1m >= 0)) return "noise must be >= 0";
  if (std::string e = pairs.Check(); !e.empty()) return "pairs: " + e;
  return "";
}

nlohmann::json RunSegmentationSuite(const SegmentationSuiteOptions& o,
                                    const SegmentationSuiteCallbacks& callbacks) {
  CheckOptions(o, "bench segmentation options");
  const std::map<std::string, std::vector<SegmentationCase>> sets = CaseSets(o, callbacks);
  // Time is measured once per method, on the 1000-point case, and shown in every table.
  std::map<std::string, double> ms;
  for (const std::string& name : o.methods) {
    ms[name] = MillisecondsFor1000Points(*MakeSegmenter(name), o.timing_repeats, o.noise);
  }
  auto timed = [&](std::vector<MethodScore> scores) {
    for (MethodScore& s : scores) s.ms_1000_points = ms[s.method];
    return scores;
  };
  nlohmann::json json;
  std::map<std::string, std::vector<CaseScore>> every_case;  // per method, all sets
  size_t cases_in_all = 0;
  for (const auto& [set, cases] : sets) {
    const std::vector<MethodScore> scores = timed(ScoreSet(set, cases, o, callbacks));
    Emit(callbacks, set + ": " + std::to_string(cases.size()) + " cases\n" +
                        SegmentationBenchmarkTable(scores) + "\n");
    json["sets"][set] = SegmentationBenchmarkJson(scores);
    for (const MethodScore& score : scores) {
      auto& list = every_case[score.method];
      list.insert(list.end(), score.per_case.begin(), score.per_case.end());
    }
    cases_in_all += cases.size();
  }
  // The overall figures come from the sets' per-case scores: nothing is segmented twice.
  std::vector<MethodScore> overall;
  for (const std::string& name : o.methods) overall.push_back(Summarise(name, every_case[name]));
  overall = timed(overall);
  char heading[256];
  std::snprintf(heading, sizeof(heading),
                "all %zu cases (synthetic noise at 1 m: %.4f m along the ray, %.4f m across; ms "
                "on\n1000 synthetic points, one thread)\n",
                cases_in_all, o.noise.depth_at_1m, o.noise.lateral_at_1m);
  Emit(callbacks, heading + SegmentationBenchmarkTable(overall));
  const nlohmann::json figures = SegmentationBenchmarkJson(overall);
  json["methods"] = figures["methods"];
  json["units"] = figures["units"];
  return json;
}

}  // namespace mmvo
