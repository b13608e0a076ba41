// The one writer of every output file: all or nothing, the old file kept on failure.
#include "AtomicFile.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace fs = std::filesystem;
using partaware::WriteFileAtomically;

namespace
{

struct TempDir
{
  fs::path path;
  TempDir()
  {
    path = fs::temp_directory_path() /
      ("partaware-atomic-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
        "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  int Entries() const
  {
    int n = 0;
    for (const auto& e : fs::directory_iterator(path))
    {
      (void)e;
      ++n;
    }
    return n;
  }
};

std::string Contents(const fs::path& p)
{
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

} // namespace

TEST(AtomicFile, WritesBytesAndLeavesNoTemporary)
{
  const TempDir dir;
  const fs::path target = dir.path / "a.txt";
  WriteFileAtomically(target.string(), std::string("first\n"));
  EXPECT_EQ(Contents(target), "first\n");
  WriteFileAtomically(target.string(), std::string("second, longer\n"));
  EXPECT_EQ(Contents(target), "second, longer\n");
  WriteFileAtomically(target.string(), std::string());
  EXPECT_EQ(Contents(target), "");
  EXPECT_EQ(dir.Entries(), 1);
}

TEST(AtomicFile, WriterByNameGetsAnEmptyFileInTheSameFolder)
{
  const TempDir dir;
  const fs::path target = dir.path / "b.vtp";
  std::string seen;
  WriteFileAtomically(target.string(), [&](const std::string& temporary) {
    seen = temporary;
    EXPECT_EQ(fs::path(temporary).parent_path(), target.parent_path());
    EXPECT_TRUE(fs::exists(temporary));
    EXPECT_EQ(fs::file_size(temporary), 0u);
    std::ofstream(temporary) << "by name";
  });
  EXPECT_EQ(Contents(target), "by name");
  EXPECT_FALSE(fs::exists(seen));
  EXPECT_EQ(dir.Entries(), 1);
}

TEST(AtomicFile, FailureKeepsTheOldFileAndRemovesTheTemporary)
{
  const TempDir dir;
  const fs::path target = dir.path / "c.txt";
  WriteFileAtomically(target.string(), std::string("old"));
  // the writer fails: its exception propagates as it is
  EXPECT_THROW(WriteFileAtomically(target.string(),
                 [](const std::string& temporary) {
                   std::ofstream(temporary) << "half";
                   throw std::invalid_argument("writer failed");
                 }),
    std::invalid_argument);
  EXPECT_EQ(Contents(target), "old");
  EXPECT_EQ(dir.Entries(), 1);
  // the rename fails (the target is a folder): the folder stays, nothing else is left
  const fs::path folder = dir.path / "taken";
  fs::create_directory(folder);
  EXPECT_THROW(WriteFileAtomically(folder.string(), std::string("x")), std::runtime_error);
  EXPECT_TRUE(fs::is_directory(folder));
  EXPECT_EQ(dir.Entries(), 2);
  // a missing folder: an error naming the path
  try
  {
    WriteFileAtomically((dir.path / "missing" / "d.txt").string(), std::string("x"));
    FAIL() << "writing into a missing folder must throw";
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_NE(std::string(e.what()).find("missing"), std::string::npos) << e.what();
  }
}
