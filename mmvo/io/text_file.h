// Writing a whole text file (JSON, YAML, summaries) with the one error every caller wants.
#pragma once

#include <filesystem>
#include <string>

namespace mmvo {

// Writes `text` to `path` (replacing it); throws std::runtime_error naming the path on failure.
void WriteTextFile(const std::filesystem::path& path, const std::string& text);

}  // namespace mmvo
