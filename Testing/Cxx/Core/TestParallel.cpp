// The thread count every parallel loop takes (internal::ThreadCount) and the chunked loop: the
// OpenMP stack size read as libgomp reads it, and loops kept off worker stacks too small for
// them.
#include "Parallel.h"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <new>
#include <string>
#include <thread>
#include <vector>

namespace
{

constexpr const char* kChildVariable = "PARTAWARE_TEST_SMALL_STACK_CHILD";

/// Writes 256 KB of stack: more than a 16 KB worker stack holds (its guard page stops it), less
/// than the main thread's.
int UseStack(int seed)
{
  volatile char buffer[256 * 1024];
  for (std::size_t i = 0; i < sizeof(buffer); i += 4096)
  {
    buffer[i] = static_cast<char>(seed + i);
  }
  int sum = 0;
  for (std::size_t i = 0; i < sizeof(buffer); i += 4096)
  {
    sum += buffer[i];
  }
  return sum;
}

} // namespace

TEST(Parallel, OpenMPStackSizeFromEnvironment)
{
  const struct
  {
    const char* omp;
    const char* gomp;
    std::size_t bytes;
  } cases[] = { { nullptr, nullptr, 0 }, { "16K", nullptr, 16384 }, { "64k", nullptr, 65536 },
    { "2M", nullptr, 2u << 20 }, { " 1 G ", nullptr, 1u << 30 }, { "100", nullptr, 102400 },
    { "300B", nullptr, 300 }, { "junk", nullptr, 0 }, { "-4K", nullptr, 0 },
    { nullptr, "32", 32768 }, { "1M", "32", 1u << 20 } };
  for (const auto& c : cases)
  {
    c.omp ? ::setenv("OMP_STACKSIZE", c.omp, 1) : ::unsetenv("OMP_STACKSIZE");
    c.gomp ? ::setenv("GOMP_STACKSIZE", c.gomp, 1) : ::unsetenv("GOMP_STACKSIZE");
    const std::string what = std::string(c.omp ? c.omp : "-") + " / " + (c.gomp ? c.gomp : "-");
    EXPECT_EQ(partaware::internal::OpenMPStackSizeFromEnvironment(), c.bytes) << what;
    const bool small = c.bytes > 0 && c.bytes < partaware::internal::kWorkerStackBytes;
    EXPECT_EQ(partaware::internal::WorkerStacksTooSmall(), small) << what;
    EXPECT_EQ(partaware::internal::ThreadCount(4), small ? 1 : 4) << what;
    EXPECT_EQ(partaware::internal::ThreadCount(0), small ? 1 : omp_get_max_threads()) << what;
  }
  ::unsetenv("OMP_STACKSIZE");
  ::unsetenv("GOMP_STACKSIZE");
}

// Run in a child whose OpenMP reads OMP_STACKSIZE=16K at start: a loop whose body needs 256 KB
// of stack completes, on the calling thread, with the sums of a run on ample stacks. Without
// the stack rule in ThreadCount the workers overflow their 16 KB and the child dies of SIGSEGV.
TEST(Parallel, LoopsStayOffSmallWorkerStacks)
{
  if (std::getenv(kChildVariable))
  {
    const int count = 64;
    std::vector<int> sums(count, 0);
    partaware::internal::ParallelChunks(count, 1, partaware::internal::ThreadCount(2),
      partaware::ProgressCallback(), 0.0, 1.0, [&](int begin, int end) {
        for (int i = begin; i < end; ++i)
        {
          sums[i] = UseStack(i);
        }
      });
    std::vector<int> sequential(count);
    for (int i = 0; i < count; ++i)
    {
      sequential[i] = UseStack(i);
    }
    std::_Exit(sums == sequential ? 0 : 3);
  }
  const pid_t child = ::fork();
  ASSERT_GE(child, 0) << std::strerror(errno);
  if (child == 0)
  {
    ::setenv("OMP_STACKSIZE", "16K", 1);
    ::setenv(kChildVariable, "1", 1);
    ::execl("/proc/self/exe", "/proc/self/exe",
      "--gtest_filter=Parallel.LoopsStayOffSmallWorkerStacks", static_cast<char*>(nullptr));
    std::_Exit(127);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_FALSE(WIFSIGNALED(status)) << "the child died of signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 0) << "3: the sums differ from a sequential run";
}

namespace
{

/// A scratch that counts its live instances and remembers the thread that first used it.
struct CountedScratch
{
  static std::atomic<int> live;
  int owner = -1;
  std::vector<int> buffer;
  CountedScratch() noexcept { ++live; }
  ~CountedScratch() { --live; }
};
std::atomic<int> CountedScratch::live{ 0 };

} // namespace

TEST(Parallel, ScratchBelongsToOneThreadAndEndsWithTheLoop)
{
  const int count = 1000;
  std::vector<int> sums(count, 0);
  std::atomic<int> shared{ 0 };
  std::atomic<int> liveInside{ 0 };
  partaware::internal::ParallelChunksWithScratch<CountedScratch>(count, 7, 2,
    partaware::ProgressCallback(), 0.0, 1.0, [&](int begin, int end, CountedScratch& scratch) {
      if (scratch.owner == -1)
      {
        scratch.owner = omp_get_thread_num();
      }
      else if (scratch.owner != omp_get_thread_num())
      {
        ++shared;
      }
      liveInside = std::max(liveInside.load(), CountedScratch::live.load());
      scratch.buffer.assign(static_cast<std::size_t>(end - begin), 0);
      for (int i = begin; i < end; ++i)
      {
        scratch.buffer[i - begin] = i * i;
      }
      for (int i = begin; i < end; ++i)
      {
        sums[i] = scratch.buffer[i - begin] + 1;
      }
    });
  EXPECT_EQ(shared.load(), 0) << "a scratch was used by two threads";
  EXPECT_GE(liveInside.load(), 1);
  EXPECT_LE(liveInside.load(), 2) << "one scratch per thread at a time";
  EXPECT_EQ(CountedScratch::live.load(), 0) << "a scratch outlived the loop";
  for (int i = 0; i < count; ++i)
  {
    ASSERT_EQ(sums[i], i * i + 1) << i;
  }
}

TEST(Parallel, FirstExceptionOfABodyIsRethrownAndStopsTheLoop)
{
  // The chunks that start after the exception is caught are skipped. Each other chunk takes a
  // millisecond, so that the second thread cannot run the remaining 996 in the microseconds the
  // throw takes to be caught (unless that thread is held up for a second).
  std::atomic<int> ran{ 0 };
  EXPECT_THROW(partaware::internal::ParallelChunks(1000, 1, 2, partaware::ProgressCallback(), 0.0,
                 1.0,
                 [&](int begin, int) {
                   ++ran;
                   if (begin == 3)
                   {
                     throw std::bad_alloc();
                   }
                   std::this_thread::sleep_for(std::chrono::milliseconds(1));
                 }),
    std::bad_alloc);
  EXPECT_LT(ran.load(), 500) << "the chunks after the exception ran";
}
