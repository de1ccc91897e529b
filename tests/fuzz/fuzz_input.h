// The common body of the readers' fuzz targets (libFuzzer, tools/fuzz.sh): the input bytes are
// written to a file (the readers take paths, as the tools do) and read. A reader may refuse
// the input only with InputError (naming the file and line); any other exception, a crash, a
// hang or a sanitizer report is a finding.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>

#include "mmvo/io/input_error.h"

namespace mmvo::fuzz {

// A file of this process under the temporary folder, rewritten for every input.
inline const std::filesystem::path& InputPath(const char* name) {
  static const std::filesystem::path path = [name] {
    const std::filesystem::path folder =
        std::filesystem::temp_directory_path() / ("mmvo-fuzz-" + std::to_string(getpid()));
    std::filesystem::create_directories(folder);
    return folder / name;
  }();
  return path;
}

// Writes the input to InputPath(name), then runs read(path); `Refusal` (the reader's documented
// error for bad input, naming the file and line) is an accepted answer.
template <typename Refusal = InputError, typename Read>
int ReadInput(const uint8_t* data, size_t size, const char* name, Read read) {
  const std::filesystem::path& path = InputPath(name);
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
    if (!out) std::abort();  // the fuzzer's own folder is not writable: nothing to test
  }
  try {
    read(path);
  } catch (const Refusal&) {
    // Refused with a message: the contract.
  } catch (const std::exception& e) {
    std::fprintf(stderr, "the reader threw something other than its refusal: %s\n", e.what());
    std::abort();
  }
  return 0;
}

}  // namespace mmvo::fuzz
