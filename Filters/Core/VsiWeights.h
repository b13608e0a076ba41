// PartAware core: edge weights of the VSI graph G_V and of the SDF graph (paper §4.3). VTK-free.
#pragma once

#include "DualGraph.h"
#include "VolumetricShapeImage.h"

namespace partaware
{

/// Where the Gaussian of the outlier weighting is fitted, and what happens to the outliers.
enum class VsiGaussianFit
{
  /// mu, sigma of the m/2 values d_k of the edge itself, Gaussian weights, outliers dropped
  /// (the most literal reading).
  PerEdge,
  /// mu, sigma of all d_k of all edges pooled, Gaussian weights, outliers dropped.
  Global,
  /// No weighting: the plain mean of the d_k (an ablation of the paper's outlier weighting).
  None,
  /// mu, sigma of all d_k of all edges pooled; values above mu + c sigma are clipped to it
  /// (not dropped) and the mean of the clipped values is taken. The default: the best on the
  /// segmentation benchmark (see VsiWeights()).
  Clipped
};

/// Parameters of VsiWeights().
struct VsiWeightParameters
{
  VsiGaussianFit fit = VsiGaussianFit::Clipped;
  /// c: values with d_k > mu + c sigma are outliers (paper: 2), dropped or clipped; >= 0.
  double outlierDeviations = 2.0;
  /// Despeckle the reaches before differencing: replace every face's reach of pair k by the
  /// median of that reach over the face and its edge-adjacent faces (present values only),
  /// this many passes (>= 0; 0 = off, the default). See MedianFilterReaches() and the
  /// measurements below.
  int medianRings = 0;
  /// Clipped only: a d_k above the limit L counts as L + clipSlope (d_k - L); 0 = hard clip,
  /// 1 = no clip. In [0, 1].
  double clipSlope = 0.0;

