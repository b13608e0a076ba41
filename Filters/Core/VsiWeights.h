// PartAware core: edge weights of the VSI graph G_V and of the SDF graph (paper §4.3). VTK-free.
#pragma once

#include "DualGraph.h"
#include "VolumetricShapeImage.h"

namespace partaware
{

/// Where the Gaussian of the outlier weighting is fitted.
enum class VsiGaussianFit
{
  /// mu, sigma of the m/2 values d_k of the edge itself (the literal reading).
  PerEdge,
  /// mu, sigma of all d_k of all edges pooled (the alternative reading; the default: on the
  /// segmentation benchmark, 76 PSB meshes, spectral clustering, it gave Rand Index error 0.134
  /// against 0.156 per edge and 0.163 unweighted — Testing/Benchmark/RESULTS-segmentation.md).
  Global,
  /// No weighting: the plain mean of the d_k (an ablation of the paper's outlier weighting).
  None
};

/// Parameters of VsiWeights().
struct VsiWeightParameters
{
  VsiGaussianFit fit = VsiGaussianFit::Global;
  /// Values with d_k > mu + outlierDeviations * sigma get weight 0 (paper: 2).
  double outlierDeviations = 2.0;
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
double VsiDifference(const float* reachesI, const float* reachesJ, int pairs,
  double outlierDeviations = 2.0, double mu = -1.0, double sigma = -1.0);

/// Edge weights of the VSI graph G_V: VsiDifference() of the two faces of every dual edge
/// (paper §4.3), in the order of graph.edges.
///
/// PerEdge (default) is the most literal reading: "such values" are the m/2 d_k of one pair of
/// VSIs, and the weighting is a robust mean that ignores the few ray pairs that slip through
/// a gap or graze an edge. A Global fit over all edges makes mu and sigma describe the typical
/// (smooth, inside-a-part) edge, and then exactly the large differences at part boundaries,
/// the signal the metric is after, are cut as outliers; None switches the weighting off.
/// Both are kept for comparison. Measured part-boundary contrast (ROC AUC of edges between
/// human segments against edges inside segments, PSB 2 22 82 122 182 202 282 382, default
/// reference points; BenchMetric --contrast): PerEdge 0.909, Global 0.894, None 0.848 (angular
/// weights 0.823). On the synthetic T shape (TestVsiWeights) the order of PerEdge and None
/// flips: there only a minority of the pairs changes across the flat boundary, and the cut at
/// mu + 2 sigma discards such a minority.
///
/// Edges without any pair with both reaches present get the mean weight of the other edges
/// (0 when there are none): a neutral value, neither a wall nor a shortcut.
/// @pre reaches is #F by m/2 with #F = graph.numberOfFaces (std::invalid_argument otherwise).
Eigen::VectorXd VsiWeights(const ReachMatrix& reaches, const DualGraph& graph,
  const VsiWeightParameters& parameters = VsiWeightParameters());

/// Edge weights of the SDF graph of the paper's Figure 7: |sdf(f_i) - sdf(f_j)| per dual edge,
/// with sdf the shape diameters (ReferencePoints::diameters), in the order of graph.edges.
/// @pre diameters.size() == graph.numberOfFaces, all finite (std::invalid_argument otherwise).
Eigen::VectorXd SdfWeights(const Eigen::VectorXd& diameters, const DualGraph& graph);

} // namespace partaware
