// The metric part of the tool's pipelines: reading the metric options and chaining
// vtkPartAwareReferencePoints -> vtkPartAwareVolumetricShapeImage in front of the filters that
// need them.
#pragma once

#include "PartAwareCommands.h"
#include "PartAwareRender.h"

#include "Mesh.h"
#include "PartAwareMetric.h"
#include "VsiWeights.h"

#include <vtkSmartPointer.h>

#include <set>
#include <string>
#include <vector>

class vtkAlgorithmOutput;
class vtkPartAwareMetricFilter;
class vtkPolyData;
#include "vtkPartAwareReferencePoints.h"
#include "vtkPartAwareVolumetricShapeImage.h"
#include <vtkTrivialProducer.h>

namespace partaware
{
namespace tool
{

struct MetricSettings
{
  MetricWeights weights;
  std::string name = "part-aware"; ///< preset name or "custom"
  int threads = 0;
  int backend = 0;
  int rays = 31;
  int smoothing = 20;
  int directions = 100;
  double subset = 0.0;
  int vsiWeighting = 3; ///< 0 per-edge Gaussian, 1 global Gaussian, 2 none, 3 clipped (default)
  int vsiMedian = VsiWeightParameters().medianRings;   ///< --vsi-median
  double vsiClipSlope = VsiWeightParameters().clipSlope; ///< --vsi-clip-slope
};

/// Hands the VSI weighting of `settings` to a metric filter (VsiWeighting, VsiMedianPasses,
/// VsiClipSlope).
void ApplyVsiWeighting(vtkPartAwareMetricFilter* filter, const MetricSettings& settings);

/// Help text of the metric options (shared by distance, segment, ...).
std::string MetricOptionsHelp(const std::string& defaultMetric = "part-aware");
void AddMetricOptions(std::set<std::string>& valued);
MetricSettings ParseMetricOptions(const Arguments& args, const std::string& defaultMetric = "part-aware");
/// The ray-casting and VSI part of the metric options (--threads --backend --rays --smoothing
/// --directions --vsi-weighting --vsi-subset), for commands that choose the weights themselves.
std::string RayCastingOptionsHelp(const std::string& defaultVsiWeighting = "clipped");
void AddRayCastingOptions(std::set<std::string>& valued);
void ParseRayCastingOptions(const Arguments& args, MetricSettings& settings,
  const char* defaultVsiWeighting = "clipped");
RenderOptions ParseRenderOptions(const Arguments& args);
int ParseBackend(const std::string& name);

/// Source of the mesh with the arrays the metric needs.
class MetricPipeline
{
public:
  MetricPipeline(vtkPolyData* input, const MetricSettings& settings, PipelineMonitor& monitor);
  ~MetricPipeline();
  vtkAlgorithmOutput* Output();
  vtkPartAwareReferencePoints* ReferencePoints() { return this->Refs; }

private:
  vtkSmartPointer<vtkTrivialProducer> Producer;
  vtkSmartPointer<vtkPartAwareReferencePoints> Refs;
  vtkSmartPointer<vtkPartAwareVolumetricShapeImage> Vsi;
};

/// Points at the centroids of the given faces (for source dots in pictures).
vtkSmartPointer<vtkPolyData> FaceCentroids(vtkPolyData* mesh, const std::vector<int>& faces);

/// The cell whose centroid is nearest to `point` (-1 for a mesh without cells).
int NearestFace(vtkPolyData* mesh, const double point[3]);

/// The triangle mesh of `pd` for `info` (no validation, so broken meshes can be reported);
/// returns the number of cells that were not triangles (triangulated).
int ToTriangleMeshForInfo(vtkPolyData* pd, TriangleMesh& mesh);

} // namespace tool
} // namespace partaware
