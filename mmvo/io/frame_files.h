// Per-frame file names of the dataset and estimate folders: %06d plus an extension
// (docs/formats.md), in one place.
#pragma once

#include <cstdio>
#include <string>

namespace mmvo {

// "000042.png" for FrameFileName(42, ".png").
inline std::string FrameFileName(int frame, const char* extension) {
  char name[32];
  std::snprintf(name, sizeof(name), "%06d%s", frame, extension);
  return name;
}

}  // namespace mmvo
