#include <waymark/io/atomic_file.h>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include <waymark/core/error.h>
#include <waymark/io/temp_folder_test.h>

namespace waymark {
namespace {

int count_entries(const std::filesystem::path& folder) {
  int n = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(folder)) ++n;
  return n;
}

TEST(WriteFileAtomically, WritesNewFile) {
  TempFolder folder;
  const auto path = folder / "camera.yml";
  write_file_atomically(path, std::string_view("a: 1\n\0b", 7));
  EXPECT_EQ(read_all(path), std::string("a: 1\n\0b", 7));
  EXPECT_EQ(count_entries(folder.path()), 1);
}

TEST(WriteFileAtomically, ReplacesExistingFile) {
  TempFolder folder;
  const auto path = folder / "out.txt";
  write_file_atomically(path, "old content that is longer");
  write_file_atomically(path, "new");
  EXPECT_EQ(read_all(path), "new");
  EXPECT_EQ(count_entries(folder.path()), 1);
}

TEST(WriteFileAtomically, TemporaryIsBesideTargetAndKeepsExtension) {
  TempFolder folder;
  const auto path = folder / "calib.result.yml";
  std::filesystem::path seen;
  write_file_atomically(path, [&](const std::filesystem::path& temporary) {
    seen = temporary;
    EXPECT_TRUE(std::filesystem::exists(temporary));
    EXPECT_FALSE(std::filesystem::exists(path));
    std::ofstream(temporary) << "x";
  });
  EXPECT_EQ(seen.parent_path(), folder.path());
  EXPECT_NE(seen, path);
  EXPECT_TRUE(seen.filename().string().ends_with("calib.result.yml")) << seen;
  EXPECT_FALSE(std::filesystem::exists(seen));
  EXPECT_EQ(read_all(path), "x");
}

TEST(WriteFileAtomically, ExceptionKeepsOldFileAndRemovesTemporary) {
  TempFolder folder;
  const auto path = folder / "keep.txt";
  write_file_atomically(path, "good");
  EXPECT_THROW(write_file_atomically(path,
                                     [](const std::filesystem::path& temporary) {
                                       std::ofstream(temporary) << "half of it";
                                       throw std::runtime_error("writer failed");
                                     }),
               std::runtime_error);
  EXPECT_EQ(read_all(path), "good");
  EXPECT_EQ(count_entries(folder.path()), 1);
}

TEST(WriteFileAtomically, ExceptionWithoutOldFileLeavesNothing) {
  TempFolder folder;
  const auto path = folder / "new.txt";
  EXPECT_THROW(write_file_atomically(
                   path, [](const std::filesystem::path&) { throw FormatError("bad value"); }),
               FormatError);
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_EQ(count_entries(folder.path()), 0);
}

TEST(WriteFileAtomically, MissingFolderIsIoErrorNamingThePath) {
  TempFolder folder;
  const auto path = folder / "no" / "such" / "camera.yml";
  try {
    write_file_atomically(path, "x");
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
}

TEST(WriteFileAtomically, UnwritableFolderIsIoError) {
  // /proc refuses new files even to root, so this holds whoever runs the tests.
  EXPECT_THROW(write_file_atomically("/proc/waymark-io-test.txt", "x"), IoError);
}

TEST(WriteFileAtomically, ParentThatIsAFileIsIoError) {
  TempFolder folder;
  write_file_atomically(folder / "plain.txt", "x");
  EXPECT_THROW(write_file_atomically(folder / "plain.txt" / "child.txt", "y"), IoError);
}

TEST(WriteFileAtomically, FolderAsTargetIsIoErrorAndLeavesNoTemporary) {
  TempFolder folder;
  std::filesystem::create_directory(folder / "sub");
  std::filesystem::create_directory(folder / "sub" / "inner");
  EXPECT_THROW(write_file_atomically(folder / "sub", "x"), IoError);
  EXPECT_TRUE(std::filesystem::is_directory(folder / "sub"));
  EXPECT_EQ(count_entries(folder.path()), 1);
}

}  // namespace
}  // namespace waymark
