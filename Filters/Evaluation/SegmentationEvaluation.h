// PartAware::Evaluation: the evaluation metrics of the Princeton Segmentation Benchmark.
// VTK-free; a library of its own (scoring is for the tool, the tests and the benchmarks, not for
// the algorithms).
//
// X. Chen, A. Golovinskiy, T. Funkhouser, "A Benchmark for 3D Mesh Segmentation", ACM SIGGRAPH
// 2009 (§4, "Evaluation metrics"). The numbers follow the benchmark's reference tools
// (MeshsegBenchmark-1.0, src/apps): `segEval` (one candidate vs one reference),
// `groupSegEval` (human vs human) and `segPreprocess` (candidate clean-up), whose shared code is
// `include/Segmentations.h` and `include/EvaluationMethods.h`. Where this file departs from
// them it says so below, under "Deviations".
//
// What the reference tools do, and so what this file does:
//  - Candidate preparation (`segPreprocess`): labels are renumbered in order of first appearance
//    over the faces, then every label whose faces form several edge-connected patches is split:
//    the patch holding the label's lowest face keeps the label's number, every further patch
//    gets the next unused number (SplitIntoConnectedSegments reproduces this numbering).
//    The human references are NOT split by the benchmark (segEval/groupSegEval read them as they
//    are); every reference of the 76-model PSB subset in /work/shared/psb is already made of
//    connected segments numbered 0..n-1, so splitting them would change nothing there.
//  - Rand Index error, 1 - RI (EvaluateRandIndex): over all unordered face pairs, the fraction on
//    which the two segmentations disagree about "same segment". From the contingency table n_ij
//    with row sums a_i, column sums b_j and F faces:
//        (sum_i C(a_i,2) + sum_j C(b_j,2) - 2 sum_ij C(n_ij,2)) / C(F,2)
//    Face counts, not areas. O(F + n1*n2) from the table, never O(F^2).
//  - Hamming distance (EvaluateHammingDistance, Huang & Dom 1995), by face AREA:
//        D(S1=>S2) = sum_j (|R2_j| - max_i |R1_i ∩ R2_j|),  D(S2=>S1) likewise,
//        Rm = D(S1=>S2)/A (missing rate), Rf = D(S2=>S1)/A (false-alarm rate),
//        HD = (Rm + Rf)/2,
//    with S1 the candidate, S2 the reference and A the surface area (segEval's argument order).
//  - Consistency errors (EvaluateConsistencyError, Martin et al. 2001), by face counts:
//        E(S1,S2,f) = |R1(f) \ R2(f)| / |R1(f)|,
//        GCE = min(sum_f E(S1,S2,f), sum_f E(S2,S1,f)) / F,
//        LCE = sum_f min(E(S1,S2,f), E(S2,S1,f)) / F;
//    both are 0 when either side has exactly one segment or one segment per face (the reference
//    code skips the computation then; the formulas give 0 in those cases anyway).
//  - Cut Discrepancy (EvaluateCutDiscrepancy): the cut vertices of a segmentation are the two
//    vertices of every mesh edge whose two faces carry different labels (boundary edges never
//    cut). For every cut vertex of either segmentation, the shortest-path distance along mesh
//    edges (edge length = Euclidean length, multi-source Dijkstra from all cut vertices of the
//    other segmentation) to the other segmentation's cuts; the mean over both sets pooled,
//    divided by avgRadius = area-weighted mean distance of the face centroids from the
//    area-weighted centroid of the faces (GAPS R3Mesh::AverageRadius). When either side has no
//    cut the reference tool writes no value: hasCutDiscrepancy = false, cutDiscrepancy = NaN,
//    and averages over several references leave the pair out.
//
// Deviations (all invisible on the closed, connected, manifold PSB meshes except the first,
// which is below 1e-4 relative there):
//  - Rand Index: the reference divides by F * ((F-1)/2) with INTEGER division (F*(F-2)/2 for
//    even F), a bug that inflates the error by (F-1)/(F-2) on even face counts. Closed
//    triangle meshes always have an even F: 2e-5 to 3e-4 relative on the PSB meshes (3.3K to
//    51K faces), 17% on the 8-face test strip. This file divides by the true pair count
//    F(F-1)/2, i.e. implements the paper's definition. A single-face mesh gives 0 (no pairs).
//  - Cut Discrepancy on meshes with several connected components: a cut vertex that cannot
//    reach any cut of the other segmentation is left out of the mean (the reference adds
//    FLT_MAX, which makes the score meaningless); when no cut vertex can reach the other side at
//    all, hasCutDiscrepancy = false.
//  - Cut vertices of the other segmentation: the reference finds them as "distance 0 from that
//    segmentation's cuts", which also catches vertices joined to a cut by zero-length edges;
//    here they are the cut vertices themselves.
//  - Non-manifold edges (k > 2 faces): GAPS splits them into several edges in file order; here
//    such an edge is a cut when any two of its faces differ, and joins all of its faces for
//    component splitting (the dual graph, BuildDualGraph). Two duplicate faces (sharing all
//    three edges) are one dual edge: only the first of their shared edges can be a cut.
//  - Labels can be any int (the reference tool crashes on negative labels and merges labels
//    >= 2^20).
//
// Threading: EvaluateAgainstReferences runs the references in parallel with OpenMP; every
// value is computed by one thread in a fixed order, so results are identical on 1 or N threads.
#pragma once

