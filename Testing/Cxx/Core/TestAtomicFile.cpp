// The one writer of every output file: all or nothing, the old file kept on failure.
#include "AtomicFile.h"

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace fs = std::filesystem;
using partaware::OutputFiles;
using partaware::OutputKind;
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

TEST(AtomicFile, FailureKeepsTheOldFileAndRemovesTheTemporary)
{
  const TempDir dir;
  const fs::path target = dir.path / "c.txt";
  WriteFileAtomically(target.string(), std::string("old"));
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

TEST(AtomicFile, OutputsAreCheckedWhenDeclared)
{
  const TempDir dir;
  OutputFiles files({ (dir.path / "in.off").string() });
  std::ofstream(dir.path / "in.off") << "input";
  EXPECT_THROW(files.Declare((dir.path / "missing" / "a.seg").string()), std::runtime_error);
  EXPECT_THROW(files.Declare((dir.path / "in.off").string()), std::runtime_error);
  EXPECT_THROW(files.Declare(dir.path.string()), std::runtime_error);
  EXPECT_THROW(files.Declare("-"), std::runtime_error); // standard output not allowed here
  EXPECT_THROW(files.Declare(""), std::runtime_error);
  EXPECT_EQ(files.Declare((dir.path / "a.seg").string()), OutputKind::File);
  // the same file under another name
  EXPECT_THROW(files.Declare((dir.path / "." / "a.seg").string()), std::runtime_error);
  EXPECT_EQ(Contents(dir.path / "in.off"), "input");
  EXPECT_EQ(dir.Entries(), 1);
}

TEST(AtomicFile, OutputsCommitTogetherOrNotAtAll)
{
  const TempDir dir;
  const fs::path a = dir.path / "a.seg", b = dir.path / "b.vtp";
  WriteFileAtomically(a.string(), std::string("old a"));
  {
    // staged but never committed (a failure later in the command): nothing changes
    OutputFiles files;
    files.Declare(a.string());
    files.Declare(b.string());
    files.Stage(a.string(), "new a");
    EXPECT_EQ(dir.Entries(), 2); // a and a's temporary
    EXPECT_THROW(files.Commit(), std::logic_error); // b is not staged
  }
  EXPECT_EQ(Contents(a), "old a");
  EXPECT_FALSE(fs::exists(b));
  EXPECT_EQ(dir.Entries(), 1);
  OutputFiles files;
  files.Declare(a.string());
  files.Declare(b.string());
  files.Stage(a.string(), "new a");
  files.Stage(b.string(), "new b");
  files.Commit();
  EXPECT_EQ(Contents(a), "new a");
  EXPECT_EQ(Contents(b), "new b");
  EXPECT_EQ(dir.Entries(), 2);
}

TEST(AtomicFile, SymbolicLinksAreWrittenThroughAndStreamsAreNotReplaced)
{
  const TempDir dir;
  const fs::path target = dir.path / "target.seg", link = dir.path / "link.seg";
  WriteFileAtomically(target.string(), std::string("old"));
  fs::create_symlink("target.seg", link);
  WriteFileAtomically(link.string(), std::string("through the link"));
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(Contents(target), "through the link");
  // a dangling link: its target is created
  const fs::path dangling = dir.path / "dangling.seg";
  fs::create_symlink("created.seg", dangling);
  WriteFileAtomically(dangling.string(), std::string("new"));
  EXPECT_TRUE(fs::is_symlink(dangling));
  EXPECT_EQ(Contents(dir.path / "created.seg"), "new");
  // the null device is written to, never replaced
  OutputFiles files;
  EXPECT_EQ(files.Declare("/dev/null"), OutputKind::Stream);
  files.Stage("/dev/null", "discarded");
  files.Commit();
  struct stat info;
  ASSERT_EQ(::stat("/dev/null", &info), 0);
  EXPECT_TRUE(S_ISCHR(info.st_mode));
  // a FIFO gets the bytes; it stays a FIFO
  const fs::path fifo = dir.path / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string received;
  {
    OutputFiles pipe;
    EXPECT_EQ(pipe.Declare(fifo.string()), OutputKind::Stream);
    pipe.Stage(fifo.string(), "through the pipe");
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0)
    {
      pipe.Commit();
      ::_exit(0);
    }
    received = Contents(fifo);
    int status = 0;
    ::waitpid(child, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  }
  EXPECT_EQ(received, "through the pipe");
  EXPECT_TRUE(fs::is_fifo(fifo));
}
