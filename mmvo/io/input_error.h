// Bad input data (a missing, malformed or inconsistent file): the message names the file and,
// where it applies, the line. Command-line tools exit with status 2 for it.
#pragma once

#include <stdexcept>

namespace mmvo {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace mmvo
