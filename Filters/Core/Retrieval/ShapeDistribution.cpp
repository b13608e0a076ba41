#include "ShapeDistributionInternal.h"

#include "Parallel.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <sstream>
#include <stdexcept>
#include <tuple>

namespace partaware
{

std::string ShapeDistributionParameters::Validate() const
{
  std::ostringstream msg;
  if (this->numberOfSamples < 2 || this->numberOfSamples > 10000)
    msg << "the number of samples must lie in [2, 10000], not " << this->numberOfSamples;
  else if (this->numberOfBins < 1 || this->numberOfBins > 10000)
    msg << "the number of bins must lie in [1, 10000], not " << this->numberOfBins;
  else if (!(this->range > 0.0 && this->range <= 1000.0))
    msg << "the histogram range must lie in (0, 1000], not " << this->range;
  else if (this->numberOfThreads < 0)
    msg << "the number of threads must be >= 0, not " << this->numberOfThreads;
  return msg.str();
}

std::vector<int> SampleFacesByArea(const FaceGeometry& geometry, int count, std::uint64_t seed)
{
  if (count < 1)
    throw std::invalid_argument("SampleFacesByArea: the number of samples must be >= 1");
  const int nf = static_cast<int>(geometry.areas.size());
  // canonical order: by centroid, then area, then index (the index only breaks exact ties)
  std::vector<int> order(nf);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const auto key = [&](int f) {
      return std::make_tuple(geometry.centroids(f, 0), geometry.centroids(f, 1),
        geometry.centroids(f, 2), geometry.areas[f]);
    };
    const auto ka = key(a), kb = key(b);
    return ka != kb ? ka < kb : a < b;
  });
  std::vector<double> cumulative(nf);
  double total = 0.0;
  for (int i = 0; i < nf; ++i)
  {
    const double a = geometry.areas[order[i]];
    total += (std::isfinite(a) && a > 0.0) ? a : 0.0;
    cumulative[i] = total;
  }
  if (!(total > 0.0) || !std::isfinite(total))
    throw std::invalid_argument("the mesh has no area to sample faces from");
  std::mt19937_64 engine(seed);
  std::vector<int> samples(count);
  for (int s = 0; s < count; ++s)
  {
    // 53 random bits -> [0, 1), the same on every standard library (unlike
    // std::uniform_real_distribution)
    const double u = static_cast<double>(engine() >> 11) * (1.0 / 9007199254740992.0);
    const double target = u * total;
    auto it = std::upper_bound(cumulative.begin(), cumulative.end(), target);
    if (it == cumulative.end())
      --it;
    int i = static_cast<int>(it - cumulative.begin());
    while (i > 0 && cumulative[i] == cumulative[i - 1]) // never land on a zero-area face
      --i;
    samples[s] = order[i];
  }
  return samples;
}

namespace
{

/// rows[i] holds the distances from sample i to samples i+1 .. S-1. Leaves out (and counts) the
/// infinite ones, normalises the others by their mean and bins them.
ShapeDistribution MakeHistogram(std::vector<int> samples,
  const std::vector<std::vector<double>>& rows, const ShapeDistributionParameters& params)
{
  ShapeDistribution out;
  out.samples = std::move(samples);
  double sum = 0.0;
  for (const auto& row : rows)
    for (double d : row)
    {
      if (std::isfinite(d))
      {
        sum += d;
        ++out.numberOfPairs;
      }
      else
        ++out.numberOfSkippedPairs;
    }
  if (out.numberOfPairs == 0)
    throw std::invalid_argument(
      "no pair of sampled faces lies in one connected component: the shape distribution is empty");
  out.meanDistance = sum / static_cast<double>(out.numberOfPairs);
  if (!(out.meanDistance > 0.0) || !std::isfinite(out.meanDistance))
    throw std::invalid_argument(
      "the mean distance between the sampled faces is 0 or not finite: cannot normalise the "
      "shape distribution");
  const int bins = params.numberOfBins;
  const double scale = bins / (params.range * out.meanDistance);
  std::vector<long long> counts(bins, 0);
  for (const auto& row : rows)
    for (double d : row)
    {
      if (!std::isfinite(d))
        continue;
      const double x = d * scale;
      int k = static_cast<int>(x);
      if (x >= bins)
      {
        k = bins - 1;
        if (d > params.range * out.meanDistance)
          ++out.numberOfPairsBeyondRange;
      }
      ++counts[std::max(0, k)];
    }
  out.frequency.resize(bins);
  out.binCenters.resize(bins);
  for (int k = 0; k < bins; ++k)
  {
    out.frequency[k] = static_cast<double>(counts[k]) / static_cast<double>(out.numberOfPairs);
    out.binCenters[k] = (k + 0.5) * params.range / bins;
  }
  return out;
}

void CheckParameters(const FaceGeometry& geometry, const ShapeDistributionParameters& params)
{
  const std::string invalid = params.Validate();
  if (!invalid.empty())
    throw std::invalid_argument(invalid);
  if (geometry.areas.size() == 0)
    throw std::invalid_argument("the mesh has no faces");
}

} // namespace

