// PartAware core: shape diameter and reference points (paper §4.2). VTK-free.
#pragma once

#include "DualGraph.h"
#include "Mesh.h"
#include "Progress.h"
#include "RayCaster.h"

#include <cstdint>
#include <vector>

namespace partaware
{

/// Parameters of ComputeReferencePoints(). Defaults follow the paper where it gives a value.
struct ReferencePointParameters
{
  /// Full apex angle of the cone of rays around -n_i, in degrees, in (0, 180). The paper
  /// "restricts the cone opening angle to 80°" (§4.2); we read it as the full opening angle
  /// (the angle between two opposite generators), i.e. rays make at most 40° with -n_i. This is
  /// also Shapira et al.'s SDF convention (their 120° cone is the full angle).
  double coneOpeningAngleDegrees = 80.0;

  /// Rays per face, >= 1: one along -n_i plus R rings at polar angles theta_j = j/R * half-angle
  /// (j = 1..R, so the last ring lies on the cone). R is the smallest number of rings with
  /// 1 + 3R(R+1) >= numberOfRays (the hexagonal packing 1, 6, 12, 18, ...), and the
  /// numberOfRays - 1 ring rays are shared among the rings in proportion to j (largest
  /// remainder), so ray spacing is about the same along and across rings; ring j is rotated by
  /// half a step against ring j-1. Default 31 = 1 + 5 + 10 + 15 (Shapira et al. use 30). The
  /// SDF is a minimum, which is decided by the outer rings, so rings (rather than a spiral) keep
  /// it isotropic. Measured against 121 rays (BenchMetric --sensitivity, PSB 1, 121, 284): the
  /// diameters change by a median of 0.5-0.9 % (90th percentile 1.7-3.3 %) with 31 rays,
  /// 0.8-1.4 % (2.5-5 %) with 19 and 3-5 % (10-15 %) with 7; the part-boundary contrast of the
  /// VSI weights (see smoothingIterations; 10 passes, k = 8) is the same for 19, 31 and 61
  /// rays (0.855, 0.854, 0.855; with k = 0: 0.884 for 19, 0.885 for 31). 19 rays would save
  /// 40 % of this stage; 31 keeps the SDF itself (SdfWeights) closer to converged.
  int numberOfRays = 31;

  /// Laplacian smoothing passes over the reference points, >= 0 (paper §4.2: "smoothed using
  /// Laplacian smoothing"; the number is not given). Chosen, with euclideanNeighbours, by the
  /// part-boundary contrast of the resulting VSI weights: the ROC AUC of the weights of dual
  /// edges between the segments of the first human segmentation against edges inside segments
  /// (BenchMetric --contrast; angular weights score 0.754). With no Euclidean neighbours, on PSB
  /// 1 21 81 121 181 201 281 381: 5 passes 0.872, 10: 0.885, 20: 0.892, 40: 0.900, 80: 0.901;
  /// on the held-out PSB 2 22 82 122 182 202 282 382: 10: 0.901, 20: 0.909. 20 is where the
  /// gain flattens while the mean boundary/inside weight ratio is still high (it falls beyond,
  /// e.g. PSB 121: 21 at 20 passes, 16 at 40, 12 at 80). Passes are counted in dual-graph
  /// steps, so the smoothing radius shrinks on denser meshes.
  int smoothingIterations = 20;

  /// Laplacian step lambda in [0, 1]: r <- (1 - lambda) r + lambda * mean(neighbours).
  double smoothingWeight = 0.5;

  /// Number k >= 0 of nearest raw reference points (Euclidean, excluding the point itself)
  /// added to the smoothing neighbourhood of each face, besides its dual-graph neighbours. The
  /// paper joins reference points that are "close Euclidean neighbors" without saying how
  /// close; their purpose is to smooth the reference points of the two sides of a thin part
  /// together. Measured (same contrast as above, 10 passes): k = 0: 0.885, k = 8: 0.854,
  /// k = 16: 0.847, k = 8 limited to 0.1 d_i: 0.865; on the held-out set 20 passes with
  /// k = 0 give 0.909 against 0.866 for 3 passes with k = 8. Euclidean neighbours mix the
  /// reference points of different parts where their medial sheets meet (at every junction),
  /// which blurs exactly the VSI change the metric looks for. Default 0, i.e. off; set k > 0
  /// (and optionally euclideanRadius) for the paper's neighbourhood graph. (On the synthetic T
  /// shape of TestVsiWeights k = 8 does better, 4.1 against 2.7 boundary/inside ratio at 10
  /// passes: its box parts have no neighbouring parts to mix with.)
  int euclideanNeighbours = 0;

  /// Radius limit of the Euclidean neighbours as a fraction of the face's diameter d_i (>= 0;
  /// 0 = no limit): of the k nearest, only those within euclideanRadius * d_i are used.
  double euclideanRadius = 0.0;

