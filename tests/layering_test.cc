// The layers of docs/architecture.md, checked on the sources: every module includes only the
// modules its row of the table below allows (so nothing in mmvo/ includes sim/, and the judge
// sees only io and geometry), every library links exactly the project libraries it includes,
// and ground-truth paths are named only where ground truth may be read. A violation fails with
// the file and line.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

// A module (a folder with one library) and the modules its library code may include besides
// itself. Lowest first. Test code of a module (`*_test.cc`, programs that are not library
// sources) may also include the test support named in `test_extra`.
struct Layer {
  std::string module;
  std::vector<std::string> may_include;
  std::vector<std::string> test_extra = {};
};

const std::vector<std::string> kMmvoBase = {"mmvo/geometry", "mmvo/io"};
const std::vector<std::string> kSimTestSupport = {"sim/testing", "sim/source"};

std::vector<std::string> Plus(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

const std::vector<Layer>& Table() {
  static const std::vector<Layer> table = [] {
    const std::vector<std::string> frontend = Plus(kMmvoBase, {"mmvo/frontend"});
    const std::vector<std::string> one_body =
        Plus(frontend, {"mmvo/segmentation", "mmvo/odometry"});
    const std::vector<std::string> tracking = Plus(one_body, {"mmvo/tracking", "mmvo/conversion"});
    const std::vector<std::string> pipeline = Plus(tracking, {"mmvo/pipeline", "mmvo/eval"});
    const std::vector<std::string> scenario = Plus(kMmvoBase, {"sim/texture", "sim/scenario"});
    const std::vector<std::string> world = Plus(scenario, {"sim/motion", "sim/world"});
    const std::vector<std::string> source =
        Plus(world, {"sim/render", "sim/raster", "sim/physics", "sim/source"});
    return std::vector<Layer>{
        // The pipeline's libraries: segmentation and odometry side by side above the frontend.
        {"mmvo/geometry", {}},
        {"mmvo/io", {"mmvo/geometry"}},
        {"mmvo/frontend", kMmvoBase},
        {"mmvo/segmentation", frontend},
        {"mmvo/odometry", frontend},
        {"mmvo/tracking", one_body},
        // One odometry per object label: beside tracking, which it does not need.
        {"mmvo/conversion", one_body},
        {"mmvo/pipeline", tracking},
        // The judge depends on nothing it judges.
        {"mmvo/eval", kMmvoBase},
        // Benchmarks sit above the pipeline and the judge.
        {"mmvo/bench", pipeline},
        // The simulator uses only mmvo/geometry and mmvo/io of mmvo/.
        {"sim/texture", kMmvoBase, kSimTestSupport},
        {"sim/scenario", Plus(kMmvoBase, {"sim/texture"}), kSimTestSupport},
        {"sim/motion", scenario, kSimTestSupport},
        {"sim/world", Plus(scenario, {"sim/motion"}), kSimTestSupport},
        {"sim/render", world, kSimTestSupport},
        {"sim/raster", world, kSimTestSupport},
        {"sim/physics", world, kSimTestSupport},
        {"sim/source", Plus(world, {"sim/render", "sim/raster", "sim/physics"}), {"sim/testing"}},
        {"sim/dataset", source, {"sim/testing"}},
        // The scenario generator: checks what it writes through the frame source.
        {"sim/generate", source, {"sim/dataset"}},
        // Test support: hand-built scenarios for every simulator test.
        {"sim/testing", scenario},
    };
  }();
  return table;
}

bool IsSource(const fs::path& path) {
  return path.extension() == ".cc" || path.extension() == ".h";
}

bool IsTestCode(const fs::path& file, const std::set<std::string>& library_sources) {
  const std::string name = file.filename().string();
  if (name.ends_with("_test.cc")) return true;
  // A .cc that is not a library source is a program (a benchmark, a preview tool).
  return file.extension() == ".cc" && !library_sources.count(name);
}

// The module a project include names ("mmvo/io/image.h" -> "mmvo/io"), or "".
std::string IncludedModule(const std::string& line) {
  static const std::regex include(R"(^\s*#\s*include\s*["<]((mmvo|sim|tools|tests)/[^/">]+)/)");
  std::smatch m;
  return std::regex_search(line, m, include) ? m[1].str() : "";
}

// Library name, .cc sources and project DEPS of a module's CMakeLists.txt (the one
// mmvo_library call; a module without one has an empty name).
struct Library {
  std::string name;
  std::set<std::string> sources;
  std::set<std::string> deps;
};

Library ReadLibrary(const fs::path& cmake_lists) {
  std::ifstream in(cmake_lists);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  Library library;
  static const std::regex call(R"(mmvo_library\(\s*(\w+)([^)]*)\))");
  std::smatch m;
  if (!std::regex_search(text, m, call)) return library;
  library.name = m[1];
  std::istringstream words(m[2].str());
  std::string word, section;
  while (words >> word) {
    if (word == "SOURCES" || word == "DEPS") {
      section = word;
    } else if (section == "SOURCES") {
      library.sources.insert(word);
    } else if (section == "DEPS") {
      library.deps.insert(word);
    }
  }
  return library;
}

// "mmvo/io" -> "mmvo_io".
std::string LibraryNameOf(const std::string& module) {
  std::string name = module;
  std::replace(name.begin(), name.end(), '/', '_');
  return name;
}

struct Findings {
  std::vector<std::string> includes;  // "file:line: includes X; M may include only ..."
  std::vector<std::string> links;     // "M: ... "
  std::vector<std::string> unknown;   // folders with sources that the table does not know
};

std::string Join(const std::vector<std::string>& items) {
  std::string text;
  for (const std::string& item : items) text += (text.empty() ? "" : ", ") + item;
  return text.empty() ? "nothing" : text;
}

void CheckModule(const fs::path& root, const Layer& layer, Findings* findings) {
  const fs::path folder = root / layer.module;
  if (!fs::is_directory(folder)) return;
  const Library library = ReadLibrary(folder / "CMakeLists.txt");
  std::set<std::string> included_by_library;
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (entry.is_regular_file() && IsSource(entry.path())) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  for (const fs::path& file : files) {
    const bool test = IsTestCode(file, library.sources);
    std::vector<std::string> allowed = layer.may_include;
    if (test) allowed = Plus(allowed, layer.test_extra);
    std::ifstream in(file);
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
      const std::string module = IncludedModule(line);
      if (module.empty() || module == layer.module) continue;
      if (std::find(allowed.begin(), allowed.end(), module) == allowed.end()) {
        findings->includes.push_back(fs::relative(file, root).string() + ":" + std::to_string(n) +
                                     ": includes " + module + "; " + layer.module +
                                     (test ? " (test code)" : "") + " may include only " +
                                     Join(allowed));
      }
      // A forbidden include is reported above; the link check then only asks that CMake
      // says the same as the sources.
      if (!test) included_by_library.insert(module);
    }
  }
  if (library.name.empty()) return;
  for (const std::string& module : included_by_library) {
    if (!library.deps.count(LibraryNameOf(module))) {
      findings->links.push_back(layer.module + "/CMakeLists.txt: " + library.name + " includes " +
                                module + " but does not link " + LibraryNameOf(module));
    }
  }
  for (const Layer& other : Table()) {
    const std::string dep = LibraryNameOf(other.module);
    if (library.deps.count(dep) && !included_by_library.count(other.module)) {
      findings->links.push_back(layer.module + "/CMakeLists.txt: " + library.name + " links " +
                                dep + " but includes nothing of " + other.module);
    }
  }
}

Findings CheckTree(const fs::path& root) {
  Findings findings;
  for (const Layer& layer : Table()) CheckModule(root, layer, &findings);
  for (const char* top : {"mmvo", "sim"}) {
    if (!fs::is_directory(root / top)) continue;
    for (const auto& entry : fs::directory_iterator(root / top)) {
      if (!entry.is_directory()) continue;
      const std::string module = fs::relative(entry.path(), root).string();
      const bool known = std::any_of(Table().begin(), Table().end(),
                                     [&](const Layer& l) { return l.module == module; });
      if (!known) findings.unknown.push_back(module);
    }
  }
  std::sort(findings.unknown.begin(), findings.unknown.end());
  return findings;
}

std::string Lines(const std::vector<std::string>& items) {
  std::string text;
  for (const std::string& item : items) text += "\n  " + item;
  return text;
}

TEST(Layering, EveryIncludeIsAllowedByTheTable) {
  ASSERT_TRUE(fs::is_directory("mmvo") && fs::is_directory("sim")) << "run from the repo root";
  const Findings findings = CheckTree(".");
  EXPECT_TRUE(findings.includes.empty())
      << "includes against the layers:" << Lines(findings.includes);
}

TEST(Layering, EveryModuleIsInTheTable) {
  const Findings findings = CheckTree(".");
  EXPECT_TRUE(findings.unknown.empty())
      << "folders the layering table does not know (add a row to tests/layering_test.cc and "
         "docs/architecture.md):"
      << Lines(findings.unknown);
}

TEST(Layering, LibrariesLinkExactlyWhatTheyInclude) {
  const Findings findings = CheckTree(".");
  EXPECT_TRUE(findings.links.empty()) << "CMake links against includes:" << Lines(findings.links);
}

// Names of ground-truth files appear only in the reader of formats (io), the judge (eval) and
// the benchmarks that label their cases with it (bench); the pipeline never names them.
TEST(Layering, GroundTruthIsNamedOnlyInIoEvalAndBench) {
  const std::regex ground_truth(R"("gt/|instance_0|depth_0|objects\.yaml)");
  std::vector<std::string> offences;
  for (const auto& entry : fs::recursive_directory_iterator("mmvo")) {
    const std::string path = entry.path().generic_string();
    if (!entry.is_regular_file() || !IsSource(entry.path())) continue;
    if (path.starts_with("mmvo/io/") || path.starts_with("mmvo/eval/") ||
        path.starts_with("mmvo/bench/")) {
      continue;
    }
    std::ifstream in(entry.path());
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
      if (std::regex_search(line, ground_truth)) offences.push_back(path + ":" + std::to_string(n));
    }
  }
  EXPECT_TRUE(offences.empty()) << "ground truth named at" << Lines(offences);
}

