// A test subclass of a metric filter that exposes how often its cached graph was rebuilt.
#pragma once

#include "PartAwareGraphCache.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkPolyData.h>

namespace partaware
{
namespace test
{

/// `Filter` (a vtkPartAwareMetricFilter subclass) that keeps a pointer to its graph cache after
/// each successful update; Builds() counts the cache's rebuilds (all zero before an update).
template <class Filter>
class CacheWatcher : public Filter
{
public:
  static CacheWatcher* New()
  {
    auto* object = new CacheWatcher;
    object->InitializeObjectBase();
    return object;
  }
  vtk::GraphCache::BuildCounts Builds() const
  {
    return this->Cache ? this->Cache->Builds() : vtk::GraphCache::BuildCounts();
  }

protected:
  int RequestData(
    vtkInformation* request, vtkInformationVector** in, vtkInformationVector* out) override
  {
    const int ok = Filter::RequestData(request, in, out);
    if (ok)
    {
      // up to date after the filter's own update: a cache hit that only returns the cache
      this->Cache = this->UpdateMetricGraph(vtkPolyData::GetData(in[0]));
    }
    return ok;
  }

private:
  vtk::GraphCache* Cache = nullptr;
};

} // namespace test
} // namespace partaware
