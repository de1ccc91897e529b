// A folder that appears under its final name only when complete: everything is written into a
// hidden sibling and renamed at Commit(). If the object dies uncommitted (error, exception), the
// partial folder is removed, so no half-written dataset ever carries the final name.
#pragma once

#include <filesystem>

namespace mmvo {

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

 private:
  std::filesystem::path final_;
  std::filesystem::path staging_;
  bool committed_ = false;
};

}  // namespace mmvo