  /// OpenMP threads, >= 0; 0 = the OpenMP default. Results do not depend on it.
  int numberOfThreads = 0;
};

/// The VSI difference of two faces (paper §4.3, the formula after Figure 7; the text is
/// garbled by OCR, this is our reading):
///
///     d_k = (l_i^(k) - l_j^(k))^2                 for the K pairs k with both reaches present
///     w_k = exp(-(d_k - mu)^2 / (2 sigma^2))      if d_k <= mu + c sigma, else 0   (c = 2)
///     diff(S_i, S_j) = sum_k w_k d_k / sum_k w_k
///
/// with mu and sigma the mean and the (population, 1/K) standard deviation of the d_k. The
/// paper "fit[s] a Gaussian to the distribution of such values" so that "values are weighted
/// based on their frequencies" and "outliers falling two deviations above the mean are
/// ignored"; the normalisation by sum_k w_k makes diff a weighted mean of the d_k, so it keeps
/// their unit (length^2) and does not depend on how many pairs are present.
///
/// Special cases: K = 0 returns NaN (VsiWeights() then substitutes, see there); sigma = 0
/// (all d_k equal, including identical VSIs) returns mu, the limit of the formula. With
/// sigma > 0 at least one d_k <= mu exists, so sum_k w_k > 0.
///
/// With `mu`/`sigma` given (>= 0, i.e. a global fit) they are used instead of the edge's own;
/// if then every d_k is an outlier (sum_k w_k = 0) the plain mean of the d_k is returned: the
/// edge is unusual as a whole, which is information to keep rather than to zero.
///
/// With `clipOutliers` (VsiGaussianFit::Clipped) no Gaussian weights are used: the result is
/// the plain mean of min(d_k, mu + c sigma).
double VsiDifference(const double* reachesI, const double* reachesJ, int pairs,
  double outlierDeviations = 2.0, double mu = -1.0, double sigma = -1.0,
  bool clipOutliers = false, double clipSlope = 0.0);

/// Edge weights of the VSI graph G_V: VsiDifference() of the two faces of every dual edge
/// (paper §4.3), in the order of graph.edges, with the fit chosen by `parameters.fit`:
///
/// - PerEdge, the most literal reading: "such values" are the m/2 d_k of one pair of VSIs, and
///   the weighting is a robust mean that ignores the few ray pairs that slip through a gap or
///   graze an edge.
/// - Global: mu and sigma of all d_k pooled describe the typical (smooth, inside-a-part) edge;
///   a d_k above mu + c sigma is dropped, unless all of an edge's are (then the plain mean).
/// - Clipped (default): the same pooled fit, but a d_k above the limit L = mu + c sigma counts
///   as L:  diff = (1/K) sum_k min(d_k, L). One ray pair that slips through a gap then adds at
///   most L / K, while a change shared by many pairs (a part boundary) still adds up; dropping
///   instead (Global) also removes the boundaries where only some pairs change.
/// - None: the plain mean of the d_k.
///
/// Measured (Testing/Benchmark/RESULTS-segmentation.md, 76 PSB meshes, spectral, sigma 0.3,
/// 200 landmarks): Rand Index error Clipped 0.109, Clipped with c = 3 0.112, Global 0.135 (the
/// same run); None 0.160 and PerEdge 0.156 in earlier runs (300 landmarks, Clipped 0.114 there).
/// The median filter of the reaches (medianRings, MedianFilterReaches()) makes None usable —
/// 0.122 instead of 0.160: most of what the outlier rules remove is single-face spikes — but
/// does not help Clipped (0.115 with c = 3); a clip slope costs (0.117 / 0.114 / 0.121 for
/// 0.1 / 0.2 / 0.3 with the median filter, 0.116 for 0.2 without). Both stay off by default. Clipped is also the best for part-aware sampling (RESULTS-sampling.md), but
/// not for retrieval or registration, which keep Global (vtkPartAwareShapeDistribution,
/// SpectralRegistrationParameters::vsiFit; RESULTS-retrieval.md, RESULTS-registration.md). The flat boundary of the T shape (TestVsiWeights, boundary / inside mean
/// weight): None 15, PerEdge 3.2, Clipped 2.9, Global 1.2 — across the flat junction only the
/// one or two ray pairs at zero elevation switch between a post chord and a bar chord, a
/// minority that every outlier rule trims; None keeps it whole but is the weakest on the
/// benchmark (noise of single pairs passes through unchecked). With the median filter, None
/// keeps the T's contrast (17.9) and segments the benchmark at 0.122 (Clipped: 0.109).
///
/// Edges without any pair with both reaches present get the mean weight of the other edges
/// (0 when there are none): a neutral value, neither a wall nor a shortcut.
/// @pre reaches is #F by m/2 with #F = graph.numberOfFaces (std::invalid_argument otherwise).
Eigen::VectorXd VsiWeights(const ReachMatrix& reaches, const DualGraph& graph,
  const VsiWeightParameters& parameters = VsiWeightParameters());

/// Per-pair median filter of the reaches over the dual graph: result(f, k) = the median of
/// reaches(g, k) over g in {f} and the faces sharing an edge with f, NaN (missing) values left
/// out (NaN when all are missing); `passes` times. A median keeps a step — a part boundary,
/// where the reaches of a pair are consistent on either side — exactly where it is, and
/// removes a spike of one face (a ray pair that slips through a gap or grazes an edge), which
/// a mean (Laplacian smoothing) would spread instead. Deterministic, thread-count independent.
/// @pre reaches.rows() == graph.numberOfFaces, passes >= 0 (std::invalid_argument otherwise).
ReachMatrix MedianFilterReaches(
  const ReachMatrix& reaches, const DualGraph& graph, int passes = 1, int numberOfThreads = 0);

/// Edge weights of the SDF graph of the paper's Figure 7: |sdf(f_i) - sdf(f_j)| per dual edge,
/// with sdf the shape diameters (ReferencePoints::diameters), in the order of graph.edges.
/// @pre diameters.size() == graph.numberOfFaces, all finite (std::invalid_argument otherwise).
Eigen::VectorXd SdfWeights(const Eigen::VectorXd& diameters, const DualGraph& graph);

} // namespace partaware
