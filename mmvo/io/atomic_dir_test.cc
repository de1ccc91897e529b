#include "mmvo/io/atomic_dir.h"

#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>

namespace mmvo {
namespace {

namespace fs = std::filesystem;

TEST(AtomicDirectory, NothingUnderTheFinalNameUntilCommit) {
  const fs::path final_path = fs::temp_directory_path() / "mmvo_atomic_ok";
  fs::remove_all(final_path);
  {
    AtomicDirectory dir(final_path);
    std::ofstream(dir.staging() / "a.txt") << "x";
    EXPECT_FALSE(fs::exists(final_path));
    dir.Commit();
  }
  EXPECT_TRUE(fs::exists(final_path / "a.txt"));
}

TEST(AtomicDirectory, FailureLeavesNothingAndKeepsTheOldFolder) {
  const fs::path final_path = fs::temp_directory_path() / "mmvo_atomic_fail";
  fs::remove_all(final_path);
  fs::create_directories(final_path);
  std::ofstream(final_path / "old.txt") << "old";
  fs::path staging;
  try {
    AtomicDirectory dir(final_path);
    staging = dir.staging();
    std::ofstream(dir.staging() / "new.txt") << "new";
    throw std::runtime_error("simulated failure");
  } catch (const std::runtime_error&) {
  }
  EXPECT_FALSE(fs::exists(staging));
  EXPECT_TRUE(fs::exists(final_path / "old.txt"));
  EXPECT_FALSE(fs::exists(final_path / "new.txt"));
}

TEST(AtomicDirectory, CommitReplacesAnExistingFolderWhole) {
  const fs::path final_path = fs::temp_directory_path() / "mmvo_atomic_replace";
  fs::remove_all(final_path);
  fs::create_directories(final_path);
  std::ofstream(final_path / "old.txt") << "old";
  fs::path staging;
  {
    AtomicDirectory dir(final_path);
    staging = dir.staging();
    std::ofstream(dir.staging() / "new.txt") << "new";
    dir.Commit();
  }
  EXPECT_TRUE(fs::exists(final_path / "new.txt"));
  EXPECT_FALSE(fs::exists(final_path / "old.txt"));
  EXPECT_FALSE(fs::exists(staging));
}

TEST(AtomicDirectory, MissingParentIsAnError) {
  EXPECT_THROW(AtomicDirectory(fs::temp_directory_path() / "no_such_parent_mmvo" / "x"),
               std::runtime_error);
}

}  // namespace
}  // namespace mmvo