#include "DualGraph.h"
#include "Mesh.h"
#include "Progress.h"

#include <limits>
#include <memory>
#include <vector>

namespace partaware
{

/// The benchmark's five metrics for one candidate against one reference (or their means).
/// All are errors in [0, 1] (0 = identical) except cutDiscrepancy, which is >= 0 and unbounded.
struct SegmentationScores
{
  double randIndexError = 0.0;         ///< 1 - Rand Index, by face pairs
  double cutDiscrepancy = std::numeric_limits<double>::quiet_NaN(); ///< NaN without a value
  double hammingDistance = 0.0;        ///< (Rm + Rf) / 2, by area
  double hammingRm = 0.0;              ///< missing rate D(candidate => reference) / area
  double hammingRf = 0.0;              ///< false-alarm rate D(reference => candidate) / area
  double globalConsistencyError = 0.0; ///< GCE, by face counts
  double localConsistencyError = 0.0;  ///< LCE, by face counts
  /// false when either side has no cut (the benchmark writes no CD value for the pair)
  bool hasCutDiscrepancy = false;
};

/// Options of EvaluateSegmentation / EvaluateAgainstReferences. Defaults = the benchmark.
struct SegmentationEvaluationParameters
{
  /// Split the candidate's labels into edge-connected segments first (segPreprocess): true in
  /// the benchmark, which scores the connected pieces an algorithm produced.
  bool splitCandidate = true;
  /// Split the references too. The benchmark does not (false); on the PSB human segmentations
  /// it makes no difference.
  bool splitReference = false;
  /// OpenMP threads for the loop over references (and the two preparations of a single pair);
  /// <= 0 = omp_get_max_threads(). Results do not depend on it.
  int numberOfThreads = 0;
};

/// One segmentation made ready for comparison on a given mesh (SegmentationEvaluator::Prepare):
/// compact labels plus what every comparison needs, so a segmentation compared with many
/// others (a candidate against all references, humans against each other) is prepared once.
struct PreparedSegmentation
{
  /// per face, the segment index in [0, numberOfSegments)
  std::vector<int> labels;
  int numberOfSegments = 0;
  /// the vertices of every mesh edge between two faces of different segments, ascending
  std::vector<int> cutVertices;
  /// per mesh vertex, the shortest distance along mesh edges to the nearest cut vertex;
  /// +infinity when there is no cut or the vertex cannot reach one
  std::vector<double> distanceToCut;
};

/// Per-mesh data shared by all comparisons on one mesh: the dual graph (component splitting,
/// cut edges), shortest paths along mesh edges (cut distances; ShortestPaths on the vertex
/// graph), face areas, total area and avgRadius. Built once; Prepare() and Compare() are const
/// and thread-safe.
class SegmentationEvaluator
{
public:
  /// @pre the mesh passes ValidateMesh and has a positive total area
  ///      (std::invalid_argument otherwise). The mesh is not referenced after construction.
  explicit SegmentationEvaluator(const TriangleMesh& mesh);
  ~SegmentationEvaluator();
  SegmentationEvaluator(SegmentationEvaluator&&) noexcept;
  SegmentationEvaluator& operator=(SegmentationEvaluator&&) noexcept;
  SegmentationEvaluator(const SegmentationEvaluator&) = delete;
  SegmentationEvaluator& operator=(const SegmentationEvaluator&) = delete;

