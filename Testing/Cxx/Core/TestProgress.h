// Progress-callback checks shared by the core tests of the long-running computations.
#pragma once

#include "Progress.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

namespace partaware
{
namespace test
{

/// Checks the progress that `run(progress)` reports: at least three fractions, from 0 to 1 and
/// never going back; then that a callback returning false on its `abortAt`-th call makes the run
/// throw Aborted. Use with ASSERT_NO_FATAL_FAILURE.
template <typename Run>
void ExpectProgressFromZeroToOneAndAbort(Run run, int abortAt)
{
  std::vector<double> fractions;
  run(
    [&](double f)
    {
      fractions.push_back(f);
      return true;
    });
  ASSERT_GE(fractions.size(), 3u);
  EXPECT_EQ(fractions.front(), 0.0);
  EXPECT_EQ(fractions.back(), 1.0);
  EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
  int calls = 0;
  EXPECT_THROW(run([&](double) { return ++calls < abortAt; }), Aborted);
}

} // namespace test
} // namespace partaware