// The checks themselves, on a small tree with planted mistakes: they must be able to fail.
class PlantedTree : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / "mmvo_layering_planted";
    fs::remove_all(root_);
    Write("mmvo/io/CMakeLists.txt", "mmvo_library(mmvo_io SOURCES image.cc DEPS mmvo_geometry)\n");
    Write("mmvo/io/image.cc", "#include \"mmvo/io/image.h\"\n#include \"mmvo/geometry/pose.h\"\n");
    Write("mmvo/eval/CMakeLists.txt",
          "mmvo_library(mmvo_eval\n  SOURCES metrics.cc\n  DEPS mmvo_io mmvo_pipeline)\n");
    Write("mmvo/eval/metrics.cc",
          "#include \"mmvo/eval/metrics.h\"\n\n#include \"mmvo/pipeline/run.h\"\n");
    Write("sim/render/CMakeLists.txt", "mmvo_library(sim_render SOURCES render.cc DEPS mmvo_io)\n");
    Write("sim/render/render.cc", "#include \"mmvo/io/image.h\"\n#include \"sim/world/world.h\"\n");
    Write("sim/render/render_test.cc", "#include \"sim/source/frame_source.h\"\n");
    Write("sim/extra/thing.cc", "\n");
  }
  void TearDown() override { fs::remove_all(root_); }
  void Write(const std::string& path, const std::string& text) {
    fs::create_directories((root_ / path).parent_path());
    std::ofstream(root_ / path) << text;
  }
  fs::path root_;
};

