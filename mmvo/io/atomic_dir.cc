#include "mmvo/io/atomic_dir.h"

#include <fcntl.h>
#include <stdio.h>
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
    // Swap the new folder and the old one in one step (Linux renameat2), so the final name
    // never goes missing, then delete the old one from the staging name.
    if (renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, final_.c_str(), RENAME_EXCHANGE) != 0) {
      throw std::runtime_error(final_.string() + ": cannot replace the existing folder");
    }
    fs::remove_all(staging_);
  } else {
    fs::rename(staging_, final_);
  }
  committed_ = true;
}

}  // namespace mmvo
