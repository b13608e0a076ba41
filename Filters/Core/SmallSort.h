// PartAware core, private (not installed): sorting the small buckets of a counting sort.
#pragma once

#include <algorithm>

namespace partaware
{
namespace internal
{

/// Sorts [begin, end) by `less`: insertion sort up to 16 elements (the buckets of the
/// vertex- and face-keyed counting sorts hold a handful each), std::sort above. With a `less`
/// that orders by every field, equal elements are identical and the result is the one of
/// std::sort over the whole range.
template <typename T, typename Less>
void SortSmallRange(T* begin, T* end, Less less)
{
  if (end - begin < 2)
  {
    return; // also keeps `begin + 1` from being formed on a null begin (empty vector's data())
  }
  if (end - begin <= 16)
  {
    for (T* i = begin + 1; i < end; ++i)
    {
      const T x = *i;
      T* j = i;
      while (j > begin && less(x, *(j - 1)))
      {
        *j = *(j - 1);
        --j;
      }
      *j = x;
    }
  }
  else
  {
    std::sort(begin, end, less);
  }
}

} // namespace internal
} // namespace partaware
