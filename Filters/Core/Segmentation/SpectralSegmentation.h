// PartAware core: spectral mesh segmentation (Liu & Zhang 2004, as used in paper §5.1) on the
// distances of any dual-graph metric: landmark distances (Landmarks.h), spectral embedding
// (SpectralEmbedding.h), k-means (KMeans.h), boundary refinement and island merging
// (SegmentationPostProcessing.h). VTK-free.
#pragma once

#include "DualGraph.h"
#include "Mesh.h"
#include "Progress.h"
#include "SegmentationPostProcessing.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace partaware
{

/// Parameters of SpectralSegmentation(): numberOfParts 0 = automatic, k in [2, maxParts], from
/// the strength of the boundaries (PartHierarchy.h); numberOfLandmarks is the Nyström sample
/// size s (with #F <= s every face is a landmark and the dense affinity is decomposed exactly,
/// O(#F³): meant for small meshes). The method's internal constants (kernel width, k-means
/// restarts, refinement band, boundary score) are chosen on the benchmark; see
/// docs/results-segmentation.md.
struct SpectralSegmentationParameters : SegmentationParameters
{
};

/// Number of parts from the eigengap: the k in [2, maxParts] with the largest gap
/// λ_k − λ_{k+1} (1-based, decreasing eigenvalues; ties: the smaller k). Needs maxParts + 1
/// eigenvalues (fewer: the range is cut to what is there, minimum result 1).
int EigengapNumberOfParts(const Eigen::VectorXd& eigenvalues, int maxParts);

/// Result of SpectralSegmentation().
struct SpectralSegmentationResult
{
  /// part id of every face in [0, numberOfParts); every part is edge-connected
  std::vector<int> labels;
  /// parts found: clusterCount whenever the mesh can hold that many edge-connected parts
  int numberOfParts = 0;
  /// k given, or chosen from the boundary scores and part walls
  int clusterCount = 0;
  /// leading eigenvalues of the normalised affinity (maxParts + 1 of them, or fewer)
  Eigen::VectorXd eigenvalues;
  std::vector<int> landmarks;
  double sigma = 0.0;
  bool exact = false;
  /// faces made movable for the boundary cut, and those whose label the cut changed
  int fuzzyFaces = 0;
  int refinedFaces = 0;
  /// faces of degenerate (too small) k-means clusters, set aside and re-assigned to the
  /// nearest centre of a re-run without them
  int outlierFaces = 0;
  /// empty when numberOfParts == clusterCount, else why the mesh cannot hold clusterCount parts
  std::string partsShortfall;
};

/// Spectral segmentation of a mesh from the distances of the metric given by `weights`
/// (Liu & Zhang 2004; paper §5.1): landmark distances → Gaussian affinity → normalised
/// affinity → leading eigenvectors (Nyström) → row-normalised embedding (Ng, Jordan, Weiss)
/// → k-means over-segmentation with a minimum-cut refinement of the ambiguous boundaries →
/// merges, splits and swaps scored by boundary strength to exactly k edge-connected parts,
/// then a snap of every cut to the concave crease next to it (SegmentSpectralEmbedding,
/// PartHierarchy.h). Extra cuts go where the metric shows a part wall (a rim, a cap, a base, a
/// neck, the join of a handle), not lengthwise through a smooth body. With
/// numberOfParts = 0, k is the larger of the count the same boundary scores give and the
/// count whose parts all meet at a thickness change or a concave crease (PartHierarchy.h); the
/// result is then the segmentation into that many parts.
/// Exactly k parts whenever the mesh has at least k faces and at most k connected components;
/// otherwise partsShortfall says why.
/// @param geometry face areas (island merging, boundary scores) and normals/centroids (cut
///        capacities)
/// @pre weights.size() == graph.NumberOfEdges(), weights finite and >= 0;
///      geometry of graph.numberOfFaces >= 1 faces; numberOfParts in [0, #F], maxParts >= 2,
///      numberOfLandmarks >= 1 (std::invalid_argument).
/// @param shapeDiameters the shape diameter of every face (ReferencePoints::diameters) for the
///        automatic k's thickness changes; empty: concave creases only. Faces with a diameter
///        that is not finite and positive are left out. Unused with numberOfParts > 0.
/// Progress: landmarks 0–0.6, embedding –0.8, parts –1.
SpectralSegmentationResult SpectralSegmentation(const DualGraph& graph,
  const FaceGeometry& geometry, const Eigen::VectorXd& weights,
  const SpectralSegmentationParameters& params = SpectralSegmentationParameters(),
  const ProgressCallback& progress = nullptr,
  const Eigen::VectorXd& shapeDiameters = Eigen::VectorXd());

} // namespace partaware
