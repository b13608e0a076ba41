// PartAware core (Mesh), not installed: the thread count of a parameter struct and the
// chunked parallel loop with progress, and the sequential-Eigen scope, that the modules above
// Mesh share.
#pragma once

#include "Progress.h"

#include <Eigen/Core>

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <type_traits>

namespace partaware
{
namespace internal
{

/// Stack each of OpenMP's worker threads needs for the parallel loops: Embree's packet
/// traversal keeps its stacks on the thread's own (about 100 KB for 16-ray packets), and
/// Eigen's kernels, the C++ library and the dynamic linker's first call of a function take
/// tens of KB more; with a margin.
constexpr std::size_t kWorkerStackBytes = 512 * 1024;

/// The stack size of OpenMP's worker threads that the environment asks for, in bytes:
/// OMP_STACKSIZE, else GOMP_STACKSIZE ("N", "NK", "NM", "NG", "NB"; K when no unit), 0 when
/// neither is set or it does not parse (the threads then get the system's default, megabytes).
std::size_t OpenMPStackSizeFromEnvironment();

/// True when the environment gives OpenMP's worker threads less than kWorkerStackBytes.
bool WorkerStacksTooSmall();

/// The threads a parallel loop runs on, from numberOfThreads as the parameter structs document
/// it (<= 0 means all cores); 1 (the calling thread, whose stack is the process's) when
/// WorkerStacksTooSmall(). Every parallel loop takes its thread count from here. The results
/// do not depend on it; only the time does.
int ThreadCount(int requested);

/// Eigen's own GEMM threading picks blocking sizes from its thread count, which would make the
/// results depend on it; inside this scope every Eigen product runs sequentially and the
/// parallelism is ours (fixed tiles). Restores Eigen's previous thread count on exit. Not
/// meant to run concurrently with other code that calls Eigen::setNbThreads.
class EigenSequentialScope
{
public:
  EigenSequentialScope()
    : Saved(Eigen::nbThreads())
  {
    Eigen::setNbThreads(1);
  }
  ~EigenSequentialScope() { Eigen::setNbThreads(Saved); }
  EigenSequentialScope(const EigenSequentialScope&) = delete;
  EigenSequentialScope& operator=(const EigenSequentialScope&) = delete;

private:
  int Saved;
};

/// Progress is reported (from the calling thread) between this many blocks of chunks (each
/// block ends with an OpenMP barrier, so not many more).
constexpr int kProgressBlocks = 16;

/// Runs body(chunkBegin, chunkEnd, scratch) over [0, count) in chunks of chunkSize on `threads`
/// threads, reporting progress from the calling thread between blocks of chunks (from
/// progressBegin to progressEnd; all chunks are one block when progress is empty). body must
/// only write data owned by its chunk (then the result does not depend on the scheduling).
/// `scratch` is a Scratch of the running thread, default-constructed when the thread enters a
/// block of chunks and destroyed when the block ends: the buffers a chunk needs (rays, hits)
/// are kept there and reused by the thread's next chunks.
/// Unlike thread_local buffers, they are freed when the loop ends, and their memory is the
/// loop's to lose: glibc aborts the process when it cannot register a thread_local's
/// destructor. The first exception thrown by body (std::bad_alloc among them) stops the chunks
/// that have not started when it is caught, and is rethrown here once the running ones end (an
/// exception must not leave an OpenMP region).
template <typename Scratch, typename Body>
void ParallelChunksWithScratch(int count, int chunkSize, int threads,
  const ProgressCallback& progress, double progressBegin, double progressEnd, Body&& body)
{
  static_assert(std::is_nothrow_default_constructible<Scratch>::value,
    "a Scratch is made inside the OpenMP region, where it must not throw");
  const int chunks = (count + chunkSize - 1) / chunkSize;
  // without a progress callback one block: no barriers, and a few chunks still run side by side
  const int blocks = progress ? std::max(1, std::min(kProgressBlocks, chunks)) : 1;
  for (int block = 0; block < blocks; ++block)
  {
    const int first = static_cast<int>(static_cast<long long>(chunks) * block / blocks);
    const int last = static_cast<int>(static_cast<long long>(chunks) * (block + 1) / blocks);
    std::exception_ptr error;
    std::atomic<bool> failed(false);
#pragma omp parallel num_threads(threads)
    {
      Scratch scratch;
#pragma omp for schedule(dynamic, 1)
      for (int chunk = first; chunk < last; ++chunk)
      {
        if (failed.load(std::memory_order_relaxed))
        {
          continue;
        }
        try
        {
          const int begin = chunk * chunkSize;
          body(begin, std::min(count, begin + chunkSize), scratch);
        }
        catch (...)
        {
#pragma omp critical(partaware_parallel_chunks_error)
          if (!failed.exchange(true))
          {
            error = std::current_exception();
          }
        }
      }
    }
    if (error)
    {
      std::rethrow_exception(error);
    }
    ReportProgress(
      progress, progressBegin + (progressEnd - progressBegin) * (block + 1) / double(blocks));
  }
}

/// ParallelChunksWithScratch() for a body(chunkBegin, chunkEnd) that needs no scratch.
template <typename Body>
void ParallelChunks(int count, int chunkSize, int threads, const ProgressCallback& progress,
  double progressBegin, double progressEnd, Body&& body)
{
  struct NoScratch
  {
  };
  ParallelChunksWithScratch<NoScratch>(count, chunkSize, threads, progress, progressBegin,
    progressEnd, [&body](int begin, int end, NoScratch&) { body(begin, end); });
}

} // namespace internal
} // namespace partaware
