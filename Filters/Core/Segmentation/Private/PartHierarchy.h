// PartAware core, private (not installed): from a spectral embedding to exactly k connected
// parts, with the cuts placed where the metric shows a part wall (a thickness change, a concave
// crease) instead of bisecting smooth regions. The last stage of SpectralSegmentation().
// VTK-free.
#pragma once

#include "DualGraph.h"
#include "Mesh.h"
#include "SpectralEmbedding.h"

#include <Eigen/Core>

#include <functional>
#include <string>
#include <vector>

namespace partaware
{

struct SpectralSegmentationTuning;

/// Result of SegmentSpectralEmbedding().
struct PartHierarchyResult
{
  /// part id of every face in [0, numberOfParts); every part is edge-connected
  std::vector<int> labels;
  int numberOfParts = 0;
  /// the k aimed at (given, or chosen from the boundary scores)
  int targetParts = 0;
  /// k-means clusters of the initial over-segmentation
  int initialClusters = 0;
  int merges = 0;
  int splits = 0;
  int swaps = 0;
  /// faces made movable for the minimum cut of the k-means boundaries, and those it changed
  int fuzzyFaces = 0;
  int refinedFaces = 0;
  /// faces of degenerate k-means clusters (ClusterSpectralEmbedding)
  int outlierFaces = 0;
  /// empty when numberOfParts == targetParts, else why the mesh cannot hold targetParts
  std::string shortfall;
  /// Automatic k with tuning.recordMergeScores only: (count, score of the worst boundary) at
  /// every count of the over-segmentation's merges down to 2 parts, whatever the threshold
  /// stops at; what the benchmark's analysis of the threshold reads.
  std::vector<std::pair<int, double>> mergeScores;
  /// Automatic k: (c, WeakestPartWall() of the segmentation into c parts) for the counts c it
  /// tried, in increasing c; with tuning.recordMergeScores every c = 3, 4, ... up to the first
  /// whose weakest wall is below tuning.autoWallStrength (or maxParts).
  std::vector<std::pair<int, double>> wallStrengths;
};

/// Eigenpairs SegmentSpectralEmbedding() uses for numberOfParts (0 = automatic) and maxParts.
int PartHierarchyEmbeddingDimension(
  int numberOfParts, int maxParts, const SpectralSegmentationTuning& tuning);

/// Parts from the leading eigenvectors of the normalised affinity (ComputeSpectralEmbedding).
///
/// 1. Over-segmentation: k-means on the row-normalised embedding with K0 = ⌈1.5 k⌉ clusters (at
///    most 40; ClusterSpectralEmbedding), the minimum-cut refinement of its ambiguous faces
///    (RefineBoundariesByMinCut with Katz & Tal's capacities), then the connected pieces
///    (MergeSmallIslands).
/// 2. Boundary score. A dual edge has capacity 1 / (1 + 10 w / median(w)), w the metric's
///    edge weight, and a length 0.5 (√A_i + √A_j). A boundary of length L, summed capacity ×
///    length C, between pieces whose smaller one has area A scores
///        (C / L) · (L / √A)^0.5 / (A / A_total)^0.25:
///    the mean capacity, low on the metric's part walls, times a mild penalty for long
///    boundaries and small pieces. A cut through a smooth region scores high; a short cut
///    around a compact piece along a thickness change or crease (a rim, a cap, a base, a
///    neck) scores low. The median weight is that of ordinary surface, so the score does not
///    depend on the mesh's scale or the metric's units.
/// 3. Exactly k parts: while there are more, the adjacent pair with the worst (highest) score
///    is merged; while there are fewer, the part whose best split scores lowest is split. The
///    split candidate of a part is the best level set of d_x / (d_x + d_y) over the pairs
///    (x, y) of five seeds placed by farthest-point sampling in the part's metric (distances
///    inside the part; the first two are its two ends), with each side made connected and at
///    least 1 % of the area (at most 1 / (2k)). Pairs off the longest axis see the cut of a
///    handle, a fin or a cap that no level set between the two ends can make. When no part can
///    be split so, the largest part is split at its best level regardless, down to single
///    faces: k is reached whenever the mesh has at least k faces and at most k connected
///    components.
/// 4. Swap moves (at most 20): merge the worst boundary and apply the best split candidate
///    (of any part, or of the merged pair) while it scores below 0.9 × the merged boundary.
///    This replaces k-means' bisections of smooth bodies by cuts at part walls.
/// 5. Snap (SnapBoundaries): every boundary moves to the minimum cut of Katz & Tal's
///    capacities inside a band around it, so that a cut that wanders across flat faces
///    follows the concave crease next to it.
/// k = 0 chooses k as the larger of two counts, each in [2, maxParts], and returns the
/// segmentation into that many parts (the same labels as a call with that k):
/// - the boundary scores: the over-segmentation of maxParts parts is merged while its worst
///   boundary scores above tuning.autoThreshold; the count left;
/// - the part walls: the segmentations into c = 3, 4, ... parts, up to the first c whose
///   weakest wall (WeakestPartWall()) is below tuning.autoWallStrength or that does not have
///   c parts; the last c before it (2 if c = 3 fails).
/// The scores rate the metric's walls with a penalty for small parts and long boundaries; the
/// walls see the thickness changes and concave creases where people cut (a fin, a limb, a
/// handle), whatever the part's size. The counts are tried from the scores'
/// count + 1 first, so that a wall count at or below the scores' costs one segmentation; at
/// most maxParts − 1 segmentations.
/// The constants are those of `tuning` (SegmentationInternal.h), chosen on the benchmark; see
/// docs/results-segmentation.md. Deterministic and independent of the thread count.
/// @pre weights.size() == graph.NumberOfEdges(); geometry and embedding of graph.numberOfFaces
///      faces; 0 <= k <= #F; maxParts >= 2 (std::invalid_argument otherwise).
/// Step 5 of SegmentSpectralEmbedding(): the faces whose surface distance to a boundary of
/// `labels` is at most band × √(area of their part) may change part, and the boundaries are
/// placed by RefineBoundariesByMinCut(). A dual edge's capacity is its BoundaryCutCapacities()
/// value (tuning.convexEta: low on concave creases) times its length, times 1 + its distance to
/// the boundary over the band (at most 2): on flat surface, where many cuts cost the same, the
/// cut stays where it was. The parts are then made connected (MergeSmallIslands,
/// tuning.minPartAreaFraction). The result is kept
/// only when it still has k parts, so that no part vanishes into the band; otherwise `labels`
/// stays as it is. Returns the number of faces that changed part. Deterministic.
/// @pre labels in [0, k), one per face; band >= 0 (std::invalid_argument otherwise).
int SnapBoundaries(const DualGraph& graph, const FaceGeometry& geometry, int k, double band,
  const SpectralSegmentationTuning& tuning, std::vector<int>& labels);

/// @param shapeDiameters the shape diameter of every face (ReferencePoints::diameters), for
///      the thickness term of the automatic k's part walls; empty: creases only.
PartHierarchyResult SegmentSpectralEmbedding(const DualGraph& graph, const FaceGeometry& geometry,
  const Eigen::VectorXd& weights, const SpectralEmbedding& embedding, int k, int maxParts,
  const SpectralSegmentationTuning& tuning, int numberOfThreads = 0,
  const Eigen::VectorXd& shapeDiameters = Eigen::VectorXd());

/// The automatic k of SegmentSpectralEmbedding() from the boundary scores' count `scores` and
/// holds(c), whether the segmentation into c parts has c parts and no weak wall:
/// max(scores, the wall count), the wall count being the last c before the first c in
/// [3, last] for which holds(c) is false (2 if holds(3) is, last if none is). holds is called
/// at most once for each c, for scores + 1 first: a wall count at or below the scores' costs
/// one call.
int LargerPartCount(int scores, int last, const std::function<bool(int)>& holds);

/// Throws std::invalid_argument, naming `caller`, unless shapeDiameters is empty or has one
/// value per face.
void CheckShapeDiameters(
  const std::string& caller, const Eigen::VectorXd& shapeDiameters, int numberOfFaces);

/// Strength of the weakest wall between two adjacent parts of `labels` (in radians): for
/// parts P and Q, |mean log d over P − mean log d over Q| (d the shape diameters, area-weighted,
/// faces with d > 0; 0 without diameters) plus the mean bend along their boundary, the angle
/// between the normals of each dual edge, positive where concave and negative where convex,
/// weighted by the edge's length (0.5 (√A_i + √A_j)). A thickness change by a factor e, or a
/// concave crease of one radian, scores 1; a cut across a smooth or convex region scores 0 or
/// less. Independent of scale and position. +∞ when there is one part.
/// @pre labels >= 0, one per face; shapeDiameters empty or one per face
///      (std::invalid_argument otherwise).
double WeakestPartWall(const DualGraph& graph, const FaceGeometry& geometry,
  const Eigen::VectorXd& shapeDiameters, const std::vector<int>& labels);

} // namespace partaware
