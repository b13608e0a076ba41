// PartAware core, private (not installed): the internal constants of the segmentation methods,
// for the benchmark (Testing/Benchmark/BenchSegmentation.cpp) and the tests that vary them.
// The defaults are what the public entry points use; they were chosen on the benchmark, see
// docs/results-segmentation.md.
#pragma once

#include "FuzzySegmentation.h"
#include "SpectralSegmentation.h"

#include <vector>

namespace partaware
{

/// Constants of SpectralSegmentation() that are not user parameters.
struct SpectralSegmentationTuning
{
  /// Refine the cluster boundaries by a minimum cut (RefineBoundariesByMinCut) inside the faces
  /// whose embedding is ambiguous: with d1 <= d2 the distances of a face's embedding to its two
  /// nearest k-means centres, the face is ambiguous when d2 / (d1 + d2) < 0.5 + refineEpsilon
  /// (the two-part membership rule of Katz & Tal 2003 applied to the embedding).
  bool refineBoundaries = true;
  /// σ of the Gaussian affinity = sigmaScale × the mean finite landmark distance. Liu & Zhang
  /// use the mean distance (1), which hardly sees the part walls of the metric.
  double sigmaScale = 0.3;
  /// k-means runs from different k-means++ seeds; the one with the lowest inertia wins
  int kmeansRestarts = 8;
  int kmeansMaxIterations = 100;
  /// seed of the k-means++ initialisations (restart r uses seed + r)
  unsigned seed = 12345;
  double refineEpsilon = 0.2;
  /// η of the cut capacities on convex edges (KT03)
  double convexEta = 0.2;
  /// parts smaller than this fraction of the total area are merged into a neighbour
  double minPartAreaFraction = 0.005;

  // From the k-means clusters to exactly k parts (SegmentSpectralEmbedding, PartHierarchy.h).
  /// Initial k-means clusters K0 = min(ceil(overSegmentation × k), maxKMeansClusters, embedding
  /// dimension); merges of the worst boundaries bring the count back to k.
  double overSegmentation = 1.5;
  int maxKMeansClusters = 40;
  /// Capacity of a dual edge: 1 / (1 + metricStrength × w / median(w)), w the metric's edge
  /// weight (high across part walls: thickness changes, concave creases).
  double metricStrength = 10.0;
  /// Score of a boundary of length L and cut cost C between pieces of areas A1, A2, with
  /// A = min(A1, A2): (C / L) (L / √A)^lengthExponent / (A / A_total)^areaExponent; C / L is
  /// the mean capacity along the boundary. Lower is a better cut.
  double lengthExponent = 0.5;
  double areaExponent = 0.25;
  /// Swap moves at the final k: the worst boundary is merged and the best split applied while
  /// that split scores below (1 − swapMargin) × the merged boundary; at most maxSwaps.
  int maxSwaps = 20;
  double swapMargin = 0.1;
  /// Pieces a scored split may leave, as a fraction of the total area (at most 1 / (2k));
  /// smaller splits only when nothing else can reach k.
  double minSplitAreaFraction = 0.01;
  /// Automatic k (SegmentSpectralEmbedding, PartHierarchy.h), the count from the boundary
  /// scores: the over-segmentation of maxParts is merged while its worst boundary scores above
  /// autoThreshold. The count from the part walls: the segmentations into 3, 4, ... parts
  /// while the weakest wall (WeakestPartWall) is at least autoWallStrength. Both chosen by
  /// split-half on the development set of the PSB (docs/results-segmentation.md).
  double autoThreshold = 0.06;
  double autoWallStrength = 0.25;
  /// Final snap of the cuts (SnapBoundaries, PartHierarchy.h): the faces within snapBand ×
  /// √(area of their part) of a boundary may move, to the minimum cut of Katz & Tal's
  /// capacities; 0 = off.
  double snapBand = 0.1;
  /// Split candidates of a part: the level sets of d_x / (d_x + d_y) for every pair (x, y) of
  /// this many seeds, placed by farthest-point sampling in the part's metric (>= 2). Two seeds
  /// see only cuts across the part's longest axis; more also see a handle, a fin or a cap off
  /// that axis.
  int splitSeeds = 5;
  /// Automatic k: also record the merge scores (PartHierarchyResult::mergeScores).
  bool recordMergeScores = false;
};

/// Constants of FuzzySegmentation() that are not user parameters.
struct FuzzySegmentationTuning
{
  /// η of the cut capacities on convex edges (KT03: 0.1–0.2)
  double convexEta = 0.2;
  /// parts smaller than this fraction of the total area are merged into a neighbour
  double minPartAreaFraction = 0.005;
};

SpectralSegmentationResult SpectralSegmentation(const DualGraph& graph,
  const FaceGeometry& geometry, const Eigen::VectorXd& weights,
  const SpectralSegmentationParameters& params, const SpectralSegmentationTuning& tuning,
  const ProgressCallback& progress = nullptr,
  const Eigen::VectorXd& shapeDiameters = Eigen::VectorXd());

FuzzySegmentationResult FuzzySegmentation(const DualGraph& graph, const FaceGeometry& geometry,
  const Eigen::VectorXd& weights, const FuzzySegmentationParameters& params,
  const FuzzySegmentationTuning& tuning, const ProgressCallback& progress = nullptr);

/// Result of ClusterSpectralEmbedding().
struct EmbeddingClusters
{
  /// cluster of every row in [0, k), -1 for rows whose embedding is zero
  std::vector<int> labels;
  /// rows whose two nearest centres are nearly equidistant (refineEpsilon)
  std::vector<bool> ambiguous;
  /// rows set aside as degenerate clusters and given the nearest centre afterwards
  int outlierFaces = 0;
};

/// k-means on the row-normalised first k columns of `vectors` (the leading eigenvectors; Ng,
/// Jordan, Weiss 2001) of the faces that have an embedding (others get label -1), and the faces
/// whose embedding is ambiguous (refineEpsilon).
///
/// Degenerate clusters: a cluster whose faces cover less than minPartAreaFraction of the area
/// would be merged into a neighbour by MergeSmallIslands() and leave fewer parts than k. Such
/// clusters are embedding outliers (a handful of faces whose rays all missed, a sliver where
/// the Nyström approximation is poor). Their faces are set aside and k-means re-runs on the
/// others (at most three times); the set-aside faces then take the nearest centre.
/// `areas` has one entry per row.
EmbeddingClusters ClusterSpectralEmbedding(const Eigen::MatrixXd& vectors, int k,
  const Eigen::VectorXd& areas, const SpectralSegmentationTuning& tuning, int numberOfThreads);

} // namespace partaware
