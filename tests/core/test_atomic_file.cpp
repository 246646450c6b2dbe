#include "spinpdr/core/atomic_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "spinpdr/core/errors.h"
#include "test_support.h"

namespace spinpdr::core {
namespace {

namespace fs = std::filesystem;

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t files_in(const std::string& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), {}));
}

TEST(AtomicFile, TheTemporaryNameIsHiddenBesideThePathAndKeepsItsExtension) {
  const auto tmp = fs::path(temp_path_for("/out/run/fig_map.png"));
  EXPECT_EQ(tmp.parent_path(), "/out/run");
  EXPECT_EQ(tmp.extension(), ".png");
  EXPECT_EQ(tmp.filename().string().rfind(".fig_map.tmp-", 0), 0u) << tmp;
  EXPECT_NE(temp_path_for("/out/a.txt"), temp_path_for("/out/b.txt"));
}

TEST(AtomicFile, AWriteReplacesTheFileWhole) {
  test::TempDir dir;
  const std::string path = dir.file("a.txt");
  std::ofstream(path) << "old";
  write_atomically(path, [](const std::string& tmp) { std::ofstream(tmp) << "new"; });
  EXPECT_EQ(read(path), "new");
  EXPECT_EQ(files_in(dir.path().string()), 1u);
}

TEST(AtomicFile, AFailedWriteLeavesTheOldFileAndNoTemporary) {
  test::TempDir dir;
  const std::string path = dir.file("a.txt");
  std::ofstream(path) << "old";
  EXPECT_THROW(write_atomically(path,
                                [&](const std::string& tmp) {
                                  std::ofstream(tmp) << "half";
                                  throw IoError(path, "disk full");
                                }),
               IoError);
  EXPECT_EQ(read(path), "old");
  EXPECT_EQ(files_in(dir.path().string()), 1u);
}

TEST(AtomicFile, AFailedRenameSaysWhyAndRemovesTheTemporary) {
  test::TempDir dir;
  const std::string path = dir.file("taken");
  fs::create_directories(path + "/inside");  // a non-empty folder cannot be renamed over
  try {
    write_atomically(path, [](const std::string& tmp) { std::ofstream(tmp) << "x"; });
    FAIL() << "no error";
  } catch (const IoError& e) {
    EXPECT_EQ(e.path(), path);
    EXPECT_NE(std::string(e.what()).find("cannot be moved into place: "), std::string::npos)
        << e.what();
    EXPECT_EQ(std::string(e.what()).find("Success"), std::string::npos) << e.what();
  }
  EXPECT_EQ(files_in(dir.path().string()), 1u);
}

}  // namespace
}  // namespace spinpdr::core
