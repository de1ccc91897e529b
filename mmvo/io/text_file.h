// Writing a whole text file (JSON, YAML, summaries) with the one error every caller wants.
#pragma once

#include <filesystem>
#include <string>

namespace mmvo {

// Writes `text` to `path` (replacing it); throws std::runtime_error naming the path on failure.
void WriteTextFile(const std::filesystem::path& path, const std::string& text);

// The shortest decimal text that reads back to exactly `value` ("0.1", "30", "1.7e-05").
std::string FormatShortest(double value);

}  // namespace mmvo
