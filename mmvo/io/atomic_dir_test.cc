#include "mmvo/io/atomic_dir.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <stdexcept>

#include "mmvo/io/text_file.h"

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

// The id of a process that has exited (and been reaped): a child that exits at once.
pid_t DeadPid() {
  const pid_t child = fork();
  if (child == 0) _exit(0);
  waitpid(child, nullptr, 0);
  return child;
}

TEST(AtomicDirectory, TheStagingOfADeadProcessIsRemovedAndALiveOnesKept) {
  const fs::path parent = fs::temp_directory_path() / "mmvo_atomic_stale";
  fs::remove_all(parent);
  fs::create_directories(parent);
  const fs::path dead = parent / (".out.partial-" + std::to_string(DeadPid()));
  const fs::path live = parent / (".out.partial-" + std::to_string(getppid()));
  const fs::path other = parent / (".other.partial-" + std::to_string(DeadPid()));
  const fs::path not_a_pid = parent / ".out.partial-12x";
  for (const fs::path& p : {dead, live, other, not_a_pid}) {
    fs::create_directories(p / "images");  // a partly written dataset
    std::ofstream(p / "images" / "000000.png") << "x";
  }
  AtomicDirectory dir(parent / "out");
  EXPECT_EQ(dir.stale_removed(), std::vector<fs::path>{dead});
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_TRUE(fs::exists(live)) << "a live process may still be writing it";
  EXPECT_TRUE(fs::exists(other)) << "another output's";
  EXPECT_TRUE(fs::exists(not_a_pid));
  dir.Commit();
  EXPECT_TRUE(fs::is_directory(parent / "out"));
}

TEST(AtomicDirectory, MissingParentIsAnError) {
  EXPECT_THROW(AtomicDirectory(fs::temp_directory_path() / "no_such_parent_mmvo" / "x"),
               std::runtime_error);
}

TEST(WriteTextFile, WritesAndNamesThePathOnFailure) {
  const auto path = std::filesystem::temp_directory_path() / "mmvo_text_file.txt";
  WriteTextFile(path, "one\ntwo\n");
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(text, "one\ntwo\n");
  try {
    WriteTextFile("/nonexistent/folder/x.txt", "x");
    FAIL() << "expected a throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/folder/x.txt"), std::string::npos);
  }
}

}  // namespace
}  // namespace mmvo
