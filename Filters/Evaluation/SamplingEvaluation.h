// PartAware::Evaluation: how strongly a sampling concentrates near part boundaries (the claim
// of paper §5.3). VTK-free.
#pragma once

#include "DualGraph.h"

#include <vector>

namespace partaware
{

/// Samples near the cuts of a reference segmentation, against the area there.
struct BoundaryBandScore
{
  int samplesInBand = 0;
  double sampleFraction = 0.0; ///< samples in the band / all samples
  double areaFraction = 0.0;   ///< area of the band's faces / total area
  /// sampleFraction / areaFraction: 1 for samples spread uniformly by area, > 1 when they
  /// concentrate near the cuts. NaN when the band is empty (no cut).
  double concentration = 0.0;
};

/// The faces within dual-graph geodesic distance `bandWidth` (absolute length, e.g. 0.03 times
/// the bounding-box diagonal) of a cut of `labels`: a cut is a dual edge between faces of
/// different labels; both its faces are at distance 0, and distances grow along the geodesic
/// dual-graph weights (GeodesicWeights, unnormalised). Returns one flag per face.
/// @pre labels.size() == graph.numberOfFaces (std::invalid_argument otherwise), bandWidth >= 0.
std::vector<char> BoundaryBand(const TriangleMesh& mesh, const FaceGeometry& geometry,
  const DualGraph& graph, const std::vector<int>& labels, double bandWidth);

/// The score of `samples` (face ids) against the band (BoundaryBand's flags).
BoundaryBandScore ScoreBoundaryBand(const FaceGeometry& geometry, const std::vector<char>& band,
  const std::vector<int>& samples);

} // namespace partaware
