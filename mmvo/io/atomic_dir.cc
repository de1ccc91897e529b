#include "mmvo/io/atomic_dir.h"

#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <unistd.h>

#include <cerrno>
#include <stdexcept>
#include <string>

namespace mmvo {

namespace fs = std::filesystem;

namespace {

// Whether process `pid` no longer exists (a live one, even another user's, is left alone).
bool ProcessIsGone(long pid) { return kill(pid_t(pid), 0) != 0 && errno == ESRCH; }

// The process id of a staging folder `prefix` + digits, or -1 for any other name.
long StagingPid(const std::string& name, const std::string& prefix) {
  if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) return -1;
  const std::string digits = name.substr(prefix.size());
  if (digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 9) return -1;
  return std::stol(digits);
}

// ".NAME.partial-" of a final path NAME, appended piecewise: g++ 12 warns (-Wrestrict, a known
// false positive) on "." + name + "...".
std::string StagingPrefix(const fs::path& final_path) {
  std::string prefix = ".";
  prefix += final_path.filename().string();
  prefix += ".partial-";
  return prefix;
}

}  // namespace

std::vector<fs::path> RemoveStaleStaging(const fs::path& final_path) {
  const fs::path parent =
      final_path.parent_path().empty() ? fs::path(".") : final_path.parent_path();
  const std::string prefix = StagingPrefix(final_path);
  std::vector<fs::path> removed;
  std::error_code error;
  for (const fs::directory_entry& entry : fs::directory_iterator(parent, error)) {
    const long pid = StagingPid(entry.path().filename().string(), prefix);
    if (pid <= 0 || pid == long(getpid()) || !ProcessIsGone(pid)) continue;
    std::error_code ignored;
    fs::remove_all(entry.path(), ignored);
    if (!fs::exists(entry.path(), ignored)) removed.push_back(entry.path());
  }
  return removed;
}

AtomicDirectory::AtomicDirectory(fs::path final_path) : final_(std::move(final_path)) {
  while (final_.has_filename() == false && final_.has_parent_path()) final_ = final_.parent_path();
  const fs::path parent = final_.parent_path().empty() ? fs::path(".") : final_.parent_path();
  if (!fs::is_directory(parent)) {
    throw std::runtime_error(final_.string() + ": parent folder " + parent.string() +
                             " does not exist");
  }
  staging_ = parent / (StagingPrefix(final_) + std::to_string(getpid()));
  stale_removed_ = RemoveStaleStaging(final_);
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
