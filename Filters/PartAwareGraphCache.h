// Private glue (not wrapped): the metric graph of a filter's input, cached across updates.
//
// Every filter that measures distances (vtkPartAwareDistance, vtkPartAwareSegmentation,
// vtkPartAwareSampling) holds one. Rebuilds are keyed on what they depend on:
// - the triangle mesh, face geometry, dual graph, geodesic/angular weights: the input's MTime;
// - the VSI / SDF edge weights: the input's MTime, the array names and the VSI outlier rule;
// - the blended graph (Boost CSR + Dijkstra): additionally the four metric weights.
#pragma once

#include "PartAwareMeshAdapter.h"
#include "PartAwareMetric.h"
#include "ShortestPaths.h"
#include "VsiWeights.h"

#include <vtkType.h>

#include <memory>
#include <string>

class vtkPolyData;

namespace partaware
{
namespace vtk
{

class GraphCache
{
public:
  /// Brings the cache up to date for `input` and `weights`. On failure returns false with
  /// `error` set (invalid mesh, invalid weights, a missing VSI/SDF array); `warning` receives a
  /// note for the caller to emit (triangulation, several components), possibly empty.
  bool Update(vtkPolyData* input, const MetricWeights& weights, const std::string& vsiArrayName,
    const std::string& sdfArrayName, const VsiWeightParameters& vsiWeighting, std::string& error,
    std::string& warning);

  const TriangulatedInput& Input() const { return this->Mesh; }
  const FaceGeometry& Geometry() const { return this->Faces; }
  const DualGraph& Graph() const { return this->Dual; }
  const EdgeWeightSet& Terms() const { return this->Weights; }
  const Eigen::VectorXd& BlendedWeights() const { return this->Blended; }
  const ShortestPaths& Paths() const { return *this->Solver; }
  int NumberOfComponents() const { return this->Components; }

private:
  vtkMTimeType InputTime = 0;
  const void* InputPointer = nullptr;
  TriangulatedInput Mesh;
  FaceGeometry Faces;
  DualGraph Dual;
  EdgeWeightSet Weights;
  int Components = 0;
  std::string VsiName, SdfName;
  bool HasVsi = false, HasSdf = false;
  VsiWeightParameters VsiWeighting;
  MetricWeights BlendKey;
  bool HasBlend = false;
  Eigen::VectorXd Blended;
  std::unique_ptr<ShortestPaths> Solver;
};

} // namespace vtk
} // namespace partaware
