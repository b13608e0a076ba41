// PartAware core, private (not installed): the histogram distances the retrieval benchmark
// compares HistogramDistance() (L1) with, and the shape distribution of an embedding of the
// faces, which gives D2 and the diffusion baseline (Testing/Benchmark/BenchRetrieval.cpp;
// docs/results-retrieval.md).
#pragma once

#include "ShapeDistribution.h"

#include <string>
#include <vector>

namespace partaware
{

/// The shape distribution of the Euclidean distances between the sampled faces' points
/// (points.row(f) for face f, any dimension), normalised and binned as
/// ComputeShapeDistribution() (same samples for the same seed): the face centroids give D2, the
/// diffusion embedding (DiffusionEmbedding::coordinates) the diffusion distance's. With
/// `componentOfFace`, pairs in different components are skipped and counted, as the graph
/// metrics do. Throws std::invalid_argument for invalid parameters or sizes.
ShapeDistribution ComputeEmbeddingShapeDistribution(const FaceGeometry& geometry,
  const Eigen::Ref<const PointMatrix>& points, const std::vector<int>* componentOfFace,
  const ShapeDistributionParameters& params, const ProgressCallback& progress = nullptr);

/// Distances between two histograms of the same size (p, q normalised to sum 1):
/// - EMD: the 1-D earth mover's distance, sum_k |P_k - Q_k| * binWidth with P, Q the cumulative
///   sums (the L1 distance of the CDFs), in units of the mean pair distance when binWidth = R/B;
///   in [0, R]. A small shift of mass costs little, so it is the most stable under remeshing
///   (the invariance tests use it);
/// - L1: sum_k |p_k - q_k|, in [0, 2] (HistogramDistance);
/// - ChiSquare: 1/2 sum_k (p_k - q_k)^2 / (p_k + q_k) over bins where p_k + q_k > 0, in [0, 1].
enum class HistogramMetric
{
  EMD,
  L1,
  ChiSquare
};

/// Throws std::invalid_argument when the sizes differ or are 0, or a value is not finite.
double CompareHistograms(const std::vector<double>& p, const std::vector<double>& q,
  HistogramMetric metric, double binWidth = 1.0);

/// "emd", "l1", "chi2" (std::invalid_argument otherwise) and back.
HistogramMetric HistogramMetricFromName(const std::string& name);
std::string HistogramMetricName(HistogramMetric metric);

} // namespace partaware
