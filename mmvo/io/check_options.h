// Options structs answer Check() with an empty string when valid and with what is wrong
// otherwise; CheckOptions turns a complaint into std::invalid_argument("<what>: <complaint>").
#pragma once

#include <stdexcept>
#include <string>

namespace mmvo {

template <class Options>
void CheckOptions(const Options& options, const std::string& what) {
  if (const std::string e = options.Check(); !e.empty()) {
    throw std::invalid_argument(what + ": " + e);
  }
}

}  // namespace mmvo
