// PartAware core: edge weights of the VSI and SDF graphs (paper §4.3).
#include "VsiWeightsInternal.h"

#include "Parallel.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace partaware
{
namespace
{

using internal::ParallelChunks;
using internal::ThreadCount;

/// Edges or faces a chunk of the parallel loops holds: its scratch is allocated once a chunk,
/// inside ParallelChunks, so that an allocation failure is an exception of the call.
constexpr int kChunk = 1024;

/// Squared reach differences d_k of the pairs present in both VSIs; returns their number.
/// With `weights` (per pair), c receives the weights of the pairs kept, in the same order.
int SquaredDifferences(const double* a, const double* b, int pairs, double* d,
  const double* weights = nullptr, double* c = nullptr)
{
  int count = 0;
  for (int k = 0; k < pairs; ++k)
  {
    if (!std::isnan(a[k]) && !std::isnan(b[k]))
    {
      const double delta = double(a[k]) - double(b[k]);
      if (weights)
      {
        c[count] = weights[k];
      }
      d[count++] = delta * delta;
    }
  }
  return count;
}

/// The Gaussian-weighted mean of d[0..count) for a fit (mu, sigma), each term also weighted by
/// c[k] (1 when c is null); see VsiDifference().
double WeightedMean(const double* d, const double* c, int count, double mu, double sigma,
  double deviations, bool clipOutliers, double clipSlope)
{
  auto pairWeight = [c](int k) { return c ? c[k] : 1.0; };
  double total = 0.0;
  for (int k = 0; k < count; ++k)
  {
    total += pairWeight(k);
  }
  if (!(total > 0.0))
  {
    return std::numeric_limits<double>::quiet_NaN();
  }
  if (!(sigma > 0.0))
  {
    double sum = 0.0;
    for (int k = 0; k < count; ++k)
    {
      sum += pairWeight(k) * d[k];
    }
    return sum / total; // = mu when the fit is the edge's own and c is null
  }
  const double limit = mu + deviations * sigma;
  const double scale = -0.5 / (sigma * sigma);
  double weighted = 0.0, weights = 0.0, plain = 0.0;
  if (clipOutliers)
  {
    for (int k = 0; k < count; ++k)
    {
      plain += pairWeight(k) * (d[k] <= limit ? d[k] : limit + clipSlope * (d[k] - limit));
    }
    return plain / total;
  }
  for (int k = 0; k < count; ++k)
  {
    plain += pairWeight(k) * d[k];
    if (d[k] <= limit)
    {
      const double w = pairWeight(k) * std::exp(scale * (d[k] - mu) * (d[k] - mu));
      weighted += w * d[k];
      weights += w;
    }
  }
  return weights > 0.0 ? weighted / weights : plain / total;
}

/// x^n by repeated squaring: for a whole power (the default 128 = 2^7) a fraction of
/// std::pow's time, equal to it within a few units in the last place.
double WholePower(double x, unsigned n)
{
  double result = 1.0;
  for (; n > 0; n >>= 1)
  {
    if (n & 1u)
    {
      result *= x;
    }
    x *= x;
  }
  return result;
}

/// The pair weights (1 - (d_k . u)^2)^p of VsiWeightParameters::crossSectionPower for the step
/// u from centroid i to centroid j (directions: the first of each pair, SphereDirections()).
void CrossSectionWeights(const Points& directions, const Points& centroids, int i, int j,
  double power, double* w)
{
  Eigen::RowVector3d u = centroids.row(j) - centroids.row(i);
  const double length = u.norm();
  const int pairs = static_cast<int>(directions.rows() / 2);
  const bool whole = power == std::floor(power) && power <= 65536.0;
  for (int k = 0; k < pairs; ++k)
  {
    const double c = length > 0.0 ? directions.row(2 * k).dot(u) / length : 0.0;
    const double x = std::max(0.0, 1.0 - c * c);
    w[k] = whole ? WholePower(x, static_cast<unsigned>(power)) : std::pow(x, power);
  }
}

/// For every dual edge e: sums[e] = the sum of term(d) over the squared differences d of its
/// usable pairs (SquaredDifferences), counts[e] (when given) their number. Each edge is summed
/// on its own, in pair order, so the result does not depend on the number of threads.
template <class Term>
void EdgeSums(const ReachMatrix& reaches, const DualGraph& graph, int threads, Term term,
  Eigen::VectorXd& sums, Eigen::VectorXi* counts)
{
  const int edges = graph.NumberOfEdges();
  const int pairs = static_cast<int>(reaches.cols());
  ParallelChunks(edges, kChunk, threads, ProgressCallback(), 0.0, 1.0, [&](int begin, int end) {
    std::vector<double> d(pairs);
    for (int e = begin; e < end; ++e)
    {
      const int count = SquaredDifferences(reaches.row(graph.edges[e][0]).data(),
        reaches.row(graph.edges[e][1]).data(), pairs, d.data());
      double sum = 0.0;
      for (int k = 0; k < count; ++k)
      {
        sum += term(d[k]);
      }
      sums[e] = sum;
      if (counts)
      {
        (*counts)[e] = count;
      }
    }
  });
}

/// Median of v[0..n) (n >= 1), the mean of the two middle values for even n; reorders v.
double Median(double* v, int n)
{
  std::sort(v, v + n);
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

} // namespace

ReachMatrix MedianFilterReaches(
  const ReachMatrix& reaches, const DualGraph& graph, int passes, int numberOfThreads)
{
  if (reaches.rows() != graph.numberOfFaces)
  {
    throw std::invalid_argument("MedianFilterReaches: expected one VSI per face (" +
      std::to_string(graph.numberOfFaces) + "), got " + std::to_string(reaches.rows()));
  }
  if (passes < 0 || numberOfThreads < 0)
  {
    throw std::invalid_argument("MedianFilterReaches: passes and numberOfThreads must be >= 0");
  }
  if (graph.offsets.size() != static_cast<std::size_t>(graph.numberOfFaces) + 1)
  {
    DualGraph withAdjacency = graph; // a hand-made graph without its CSR adjacency
    BuildAdjacency(withAdjacency);
    return MedianFilterReaches(reaches, withAdjacency, passes, numberOfThreads);
  }
  const int threads = ThreadCount(numberOfThreads);
  const int faces = graph.numberOfFaces;
  const int pairs = static_cast<int>(reaches.cols());
  ReachMatrix current = reaches;
  ReachMatrix next(faces, pairs);
  for (int pass = 0; pass < passes; ++pass)
  {
    ParallelChunks(faces, kChunk, threads, ProgressCallback(), 0.0, 1.0, [&](int begin, int end) {
      std::vector<double> values;
      for (int f = begin; f < end; ++f)
      {
        for (int k = 0; k < pairs; ++k)
        {
          values.clear();
          const double own = current(f, k);
          if (!std::isnan(own))
          {
            values.push_back(own);
          }
          for (int a = graph.offsets[f]; a < graph.offsets[f + 1]; ++a)
          {
            const double v = current(graph.Opposite(graph.adjacentEdges[a], f), k);
            if (!std::isnan(v))
            {
              values.push_back(v);
            }
          }
          next(f, k) = values.empty() ? std::numeric_limits<double>::quiet_NaN()
                                      : Median(values.data(), static_cast<int>(values.size()));
        }
      }
    });
    current.swap(next);
  }
  return current;
}

double VsiDifference(const double* reachesI, const double* reachesJ, int pairs,
  double outlierDeviations, double mu, double sigma, bool clipOutliers, double clipSlope,
  const double* pairWeights, std::vector<double>* scratch)
{
  if (pairs < 0 || (pairs > 0 && (!reachesI || !reachesJ)))
  {
    throw std::invalid_argument("VsiDifference: invalid reach arrays");
  }
  if (!(outlierDeviations >= 0.0))
  {
    throw std::invalid_argument("VsiDifference: outlierDeviations must be >= 0");
  }
  std::vector<double> own;
  std::vector<double>& buffer = scratch ? *scratch : own;
  buffer.resize(2 * static_cast<std::size_t>(pairs));
  double* const d = buffer.data();
  double* const c = d + pairs;
  const int count = SquaredDifferences(reachesI, reachesJ, pairs, d, pairWeights, c);
  const double* kept = pairWeights ? c : nullptr;
  if (count == 0)
  {
    return std::numeric_limits<double>::quiet_NaN();
  }
  if (mu < 0.0 || sigma < 0.0)
  {
    double sum = 0.0;
    for (int k = 0; k < count; ++k)
    {
      sum += d[k];
    }
    mu = sum / count;
    double squares = 0.0;
    for (int k = 0; k < count; ++k)
    {
      squares += (d[k] - mu) * (d[k] - mu);
    }
    sigma = std::sqrt(squares / count);
    // Rounding can leave a tiny sigma for equal values: treat sigma below 1e-12 mu as zero.
    if (sigma <= 1e-12 * mu)
    {
      sigma = 0.0;
    }
    if (sigma == 0.0)
    {
      return WeightedMean(d, kept, count, mu, 0.0, outlierDeviations, false, 0.0);
    }
  }
  if (!(clipSlope >= 0.0 && clipSlope <= 1.0))
  {
    throw std::invalid_argument("VsiDifference: clipSlope must lie in [0, 1]");
  }
  return WeightedMean(d, kept, count, mu, sigma, outlierDeviations, clipOutliers, clipSlope);
}

VsiWeightTuning ToTuning(const VsiWeightParameters& parameters)
{
  VsiWeightTuning tuning;
  tuning.numberOfThreads = parameters.numberOfThreads;
  tuning.crossSectionPower = parameters.crossSectionPower;
  switch (parameters.weighting)
  {
    case VsiWeighting::Clipped:
      tuning.fit = VsiGaussianFit::Clipped;
      break;
    case VsiWeighting::Global:
      tuning.fit = VsiGaussianFit::Global;
      break;
    case VsiWeighting::Median:
      tuning.fit = VsiGaussianFit::None;
      tuning.medianRings = 1;
      break;
  }
  return tuning;
}

Eigen::VectorXd VsiWeights(
  const ReachMatrix& reaches, const DualGraph& graph, const VsiWeightParameters& parameters)
{
  return VsiWeights(reaches, graph, ToTuning(parameters));
}

Eigen::VectorXd VsiWeights(const ReachMatrix& reaches, const DualGraph& graph,
  const Points& centroids, const VsiWeightParameters& parameters)
{
  VsiWeightTuning tuning = ToTuning(parameters);
  tuning.centroids = &centroids;
  return VsiWeights(reaches, graph, tuning);
}

Eigen::VectorXd VsiWeights(
  const ReachMatrix& reaches, const DualGraph& graph, const VsiWeightTuning& parameters)
{
  if (reaches.rows() != graph.numberOfFaces)
  {
    throw std::invalid_argument("VsiWeights: expected one VSI per face (" +
      std::to_string(graph.numberOfFaces) + "), got " + std::to_string(reaches.rows()));
  }
  if (!(parameters.outlierDeviations >= 0.0))
  {
    throw std::invalid_argument("VsiWeights: outlierDeviations must be >= 0");
  }
  if (parameters.numberOfThreads < 0)
  {
    throw std::invalid_argument("VsiWeights: numberOfThreads must be >= 0");
  }
  if (parameters.medianRings < 0)
  {
    throw std::invalid_argument("VsiWeights: medianRings must be >= 0");
  }
  if (!(parameters.clipSlope >= 0.0 && parameters.clipSlope <= 1.0))
  {
    throw std::invalid_argument("VsiWeights: clipSlope must lie in [0, 1]");
  }
  if (!(parameters.crossSectionPower >= 0.0))
  {
    throw std::invalid_argument("VsiWeights: crossSectionPower must be >= 0");
  }
  if (parameters.centroids && parameters.centroids->rows() != graph.numberOfFaces)
  {
    throw std::invalid_argument("VsiWeights: expected one centroid per face (" +
      std::to_string(graph.numberOfFaces) + "), got " +
      std::to_string(parameters.centroids->rows()));
  }
  const int threads = ThreadCount(parameters.numberOfThreads);
  const int edges = graph.NumberOfEdges();
  const int pairs = static_cast<int>(reaches.cols());
  for (const auto& e : graph.edges)
  {
    if (e[0] < 0 || e[1] < 0 || e[0] >= graph.numberOfFaces || e[1] >= graph.numberOfFaces)
    {
      throw std::invalid_argument("VsiWeights: dual edge with a face index out of range");
    }
  }
  if (parameters.medianRings > 0)
  {
    VsiWeightTuning plain = parameters;
    plain.medianRings = 0;
    return VsiWeights(MedianFilterReaches(reaches, graph, parameters.medianRings, threads),
      graph, plain);
  }

  double mu = -1.0, sigma = -1.0;
  if (parameters.fit == VsiGaussianFit::Global || parameters.fit == VsiGaussianFit::Clipped)
  {
    // Pooled mean and deviation; per-edge partial sums, added in edge order (deterministic).
    Eigen::VectorXd sums(edges), squares(edges);
    Eigen::VectorXi counts(edges);
    EdgeSums(reaches, graph, threads, [](double d) { return d; }, sums, &counts);
    double total = 0.0;
    long long n = 0;
    for (int e = 0; e < edges; ++e)
    {
      total += sums[e];
      n += counts[e];
    }
    if (n > 0)
    {
      mu = total / n;
      EdgeSums(
        reaches, graph, threads, [mu](double d) { return (d - mu) * (d - mu); }, squares, nullptr);
      double pooled = 0.0;
      for (int e = 0; e < edges; ++e)
      {
        pooled += squares[e];
      }
      sigma = std::sqrt(pooled / n);
    }
  }

  if (parameters.fit == VsiGaussianFit::None)
  {
    sigma = 0.0; // WeightedMean() with sigma = 0 is the plain mean
    mu = 0.0;
  }
  const bool crossSection = parameters.centroids && parameters.crossSectionPower > 0.0;
  const Points directions = crossSection ? SphereDirections(2 * pairs) : Points();
  Eigen::VectorXd weights(edges);
  ParallelChunks(edges, kChunk, threads, ProgressCallback(), 0.0, 1.0, [&](int begin, int end) {
    std::vector<double> scratch;
    std::vector<double> pairWeights(crossSection ? pairs : 0);
    for (int e = begin; e < end; ++e)
    {
      if (crossSection)
      {
        CrossSectionWeights(directions, *parameters.centroids, graph.edges[e][0],
          graph.edges[e][1], parameters.crossSectionPower, pairWeights.data());
      }
      weights[e] = VsiDifference(reaches.row(graph.edges[e][0]).data(),
        reaches.row(graph.edges[e][1]).data(), pairs, parameters.outlierDeviations, mu, sigma,
        parameters.fit == VsiGaussianFit::Clipped, parameters.clipSlope,
        crossSection ? pairWeights.data() : nullptr, &scratch);
    }
  });
  // Edges without a usable pair: the mean of the others (summed in edge order).
  double sum = 0.0;
  int valid = 0;
  for (int e = 0; e < edges; ++e)
  {
    if (!std::isnan(weights[e]))
    {
      sum += weights[e];
      ++valid;
    }
  }
  const double fallback = valid > 0 ? sum / valid : 0.0;
  for (int e = 0; e < edges; ++e)
  {
    if (std::isnan(weights[e]))
    {
      weights[e] = fallback;
    }
  }
  return weights;
}

Eigen::VectorXd SdfWeights(const Eigen::VectorXd& diameters, const DualGraph& graph)
{
  if (diameters.size() != graph.numberOfFaces)
  {
    throw std::invalid_argument("SdfWeights: expected one diameter per face (" +
      std::to_string(graph.numberOfFaces) + "), got " + std::to_string(diameters.size()));
  }
  if (!diameters.allFinite())
  {
    throw std::invalid_argument("SdfWeights: non-finite diameter");
  }
  Eigen::VectorXd weights(graph.NumberOfEdges());
  for (int e = 0; e < graph.NumberOfEdges(); ++e)
  {
    const int i = graph.edges[e][0], j = graph.edges[e][1];
    if (i < 0 || j < 0 || i >= graph.numberOfFaces || j >= graph.numberOfFaces)
    {
      throw std::invalid_argument("SdfWeights: dual edge with a face index out of range");
    }
    weights[e] = std::abs(diameters[i] - diameters[j]);
  }
  return weights;
}

} // namespace partaware