  int NumberOfFaces() const;
  int NumberOfVertices() const;
  /// sum of the face areas (the benchmark's Hamming normaliser)
  double SurfaceArea() const;
  /// area-weighted mean distance of face centroids from the area-weighted centroid (the
  /// benchmark's Cut Discrepancy normaliser, GAPS R3Mesh::AverageRadius)
  double AverageRadius() const;

  /// Compacts (split = false) or splits into edge-connected segments (split = true) the labels,
  /// finds the cut vertices and runs one multi-source Dijkstra along mesh edges from them.
  /// O(F + V log V).
  /// @pre labels.size() == NumberOfFaces() (std::invalid_argument otherwise); any int values.
  PreparedSegmentation Prepare(const std::vector<int>& labels, bool split) const;

  /// All five metrics of `candidate` against `reference` (symmetric except Rm/Rf, which swap
  /// when the arguments swap). O(F + n1*n2 + cut vertices); when n1*n2 is much larger than F
  /// the contingency table is built sparse by sorting instead (O(F log F)), same result.
  /// @pre both prepared by an evaluator of a mesh with the same face and vertex counts
  ///      (std::invalid_argument otherwise).
  SegmentationScores Compare(
    const PreparedSegmentation& candidate, const PreparedSegmentation& reference) const;

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;
};

/// Renumbers labels to 0..n-1 in order of first appearance over the faces (any int values).
/// @param numberOfSegments receives n when not null.
std::vector<int> CompactLabels(const std::vector<int>& labels, int* numberOfSegments = nullptr);

/// Splits labels into edge-connected segments exactly as the benchmark's segPreprocess numbers
/// them: labels renumbered by first appearance (CompactLabels); for each label in that order,
/// the patch containing its lowest face keeps the label's number and each further patch (taken
/// in order of its lowest face) gets the next unused number. Faces touching only at a vertex are
/// different patches; all faces of a non-manifold edge are joined. The result is compact (0..n-1).
/// @pre labels.size() == number of faces, mesh valid (std::invalid_argument otherwise).
std::vector<int> SplitIntoConnectedSegments(const TriangleMesh& mesh, const std::vector<int>& labels);
/// Same, on an already built dual graph (BuildDualGraph) of the mesh.
std::vector<int> SplitIntoConnectedSegments(const DualGraph& graph, const std::vector<int>& labels);

/// The benchmark's scores of `candidate` against one `reference` segmentation of `mesh`
/// (candidate split into connected segments first unless parameters say otherwise).
/// @pre candidate.size() == reference.size() == mesh.NumberOfFaces(), mesh valid with positive
///      area (std::invalid_argument otherwise).
SegmentationScores EvaluateSegmentation(const TriangleMesh& mesh, const std::vector<int>& candidate,
  const std::vector<int>& reference, const SegmentationEvaluationParameters& parameters = {});

/// Mean of every metric over `scores`, in index order; the cut discrepancy is averaged over the
/// entries that have one (hasCutDiscrepancy false and NaN when none has). Use it per model over
/// the references, then over models (the benchmark's "average per model, then over models").
/// @pre scores non-empty (std::invalid_argument otherwise).
SegmentationScores AverageScores(const std::vector<SegmentationScores>& scores);

/// The benchmark's score of one candidate for one model: EvaluateSegmentation against every
/// reference, then AverageScores. The mesh and the candidate are prepared once; references run
/// in parallel. `perReference` (optional) receives the individual scores in reference order.
/// Progress is reported from the calling thread between batches of references.
/// @pre references non-empty, every segmentation has one label per face
///      (std::invalid_argument otherwise).
SegmentationScores EvaluateAgainstReferences(const TriangleMesh& mesh,
  const std::vector<int>& candidate, const std::vector<std::vector<int>>& references,
  const SegmentationEvaluationParameters& parameters = {},
  std::vector<SegmentationScores>* perReference = nullptr,
  const ProgressCallback& progress = ProgressCallback());

} // namespace partaware