TEST_F(PlantedTree, AWrongIncludeIsReportedWithFileAndLine) {
  const Findings findings = CheckTree(root_);
  ASSERT_EQ(findings.includes.size(), 1u) << Lines(findings.includes);
  EXPECT_EQ(findings.includes[0],
            "mmvo/eval/metrics.cc:3: includes mmvo/pipeline; mmvo/eval may include only "
            "mmvo/geometry, mmvo/io");
}

TEST_F(PlantedTree, LinksMustMatchTheIncludes) {
  const Findings findings = CheckTree(root_);
  const std::vector<std::string> expected = {
      "mmvo/eval/CMakeLists.txt: mmvo_eval links mmvo_io but includes nothing of mmvo/io",
      "sim/render/CMakeLists.txt: sim_render includes sim/world but does not link sim_world"};
  for (const std::string& line : expected) {
    EXPECT_NE(std::find(findings.links.begin(), findings.links.end(), line), findings.links.end())
        << "missing: " << line << "\nfound:" << Lines(findings.links);
  }
  EXPECT_EQ(findings.links.size(), expected.size()) << Lines(findings.links);
}

TEST_F(PlantedTree, AFolderOutsideTheTableIsReported) {
  const Findings findings = CheckTree(root_);
  EXPECT_EQ(findings.unknown, std::vector<std::string>{"sim/extra"});
}

}  // namespace