  /// After smoothing, a reference point r_i that is not visible from its face (the segment from
  /// the centroid c_i to r_i crosses the surface at distance t < |r_i - c_i|, or r_i lies on the
  /// outer side of face i) is moved to c_i + 0.5 t (r_i - c_i)/|r_i - c_i|: the midpoint of the
  /// visible part of the segment. Smoothing can otherwise push points of thin, bent parts out of
  /// the shape. One extra ray per face.
  bool keepVisible = true;

  /// Ray start offset tNear as a fraction of the bounding-box diagonal (> 0): stops a ray from
  /// hitting, in single precision, the faces adjacent to the face it leaves from.
  double relativeRayOffset = 1e-5;

  /// OpenMP threads, >= 0; 0 = the OpenMP default. Results do not depend on it.
  int numberOfThreads = 0;
};

/// Output of ComputeReferencePoints(); all per face, #F rows.
struct ReferencePoints
{
  /// Shape diameter d_i = min_k |l_k| / cos(theta_k) over the valid rays of face i (paper §4.2,
  /// after Shapira et al.). For faces whose rays all missed: see allRaysMissed.
  Eigen::VectorXd diameters;
  /// r_i = c_i - 0.5 d_i n_i, before smoothing (#F by 3).
  Points rawPoints;
  /// The reference points after Laplacian smoothing and the visibility clamp (#F by 3).
  Points points;
  /// 1 when no ray of face i gave a valid hit (open mesh, degenerate face with zero normal).
  /// Such a face gets d_i = the median of the diameters of its dual-graph neighbours, filled in
  /// rounds outwards from faces with hits; a face with no such face in its connected component
  /// keeps d_i = 0 (r_i = c_i) and is left out of smoothing.
  std::vector<std::uint8_t> allRaysMissed;
  /// Number of rays of face i without a valid hit, in [0, numberOfRays]. A ray is invalid when
  /// it misses, or when it first hits the outer side of a face (n_hit . direction <= 0), which
  /// means it did not travel inside the shape (precondition: outward normals).
  Eigen::VectorXi missedRays;
  /// Number of points moved by the visibility clamp (ReferencePointParameters::keepVisible).
  int numberOfClampedPoints = 0;
};

/// Shape diameter and reference (medial) point of every face (paper §4.2).
///
/// From each face centroid c_i, numberOfRays rays are cast into the cone of full opening angle
/// coneOpeningAngleDegrees around -n_i (ignoreFace = i, tNear = relativeRayOffset * bounding-box
/// diagonal). The diameter of the maximal inscribed sphere touching c_i is approximated by the
/// paper's d_i = min_k |l_k| / cos(theta_k) (the paper uses the minimum; Shapira et al.'s
/// median-based outlier rejection is not used: the cone is already narrow and the result is
/// smoothed). Then r_i = c_i - 0.5 d_i n_i, smoothed with `smoothingIterations` Laplacian passes
/// over the graph that joins dual-graph neighbours and the `euclideanNeighbours` nearest raw
/// reference points.
///
/// @pre mesh valid (ValidateMesh), geometry = ComputeFaceGeometry(mesh), graph =
///      BuildDualGraph(mesh), caster built on the same mesh; a closed (or nearly closed)
///      consistently oriented surface with outward normals. Violations of the checkable
///      preconditions and out-of-range parameters throw std::invalid_argument.
/// @param progress called from the calling thread with fractions in [0, 1]; returning false
///      throws partaware::Aborted.
ReferencePoints ComputeReferencePoints(const TriangleMesh& mesh, const FaceGeometry& geometry,
  const DualGraph& graph, const RayCaster& caster, const ReferencePointParameters& parameters,
  const ProgressCallback& progress = nullptr);

/// The local ray directions used by ComputeReferencePoints(), in the frame where -n_i is +z:
/// numberOfRays by 3 unit vectors, row 0 = (0, 0, 1). Exposed for tests and for visualisation.
Points ConeDirections(int numberOfRays, double coneOpeningAngleDegrees);

/// The frame ComputeReferencePoints() turns ConeDirections() into, for a unit normal n: an
/// orthonormal basis (b1, b2) of the plane orthogonal to n (Duff et al. 2017, "Building an
/// orthonormal basis, revisited"), the cone direction (x, y, z) being x b1 + y b2 - z n.
/// Continuous in n except across n.z = 0 from below, so neighbouring faces get nearly the same
/// ray pattern (coherent rays for the backend). Exposed for benchmarks that replay the rays.
void TangentFrame(const Eigen::Vector3d& n, Eigen::Vector3d& b1, Eigen::Vector3d& b2);

/// Nearest neighbours: for each row q of `queries`, the indices of the k rows of `data` nearest
/// to q (Euclidean), nearest first, ties broken by the lower index. When skipSameIndex is true,
/// data row i is never returned for query row i (use it with queries == data). Rows of the
/// result are padded with -1 when fewer than k candidates exist. A kd-tree built once, queries
/// in parallel (numberOfThreads as above); the result does not depend on the thread count.
/// (A general utility; it lives here because reference-point smoothing is its first user.)
Eigen::Matrix<int, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> NearestNeighbours(
  const Points& data, const Points& queries, int k, bool skipSameIndex, int numberOfThreads = 0);

} // namespace partaware