ShapeDistribution ComputeShapeDistribution(const FaceGeometry& geometry, const ShortestPaths& paths,
  const ShapeDistributionParameters& params, const ProgressCallback& progress)
{
  CheckParameters(geometry, params);
  if (paths.NumberOfNodes() != geometry.areas.size())
    throw std::invalid_argument("ComputeShapeDistribution: the graph does not match the mesh");
  std::vector<int> samples = SampleFacesByArea(geometry, params.numberOfSamples, params.seed);
  const int s = static_cast<int>(samples.size());
  ReportProgress(progress, 0.0);
  // row i: distances from sample i to samples i+1 .. s-1
  std::vector<std::vector<double>> rows(s);
  // one sample a chunk; an exception (bad_alloc) reaches the caller
  internal::ParallelChunks(s, 1, internal::ThreadCount(params.numberOfThreads), progress, 0.0,
    0.95, [&](int begin, int end) {
      for (int i = begin; i < end; ++i)
      {
        const std::vector<double> d = paths.Distances({ samples[i] });
        rows[i].resize(s - i - 1);
        for (int j = i + 1; j < s; ++j)
          rows[i][j - i - 1] = d[samples[j]];
      }
    });
  ShapeDistribution out = MakeHistogram(std::move(samples), rows, params);
  ReportProgress(progress, 1.0);
  return out;
}

ShapeDistribution ComputeEmbeddingShapeDistribution(const FaceGeometry& geometry,
  const Eigen::Ref<const PointMatrix>& points, const std::vector<int>* componentOfFace,
  const ShapeDistributionParameters& params, const ProgressCallback& progress)
{
  CheckParameters(geometry, params);
  const Eigen::Index faces = geometry.areas.size();
  if (points.rows() != faces ||
    (componentOfFace && componentOfFace->size() != static_cast<std::size_t>(faces)))
  {
    throw std::invalid_argument(
      "ComputeEmbeddingShapeDistribution: one point and one component per face expected");
  }
  std::vector<int> samples = SampleFacesByArea(geometry, params.numberOfSamples, params.seed);
  ReportProgress(progress, 0.0);
  const int s = static_cast<int>(samples.size());
  std::vector<std::vector<double>> rows(s);
  for (int i = 0; i < s; ++i)
  {
    rows[i].reserve(s - i - 1);
    for (int j = i + 1; j < s; ++j)
    {
      const bool apart =
        componentOfFace && (*componentOfFace)[samples[i]] != (*componentOfFace)[samples[j]];
      rows[i].push_back(apart ? std::numeric_limits<double>::infinity()
                              : (points.row(samples[i]) - points.row(samples[j])).norm());
    }
  }
  ShapeDistribution out = MakeHistogram(std::move(samples), rows, params);
  ReportProgress(progress, 1.0);
  return out;
}

ShapeDistribution ComputeD2ShapeDistribution(const FaceGeometry& geometry,
  const ShapeDistributionParameters& params, const ProgressCallback& progress)
{
  return ComputeEmbeddingShapeDistribution(
    geometry, geometry.centroids, nullptr, params, progress);
}

double CompareHistograms(const std::vector<double>& p, const std::vector<double>& q,
  HistogramMetric metric, double binWidth)
{
  if (p.empty() || p.size() != q.size())
    throw std::invalid_argument("CompareHistograms: the histograms must have the same, non-zero "
                                "number of bins");
  if (!(binWidth > 0.0) || !std::isfinite(binWidth))
    throw std::invalid_argument("CompareHistograms: the bin width must be positive");
  double result = 0.0, cp = 0.0, cq = 0.0;
  for (size_t k = 0; k < p.size(); ++k)
  {
    if (!std::isfinite(p[k]) || !std::isfinite(q[k]))
      throw std::invalid_argument("CompareHistograms: a frequency is not finite");
    switch (metric)
    {
      case HistogramMetric::EMD:
        cp += p[k];
        cq += q[k];
        result += std::abs(cp - cq) * binWidth;
        break;
      case HistogramMetric::L1:
        result += std::abs(p[k] - q[k]);
        break;
      case HistogramMetric::ChiSquare:
        if (p[k] + q[k] > 0.0)
          result += 0.5 * (p[k] - q[k]) * (p[k] - q[k]) / (p[k] + q[k]);
        break;
    }
  }
  return result;
}

double HistogramDistance(const std::vector<double>& p, const std::vector<double>& q)
{
  return CompareHistograms(p, q, HistogramMetric::L1);
}

HistogramMetric HistogramMetricFromName(const std::string& name)
{
  if (name == "emd")
    return HistogramMetric::EMD;
  if (name == "l1")
    return HistogramMetric::L1;
  if (name == "chi2")
    return HistogramMetric::ChiSquare;
  throw std::invalid_argument("unknown histogram distance '" + name + "' (emd, l1 or chi2)");
}

std::string HistogramMetricName(HistogramMetric metric)
{
  switch (metric)
  {
    case HistogramMetric::EMD:
      return "emd";
    case HistogramMetric::L1:
      return "l1";
    case HistogramMetric::ChiSquare:
      return "chi2";
  }
  return "emd";
}

} // namespace partaware
