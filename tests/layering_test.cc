// The firewall of docs/architecture.md: nothing in mmvo/ includes the simulator, and ground-truth
// paths are named only in mmvo/io and mmvo/eval. Scans the sources, so a violation fails tests.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

namespace {

namespace fs = std::filesystem;

std::vector<std::string> Offences(const std::regex& pattern, bool allow_io_and_eval) {
  std::vector<std::string> offences;
  for (const auto& entry : fs::recursive_directory_iterator("mmvo")) {
    const std::string path = entry.path().string();
    if (!entry.is_regular_file() || !std::regex_search(path, std::regex("\\.(h|cc)$"))) continue;
    if (allow_io_and_eval && (path.rfind("mmvo/io/", 0) == 0 || path.rfind("mmvo/eval/", 0) == 0))
      continue;
    std::ifstream in(entry.path());
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
      if (std::regex_search(line, pattern)) offences.push_back(path + ":" + std::to_string(n));
    }
  }
  return offences;
}

TEST(Layering, PipelineNeverIncludesTheSimulator) {
  ASSERT_TRUE(fs::is_directory("mmvo")) << "run from the repository root";
  const auto offences = Offences(std::regex(R"(#include\s*[<"]([^">]*/)?sim/)"), false);
  EXPECT_TRUE(offences.empty()) << "mmvo/ includes sim/ at " << ::testing::PrintToString(offences);
}

TEST(Layering, GroundTruthIsNamedOnlyInIoAndEval) {
  const auto offences = Offences(std::regex(R"("gt/|instance_0|depth_0|objects\.yaml)"), true);
  EXPECT_TRUE(offences.empty()) << "ground truth named at " << ::testing::PrintToString(offences);
}

}  // namespace
