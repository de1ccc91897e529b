// A folder that appears under its final name only when complete: everything is written into a
// hidden sibling and renamed at Commit(). If the object dies uncommitted (error, exception), the
// partial folder is removed, so no half-written dataset ever carries the final name. A process
// killed outright (SIGKILL, power loss) leaves its partial folder; the next AtomicDirectory of
// the same final name removes those of processes that no longer exist.
#pragma once

#include <filesystem>
#include <vector>

namespace mmvo {

// Removes the staging folders of `final_path` (".NAME.partial-PID" beside it) whose process no
// longer exists; returns those removed.
std::vector<std::filesystem::path> RemoveStaleStaging(const std::filesystem::path& final_path);

class AtomicDirectory {
 public:
  // Throws if the parent folder does not exist. An existing folder under the final name is
  // replaced at Commit() only.
  explicit AtomicDirectory(std::filesystem::path final_path);
  ~AtomicDirectory();
  AtomicDirectory(const AtomicDirectory&) = delete;
  AtomicDirectory& operator=(const AtomicDirectory&) = delete;

  // Where to write while the folder is incomplete.
  const std::filesystem::path& staging() const { return staging_; }
  const std::filesystem::path& final_path() const { return final_; }
  // Moves the staging folder to the final name (replacing what was there).
  void Commit();
  // The staging folders of dead processes the constructor removed (RemoveStaleStaging).
  const std::vector<std::filesystem::path>& stale_removed() const { return stale_removed_; }

 private:
  std::filesystem::path final_;
  std::filesystem::path staging_;
  bool committed_ = false;
  std::vector<std::filesystem::path> stale_removed_;
};

}  // namespace mmvo
