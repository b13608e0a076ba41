// PartAware core: steps shared by the segmentation methods (paper §5.1): minimum-cut boundary
// refinement inside a fuzzy region (Katz & Tal 2003, §4.3) and the merging of stray islands so
// that every part is one edge-connected patch. VTK-free.
#pragma once

#include "DualGraph.h"
#include "Mesh.h"

#include <Eigen/Core>

#include <vector>

namespace partaware
{

/// Parameters of the minimum-cut capacities of Katz & Tal 2003 (§4.3).
struct CutCapacityParameters
{
  /// η of the angular distance AngDist = η (1 − cos α) on convex dual edges; concave edges use
  /// η = 1. KT03 recommend a small value (0.1–0.2) so that cuts prefer concave creases (the
  /// minima rule).
  double convexEta = 0.2;
};

/// The parameters both segmentation methods share, one for one those of
/// vtkPartAwareSegmentation (SpectralSegmentation.h and FuzzySegmentation.h say what each
/// method does with them).
struct SegmentationParameters
{
  /// number of parts k; 0 = automatic, within [2, maxParts]
  int numberOfParts = 0;
  /// upper bound of the automatic k
  int maxParts = 10;
  /// farthest-point landmark faces: the Nyström sample, or the candidate representatives.
  /// Memory O(numberOfLandmarks · #F).
  int numberOfLandmarks = 150;
  /// 0 = OpenMP default; results do not depend on it
  int numberOfThreads = 0;
};

/// The checks both segmentation methods make of their input: a dual graph and face geometry of
/// the same >= 1 faces, edge weights for it (CheckEdgeWeights), numberOfParts in [0, #F],
/// maxParts >= 2, numberOfLandmarks >= 1. Throws std::invalid_argument "who: reason".
void CheckSegmentationInput(const char* who, const DualGraph& graph, const FaceGeometry& geometry,
  const Eigen::VectorXd& weights, const SegmentationParameters& parameters);

/// Capacity of every dual edge for the boundary minimum cut (Katz & Tal 2003, §4.3):
///   Cap(e) = 1 / (1 + AngDist(e) / mean(AngDist)),   AngDist(e) = η (1 − cos α_e)
/// with α_e the angle between the two face normals, η = 1 on concave edges and
/// params.convexEta on convex ones. Concavity uses the same symmetric test as AngularWeights()
/// (n_i − n_j) · (c_j − c_i) > 1e-12 |c_j − c_i|, so both weights agree on which edges are concave.
/// Capacities lie in (0, 1]; a mesh whose faces are all coplanar (mean AngDist = 0) gets 1
/// everywhere. As in KT03 the capacity does not scale with the length of the shared edge: the
/// cut minimises a count of crossed edges weighted by concavity.
/// @pre geometry computed from the mesh of `graph`; params.convexEta >= 0
///      (std::invalid_argument otherwise).
Eigen::VectorXd BoundaryCutCapacities(const FaceGeometry& geometry, const DualGraph& graph,
  const CutCapacityParameters& params = CutCapacityParameters());

/// Moves part boundaries inside a fuzzy region to a minimum cut (Katz & Tal 2003, §4.3,
/// generalised to k parts).
///
/// Faces with fuzzyMask[f] == true may change label, all others are fixed and act as the
/// terminals. For every pair of labels (a, b) that meet across an edge of a fuzzy face (other
/// pairs cannot change anything), in increasing order, the fuzzy faces currently
/// labelled a or b are re-split between a and b by a minimum s-t cut (Boost.Graph
/// boykov_kolmogorov_max_flow): fixed faces labelled a are tied to the source, fixed faces
/// labelled b to the sink, through the capacity of their dual edge; edges between two movable
/// faces carry their capacity both ways. Movable faces on the source side of the cut (reachable
/// from the source in the residual graph) become a, the others b. This is an α-β swap move of a
/// Potts energy made only of the cut cost, so with two labels it is exactly KT03's cut; sweeps
/// over the pairs repeat until no face changes (at most 4 sweeps). A connected patch of movable
/// faces that touches fixed faces of only one of the two labels takes that label; one that
/// touches neither takes the label of its lowest face (a uniform patch costs nothing). For two
/// labels the result is therefore a global minimum of the cut cost over all a/b assignments of
/// the fuzzy faces. Deterministic, single-threaded (the cuts are small).
///
/// @param labels in/out: one label per face; fuzzy faces carry a provisional label in [0, k)
///        (e.g. their most probable part). A negative label marks an unassigned face: it never
///        moves and is no terminal (it is neither a nor b).
/// @returns the number of faces whose label changed.
/// @pre labels.size() == fuzzyMask.size() == graph.numberOfFaces,
///      capacities.size() == graph.NumberOfEdges(), capacities finite and >= 0
///      (std::invalid_argument otherwise).
int RefineBoundariesByMinCut(const DualGraph& graph, const Eigen::VectorXd& capacities,
  std::vector<int>& labels, const std::vector<bool>& fuzzyMask);

/// Result of MergeSmallIslands().
struct PartLabels
{
  /// part id of every face, in [0, numberOfParts)
  std::vector<int> labels;
  int numberOfParts = 0;
  /// for every part, the input label it comes from (-1 for a part made only of unassigned faces)
  std::vector<int> sourceLabel;
};

/// Makes every part one edge-connected patch.
///
/// The faces are split into edge-connected components of equal label. Components whose area is
/// below minAreaFraction × (total area), and every component of unassigned faces (label < 0),
/// are merged, smallest first, into the neighbouring component that shares the most dual edges
/// with them (ties: the larger neighbour, then the lower component id); a merged component takes
/// the neighbour's label and its area adds up, so a cluster of small islands ends in a large
/// part. A component with no neighbour (a whole connected component of the mesh) is kept. Every
/// remaining component becomes one part; in particular a label split into two large pieces
/// (e.g. both arms of a body in one spectral cluster) gives two parts, so numberOfParts may
/// exceed the number of input labels. Parts are numbered by (source label, larger area first,
/// lower first face), so when nothing is split or removed the input labels are kept as they are.
/// Deterministic.
/// @pre labels.size() == faceAreas.size() == graph.numberOfFaces, areas finite and >= 0,
///      0 <= minAreaFraction < 1 (std::invalid_argument otherwise).
PartLabels MergeSmallIslands(const DualGraph& graph, const Eigen::VectorXd& faceAreas,
  const std::vector<int>& labels, double minAreaFraction);

} // namespace partaware
