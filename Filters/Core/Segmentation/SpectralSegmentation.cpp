#include "SpectralSegmentation.h"

#include "KMeans.h"
#include "Landmarks.h"
#include "PartHierarchy.h"
#include "SegmentationInternal.h"
#include "SegmentationPostProcessing.h"
#include "SpectralEmbedding.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace partaware
{
namespace
{

void CheckTuning(const SpectralSegmentationTuning& t)
{
  const auto fail = [](const std::string& what) {
    throw std::invalid_argument("SpectralSegmentation: " + what);
  };
  if (!(t.sigmaScale > 0.0) || !std::isfinite(t.sigmaScale))
  {
    fail("sigmaScale must be > 0, got " + std::to_string(t.sigmaScale));
  }
  if (t.kmeansRestarts < 1 || t.kmeansMaxIterations < 1)
  {
    fail("kmeansRestarts and kmeansMaxIterations must be >= 1");
  }
  if (!(t.refineEpsilon >= 0.0 && t.refineEpsilon <= 0.5))
  {
    fail("refineEpsilon must lie in [0, 0.5]");
  }
  if (!(t.minPartAreaFraction >= 0.0 && t.minPartAreaFraction < 1.0))
  {
    fail("minPartAreaFraction must lie in [0, 1)");
  }
  if (!(t.overSegmentation >= 1.0) || t.maxKMeansClusters < 1 || !(t.metricStrength >= 0.0) ||
    t.maxSwaps < 0 || !(t.swapMargin >= 0.0 && t.swapMargin < 1.0) ||
    !(t.minSplitAreaFraction >= 0.0 && t.minSplitAreaFraction < 0.5) ||
    !std::isfinite(t.lengthExponent) || !std::isfinite(t.areaExponent) ||
    !std::isfinite(t.autoThreshold) || std::isnan(t.autoWallStrength))
  {
    fail("the part hierarchy constants are out of range");
  }
}

} // namespace

int EigengapNumberOfParts(const Eigen::VectorXd& eigenvalues, int maxParts)
{
  const int n = static_cast<int>(eigenvalues.size());
  const int hi = std::min(maxParts, n - 1);
  if (hi < 2)
  {
    return std::max(1, std::min(n, 2));
  }
  int best = 2;
  double score = -std::numeric_limits<double>::infinity();
  for (int k = 2; k <= hi; ++k)
  {
    const double g = eigenvalues(k - 1) - eigenvalues(k); // 1-based: λ_k − λ_{k+1}
    if (g > score)
    {
      score = g;
      best = k;
    }
  }
  return best;
}

EmbeddingClusters ClusterSpectralEmbedding(const Eigen::MatrixXd& vectors, int k,
  const Eigen::VectorXd& areas, const SpectralSegmentationTuning& tuning, int numberOfThreads)
{
  constexpr int kOutlierRounds = 3;
  const int nf = static_cast<int>(vectors.rows());
  if (k < 1 || k > vectors.cols() || areas.size() != nf)
  {
    throw std::invalid_argument("ClusterSpectralEmbedding: need 1 <= k <= the embedding "
                                "dimension and one area per row");
  }
  EmbeddingClusters out;
  std::vector<int>* labels = &out.labels;
  std::vector<bool>* ambiguous = &out.ambiguous;
  int* outlierFaces = &out.outlierFaces;
  labels->assign(nf, -1);
  ambiguous->assign(nf, false);
  std::vector<int> faceOfRow;
  double totalArea = 0.0;
  for (int f = 0; f < nf; ++f)
  {
    if (vectors.row(f).head(k).norm() > 0.0)
    {
      faceOfRow.push_back(f);
      totalArea += areas(f);
    }
  }
  if (faceOfRow.empty())
  {
    return out;
  }
  PointMatrix y(faceOfRow.size(), k);
  for (size_t r = 0; r < faceOfRow.size(); ++r)
  {
    y.row(r) = vectors.row(faceOfRow[r]).head(k).normalized();
  }
  const int kk = std::min(k, static_cast<int>(faceOfRow.size()));
  std::vector<int> active(faceOfRow.size()); // rows of y that k-means sees
  for (size_t r = 0; r < active.size(); ++r)
  {
    active[r] = static_cast<int>(r);
  }
  KMeansResult km;
  for (int round = 0;; ++round)
  {
    PointMatrix ya(active.size(), k);
    for (size_t r = 0; r < active.size(); ++r)
    {
      ya.row(r) = y.row(active[r]);
    }
    km = KMeans(ya, std::min(kk, static_cast<int>(active.size())), tuning.kmeansRestarts,
      tuning.seed, tuning.kmeansMaxIterations, numberOfThreads);
    if (round == kOutlierRounds || kk < 2 || !(tuning.minPartAreaFraction > 0.0))
    {
      break;
    }
    std::vector<double> clusterArea(km.centers.rows(), 0.0);
    for (size_t r = 0; r < active.size(); ++r)
    {
      clusterArea[km.labels[r]] += areas(faceOfRow[active[r]]);
    }
    std::vector<int> kept;
    for (size_t r = 0; r < active.size(); ++r)
    {
      if (clusterArea[km.labels[r]] >= tuning.minPartAreaFraction * totalArea)
      {
        kept.push_back(active[r]);
      }
    }
    if (kept.size() == active.size() || static_cast<int>(kept.size()) < kk)
    {
      break;
    }
    active = std::move(kept);
  }
  *outlierFaces = static_cast<int>(faceOfRow.size() - active.size());
  std::vector<int> activeIndex(faceOfRow.size(), -1);
  for (size_t a = 0; a < active.size(); ++a)
  {
    activeIndex[active[a]] = static_cast<int>(a);
  }
  for (size_t r = 0; r < faceOfRow.size(); ++r)
  {
    const int f = faceOfRow[r];
    const NearestTwoCentres two = FindNearestTwoCentres(static_cast<int>(km.centers.rows()),
      [&](int c) { return (y.row(r) - km.centers.row(c)).norm(); });
    const double d1 = two.first, d2 = two.second;
    // k-means' own label where it saw the face (the same unless Lloyd hit its iteration cap)
    (*labels)[f] = activeIndex[r] >= 0 ? km.labels[activeIndex[r]] : two.nearest;
    if (km.centers.rows() >= 2)
    {
      (*ambiguous)[f] = d1 + d2 > 0.0 && d2 / (d1 + d2) < 0.5 + tuning.refineEpsilon;
    }
  }
  return out;
}

SpectralSegmentationResult SpectralSegmentation(const DualGraph& graph,
  const FaceGeometry& geometry, const Eigen::VectorXd& weights,
  const SpectralSegmentationParameters& params, const SpectralSegmentationTuning& tuning,
  const ProgressCallback& progress, const Eigen::VectorXd& shapeDiameters)
{
  CheckSegmentationInput("SpectralSegmentation", graph, geometry, weights, params);
  CheckTuning(tuning);
  CheckShapeDiameters("SpectralSegmentation", shapeDiameters, graph.numberOfFaces);
  const auto sub = [&](double from, double to) -> ProgressCallback {
    if (!progress)
    {
      return nullptr;
    }
    return [&progress, from, to](double t) { return progress(from + (to - from) * t); };
  };

  SpectralSegmentationResult result;
  LandmarkDistances ld = ComputeLandmarkDistances(
    graph, weights, params.numberOfLandmarks, params.numberOfThreads, sub(0.0, 0.6));
  result.landmarks = ld.landmarks;

  const int m = PartHierarchyEmbeddingDimension(params.numberOfParts, params.maxParts, tuning);
  const SpectralEmbedding embedding =
    ComputeSpectralEmbedding(std::move(ld), tuning.sigmaScale, m, params.numberOfThreads);
  result.eigenvalues = embedding.eigenvalues.head(
    std::min(static_cast<int>(embedding.eigenvalues.size()), params.maxParts + 1));
  result.sigma = embedding.sigma;
  result.exact = embedding.exact;
  ReportProgress(progress, 0.8);

  PartHierarchyResult parts = SegmentSpectralEmbedding(graph, geometry, weights, embedding,
    params.numberOfParts, params.maxParts, tuning, params.numberOfThreads, shapeDiameters);
  result.labels = std::move(parts.labels);
  result.numberOfParts = parts.numberOfParts;
  result.clusterCount = parts.targetParts;
  result.fuzzyFaces = parts.fuzzyFaces;
  result.refinedFaces = parts.refinedFaces;
  result.outlierFaces = parts.outlierFaces;
  result.partsShortfall = std::move(parts.shortfall);
  ReportProgress(progress, 1.0);
  return result;
}

SpectralSegmentationResult SpectralSegmentation(const DualGraph& graph,
  const FaceGeometry& geometry, const Eigen::VectorXd& weights,
  const SpectralSegmentationParameters& params, const ProgressCallback& progress,
  const Eigen::VectorXd& shapeDiameters)
{
  return SpectralSegmentation(
    graph, geometry, weights, params, SpectralSegmentationTuning(), progress, shapeDiameters);
}

} // namespace partaware
