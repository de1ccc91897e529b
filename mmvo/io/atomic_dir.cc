#include "mmvo/io/atomic_dir.h"

#include <unistd.h>

#include <stdexcept>
#include <string>

namespace mmvo {

namespace fs = std::filesystem;

AtomicDirectory::AtomicDirectory(fs::path final_path) : final_(std::move(final_path)) {
  while (final_.has_filename() == false && final_.has_parent_path()) final_ = final_.parent_path();
  const fs::path parent = final_.parent_path().empty() ? fs::path(".") : final_.parent_path();
  if (!fs::is_directory(parent)) {
    throw std::runtime_error(final_.string() + ": parent folder " + parent.string() +
                             " does not exist");
  }
  staging_ = parent / ("." + final_.filename().string() + ".partial-" + std::to_string(getpid()));
  fs::remove_all(staging_);
  fs::create_directories(staging_);
}

AtomicDirectory::~AtomicDirectory() {
  if (!committed_) {
    std::error_code ignored;
    fs::remove_all(staging_, ignored);
  }
}

void AtomicDirectory::Commit() {
  if (fs::exists(final_)) {
    const fs::path old = staging_.string() + ".old";
    fs::rename(final_, old);
    fs::rename(staging_, final_);
    fs::remove_all(old);
  } else {
    fs::rename(staging_, final_);
  }
  committed_ = true;
}

}  // namespace mmvo
