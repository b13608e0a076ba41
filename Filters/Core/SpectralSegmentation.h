// PartAware core: spectral mesh segmentation (Liu & Zhang 2004, as used in paper §5.1) on the
// distances of any dual-graph metric, with a Nyström approximation for large meshes
// (Fowlkes, Belongie, Chung, Malik 2004). VTK-free.
#pragma once

#include "DualGraph.h"
#include "Mesh.h"
#include "Progress.h"

#include <Eigen/Core>

#include <vector>

namespace partaware
{

/// s by #F, row-major: row l holds the metric distance from landmark face l to every face.
using LandmarkDistanceMatrix =
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// Landmark faces and their distance rows (shared by the spectral and fuzzy methods).
struct LandmarkDistances
{
  /// landmark faces in the order they were chosen (farthest-point order)
  std::vector<int> landmarks;
  /// landmarks.size() by #F; kUnreachable between different connected components
  LandmarkDistanceMatrix distances;
};

/// Farthest-point sampling of `count` faces in the metric of the dual graph.
///
/// Deterministic start: the first landmark is the face farthest from face 0; each next one is
/// the face whose distance to the landmarks chosen so far is largest (ties: lowest face id).
/// Faces of another connected component are at infinite distance, so every component gets a
/// landmark as long as count >= its number of components. The distance to the nearest landmark
/// is kept up to date by a Dijkstra search from each new landmark that is pruned where the old
/// distance is already smaller; the pruned region is the new landmark's Voronoi cell, so the
/// whole sampling costs about ln(count) full Dijkstra searches. Single-threaded.
/// When count >= #F every face is returned, in id order.
/// @pre weights.size() == graph.NumberOfEdges(), weights finite and >= 0, count >= 1
///      (std::invalid_argument otherwise).
std::vector<int> FarthestPointLandmarks(
  const DualGraph& graph, const Eigen::VectorXd& weights, int count);

/// Landmarks by FarthestPointLandmarks() and one full Dijkstra row per landmark, computed with
/// ShortestPaths in an OpenMP loop (one row per iteration, so the result does not depend on the
/// thread count). Memory: count × #F doubles. Progress is reported between chunks of rows.
/// @param numberOfThreads 0 = OpenMP default
LandmarkDistances ComputeLandmarkDistances(const DualGraph& graph, const Eigen::VectorXd& weights,
  int count, int numberOfThreads = 0, const ProgressCallback& progress = nullptr);

/// Kernel turning a metric distance d into an affinity.
enum class AffinityKernel
{
  /// exp(−d² / (2σ²)): the usual Gaussian affinity of spectral clustering (Ng, Jordan, Weiss)
  Gaussian,
  /// exp(−d / σ): the form of Liu & Zhang 2004, who write exp(−d / (2σ²)) with σ the mean
  /// distance; since their exponent is not scale-free we keep the kernel shape and make the
  /// scale a length, σ = sigmaScale × mean distance.
  Exponential
};

/// How the affinity of a large mesh is approximated from the s landmark rows C = W(L, all).
enum class NystromMethod
{
  /// One-shot Nyström (Fowlkes, Belongie, Chung, Malik 2004, §3): W ≈ Cᵀ A⁺ C with
  /// A = W(L, L), degrees d̂ from it, orthogonalised in one step (see ComputeSpectralEmbedding).
  /// Needs A⁺ of a matrix that is not positive definite for graph distances.
  OneShot,
  /// W ≈ Cᵀ C: two faces are similar when they are similar to the same landmarks (the dense
  /// form of landmark-based spectral clustering, Chen & Cai 2011). Positive semi-definite and
  /// non-negative by construction: no inverse, degrees d = Cᵀ C 1 > 0, eigenvalues in [0, 1].
  /// Its affinity is a two-hop one, about √2 wider than the kernel for Gaussian kernels.
  LandmarkProduct
};

/// How EigengapNumberOfParts() measures the gap after the k-th eigenvalue.
enum class EigengapCriterion
{
  /// λ_k − λ_{k+1} (LZ04). PSB, part-aware metric, σ = 0.2: Rand Index error 0.164 with the
  /// automatic k (0.131 with the benchmark's k). Not scale-free: with a narrow kernel on a
  /// smooth shape the spectrum decays slowly and the largest step can land anywhere (9 parts
  /// on the test dumbbell at σ = 0.2 mean distance).
  Difference,
  /// μ_{k+1} / μ_k with μ_i = max(1 − λ_i, 0.01), the (floored) eigenvalues of the normalised
  /// Laplacian: scale-free, 2 parts on the test dumbbell at any σ, 5 on PSB table 143
  /// (top + 4 legs), but on the PSB it prefers too few parts on many-part models (armadillo,
  /// ant): Rand Index error 0.200.
  Ratio
};

/// Parameters of SpectralSegmentation(); the defaults follow Liu & Zhang 2004 where they say
/// something and our PSB measurements where they do not.
struct SpectralSegmentationParameters
{
  /// number of parts k; 0 = automatic from the eigengap (EigengapNumberOfParts with
  /// eigengapCriterion) with k in [2, maxParts] (LZ04 §4).
  int numberOfParts = 0;
  EigengapCriterion eigengapCriterion = EigengapCriterion::Difference;
  /// upper bound of the automatic k (and of the number of eigenvectors computed)
  int maxParts = 10;
  /// Nyström sample size s. With #F <= s every face is a landmark and the dense affinity is
  /// decomposed exactly (cost O(#F³): keep s small enough, the exact path is meant for small
  /// meshes). Memory O(s · #F). Default 200: on the 76 PSB meshes (spectral, part-aware) 300,
  /// 250, 200 and 150 landmarks gave a Rand Index error of 0.114, 0.112, 0.109 and 0.108
  /// (Testing/Benchmark/RESULTS-segmentation.md), and the Dijkstra runs and the s² · #F Gram
  /// product shrink with s; 200 keeps a margin for the larger meshes.
  int numberOfLandmarks = 200;
  AffinityKernel kernel = AffinityKernel::Gaussian;
  NystromMethod nystromMethod = NystromMethod::OneShot;
  /// σ = sigmaScale × the mean of the finite landmark-to-face distances. LZ04 use the mean
  /// pairwise distance (sigmaScale = 1); so wide a kernel hardly sees the part walls of the
  /// metric and k-means then cuts large parts into balanced pieces (a table top into five).
  /// PSB, 76 models, part-aware metric (§5.1 weights), k from the benchmark, Rand Index error
  /// (refineEpsilon 0.1): sigmaScale 1 → 0.205, 0.5 → 0.155, 0.3 → 0.138, 0.25 → 0.139,
  /// 0.2 → 0.132; 0.15 → 0.152 (1, 0.5 and 0.15 measured before the Nyström safeguards of
  /// ComputeSpectralEmbedding). Per model the result can flip between neighbouring σ (k-means
  /// basins, near-equal eigenvalues), so differences below ~0.007 are noise. Geodesic-angular
  /// metric: 0.244 at sigmaScale 1, 0.219 at 0.25. With the default global VSI fit
  /// (VsiGaussianFit::Global) the lead measured 0.3 → 0.133 (twice: 0.134, 0.133) and 0.2 → 0.162,
  /// hence the default 0.3 (Testing/Benchmark/RESULTS-segmentation.md).
  double sigmaScale = 0.3;
  /// k-means runs from different k-means++ seeds; the one with the lowest inertia wins
  int kmeansRestarts = 8;
  int kmeansMaxIterations = 100;
  /// seed of the k-means++ initialisations (restart r uses seed + r)
  unsigned seed = 12345;
  /// 0 = OpenMP default
  int numberOfThreads = 0;
  /// Refine the cluster boundaries by a minimum cut (RefineBoundariesByMinCut) inside the faces
  /// whose embedding is ambiguous: with d1 <= d2 the distances of a face's embedding to its two
  /// nearest k-means centres, the face is ambiguous when d2 / (d1 + d2) < 0.5 + refineEpsilon
  /// (the two-part membership rule of Katz & Tal 2003 applied to the embedding). Capacities are
  /// BoundaryCutCapacities(convexEta). PSB (as for sigmaScale, σ = 0.25): no refinement
  /// 0.1397, refineEpsilon 0.1 → 0.1387, 0.2 → 0.1370; with σ = 0.2 and 0.2: 0.1305 (the
  /// movable faces are then 13 % of the faces). Geodesic-angular, σ = 1: 0.253 → 0.244.
  bool refineBoundaries = true;
  double refineEpsilon = 0.2;
  /// faces within this many dual-edge rings of a cluster boundary are also made movable
  int refineRings = 0;
  /// η of the cut capacities on convex edges (KT03)
  double convexEta = 0.2;
  /// parts smaller than this fraction of the total area are merged into a neighbour
  double minPartAreaFraction = 0.005;
};

/// Leading eigenpairs of the normalised affinity N = D^{-1/2} W D^{-1/2}.
struct SpectralEmbedding
{
  /// #F by m eigenvectors (orthonormal columns), eigenvalues in decreasing order
  Eigen::MatrixXd vectors;
  Eigen::VectorXd eigenvalues;
  double sigma = 0.0;
  /// true when every face was a landmark (dense, no approximation)
  bool exact = false;
  /// faces whose approximate degree was not positive: they get a zero row (no embedding) and
  /// are labelled by their neighbours (MergeSmallIslands treats them as unassigned)
  int degreeFallbacks = 0;
  /// Nyström eigenpairs skipped as artefacts: eigenvalue above 1.01 (impossible for a
  /// normalised affinity) and vector concentrated on fewer than 1 % of the faces
  int spuriousEigenpairs = 0;
};

/// The m leading eigenpairs of the normalised affinity from landmark distances.
///
/// Exact when every face is a landmark (dense SelfAdjointEigenSolver on #F × #F; meant for
/// small meshes, O(#F³)). Otherwise (params.nystromMethod):
///
/// OneShot, Fowlkes et al. 2004 §3: with C = W(landmarks, all) (s × #F) and
/// A = W(landmarks, landmarks), W ≈ Cᵀ A⁺ C. Degrees: the exact row sums [A B] 1 for the
/// landmarks, d̂ = Cᵀ A⁺ (C 1) for the other faces, raised where needed to the lower bound
/// Σ_l W(l, f) that every true degree satisfies. Then C̃ = D_L^{-1/2} C D^{-1/2},
/// Ã = C̃(:, landmarks), Q = Ã^{-1/2} C̃ C̃ᵀ Ã^{-1/2} = U Λ Uᵀ (s × s) and
/// V = C̃ᵀ Ã^{-1/2} U Λ^{-1/2} are orthonormal eigenvectors of the approximated N. Choices
/// where the paper assumes a positive definite A (a Gaussian of graph distances is not: on PSB
/// meshes a third of A's eigenvalues are negative): A⁺ and Ã^{-1/2} keep only eigenvalues
/// above max(1e-10 λ_max, |λ_min|); eigenpairs of Q above 1.01, impossible for a normalised
/// affinity, whose vectors live on fewer than 1 % of the faces are skipped
/// (SpectralEmbedding::spuriousEigenpairs). Each of these three fixes
/// removed spurious eigenvalues of 1.1–15 concentrated on a few faces that otherwise took whole
/// k-means clusters (PSB 23, 143, 301 at σ = 0.15–0.25 mean distance).
///
/// LandmarkProduct: N' = D^{-1/2} Cᵀ C D^{-1/2} from B B ᵀ = U Σ² Uᵀ, B = C D^{-1/2}.
///
/// Cost: O(s² #F) for the s × s Gram matrix (tiled, OpenMP), O(s³) for the eigensolvers,
/// O(m s #F) for V; memory a second s × #F matrix. Quality of the approximation: see
/// TestSpectralSegmentation (NystromVectorsAreOrthonormalAndCloseToExact: eigenvalues within
/// 0.02 of the exact ones and the Fiedler vector within 0.98 on a 600-face dumbbell with 60
/// landmarks). The two methods on the 76 PSB models (part-aware metric, k from the benchmark,
/// Rand Index error): OneShot 0.132 (σ = 0.2) / 0.139 (σ = 0.25); LandmarkProduct 0.147
/// (σ = 0.15), 0.152 (0.25), 0.156 (0.35).
/// @param m number of eigenpairs wanted (capped by s; fewer come back when spurious ones
///        were skipped)
SpectralEmbedding ComputeSpectralEmbedding(const LandmarkDistances& landmarkDistances,
  const SpectralSegmentationParameters& params, int m);

/// Number of parts from the eigengap: the k in [2, maxParts] with the largest gap by
/// `criterion` (1-based, decreasing eigenvalues; ties: the smaller k). Needs maxParts + 1
/// eigenvalues (fewer: the range is cut to what is there, minimum result 1).
int EigengapNumberOfParts(const Eigen::VectorXd& eigenvalues, int maxParts,
  EigengapCriterion criterion = EigengapCriterion::Difference);

/// Row-major point set for KMeans (one point per row).
using PointMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct KMeansResult
{
  std::vector<int> labels;
  PointMatrix centers;
  /// sum of squared distances of the points to their centre
  double inertia = 0.0;
};

/// Lloyd k-means (Hamerly-accelerated) with k-means++ seeding (Arthur & Vassilvitskii 2007):
/// `restarts` runs with seeds seed, seed + 1, …, the lowest inertia wins (ties: the earlier
/// run). With more than 4096 points the restarts run on every ⌈n/4096⌉-th point and the
/// winner's centres start one final Lloyd run on all points (the restarts only have to find a
/// good basin; this keeps k-means at a few tens of ms on 50K faces). Restarts run in parallel,
/// each one sequentially, so the result does not depend on the thread count. An empty cluster
/// is re-seeded with the point farthest from its centre.
/// @pre 1 <= k <= points.rows(), restarts >= 1 (std::invalid_argument otherwise).
KMeansResult KMeans(const PointMatrix& points, int k, int restarts, unsigned seed,
  int maxIterations = 100, int numberOfThreads = 0);

/// Result of SpectralSegmentation().
struct SpectralSegmentationResult
{
  /// part id of every face in [0, numberOfParts); every part is edge-connected
  std::vector<int> labels;
  /// parts after post-processing (can differ from clusterCount: a cluster split into several
  /// large pieces gives several parts, a tiny one is merged away)
  int numberOfParts = 0;
  /// k given or chosen by the eigengap, used for k-means
  int clusterCount = 0;
  /// leading eigenvalues of the normalised affinity (maxParts + 1 of them, or fewer)
  Eigen::VectorXd eigenvalues;
  std::vector<int> landmarks;
  double sigma = 0.0;
  bool exact = false;
  /// faces made movable for the boundary cut, and those whose label the cut changed
  int fuzzyFaces = 0;
  int refinedFaces = 0;
  /// faces of degenerate (below minPartAreaFraction) k-means clusters, set aside and re-assigned
  /// to the nearest centre of a re-run without them (see SpectralSegmentation())
  int outlierFaces = 0;
};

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

/// k-means on the row-normalised first k columns of `vectors` (the leading eigenvectors) (Ng, Jordan, Weiss 2001) of the faces
/// that have an embedding (others get label -1), and the faces whose embedding is ambiguous
/// (SpectralSegmentationParameters::refineEpsilon).
///
/// Degenerate clusters: a cluster whose faces cover less than minPartAreaFraction of the area
/// would be merged into a neighbour by MergeSmallIslands() and leave fewer parts than k. Such
/// clusters are embedding outliers (a handful of faces whose rays all missed, a sliver where the
/// Nyström approximation is poor: PSB 322 came out in one piece because k-means at k = 2 spent
/// its second centre on 5 such faces). Their faces are set aside and k-means re-runs on the
/// others (at most kOutlierRounds times); the set-aside faces then take the nearest centre.
/// Uses kmeansRestarts, seed, kmeansMaxIterations, numberOfThreads, refineEpsilon and
/// minPartAreaFraction of `params`; `areas` has one entry per row.
EmbeddingClusters ClusterSpectralEmbedding(const Eigen::MatrixXd& vectors, int k,
  const Eigen::VectorXd& areas, const SpectralSegmentationParameters& params);

/// Spectral segmentation of a mesh from the distances of the metric given by `weights`
/// (Liu & Zhang 2004; paper §5.1): landmark distances → affinity → normalised affinity →
/// leading k eigenvectors → row-normalised embedding (Ng, Jordan, Weiss) → k-means →
/// optional minimum-cut refinement of the boundaries → MergeSmallIslands.
/// @param geometry face areas (island merging) and normals/centroids (cut capacities)
/// @pre weights.size() == graph.NumberOfEdges(), weights finite and >= 0;
///      geometry of graph.numberOfFaces >= 1 faces; numberOfParts in [0, #F], maxParts >= 2,
///      numberOfLandmarks >= 1, sigmaScale > 0, kmeansRestarts >= 1 (std::invalid_argument).
/// Progress: landmarks 0–0.6, embedding –0.8, k-means –0.95, post-processing –1.
SpectralSegmentationResult SpectralSegmentation(const DualGraph& graph,
  const FaceGeometry& geometry, const Eigen::VectorXd& weights,
  const SpectralSegmentationParameters& params = SpectralSegmentationParameters(),
  const ProgressCallback& progress = nullptr);

} // namespace partaware
