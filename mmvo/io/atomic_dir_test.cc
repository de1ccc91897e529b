#include "mmvo/io/atomic_dir.h"

#include <gtest/gtest.h>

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
