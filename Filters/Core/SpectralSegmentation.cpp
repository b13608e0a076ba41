#include "SpectralSegmentation.h"

#include "KMeans.h"
#include "Landmarks.h"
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

/// Marks the faces within `rings` dual-edge rings of a label boundary.
void AddBoundaryRings(
  const DualGraph& graph, const std::vector<int>& labels, int rings, std::vector<bool>& mask)
{
  if (rings <= 0)
  {
    return;
  }
  const int nf = graph.numberOfFaces;
  std::vector<int> ring(nf, -1);
  std::vector<int> front;
  for (const auto& e : graph.edges)
  {
    if (labels[e[0]] != labels[e[1]])
    {
      for (int f : { e[0], e[1] })
      {
        if (ring[f] < 0)
        {
          ring[f] = 0;
          front.push_back(f);
        }
      }
    }
  }
  for (int r = 1; r <= rings; ++r)
  {
    std::vector<int> next;
    for (int u : front)
    {
      for (int k = graph.offsets[u]; k < graph.offsets[u + 1]; ++k)
      {
        const int v = graph.Opposite(graph.adjacentEdges[k], u);
        if (ring[v] < 0)
        {
          ring[v] = r;
          next.push_back(v);
        }
      }
    }
    front.swap(next);
  }
  for (int f = 0; f < nf; ++f)
  {
    mask[f] = mask[f] || ring[f] >= 0;
  }
}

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
  if (!(t.refineEpsilon >= 0.0 && t.refineEpsilon <= 0.5) || t.refineRings < 0)
  {
    fail("refineEpsilon must lie in [0, 0.5] and refineRings be >= 0");
  }
  if (!(t.minPartAreaFraction >= 0.0 && t.minPartAreaFraction < 1.0))
  {
    fail("minPartAreaFraction must lie in [0, 1)");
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
    double d1 = std::numeric_limits<double>::infinity(), d2 = d1;
    int nearest = 0;
    for (int c = 0; c < km.centers.rows(); ++c)
    {
      const double d = (y.row(r) - km.centers.row(c)).norm();
      if (d < d1)
      {
        d2 = d1;
        d1 = d;
        nearest = c;
      }
      else if (d < d2)
      {
        d2 = d;
      }
    }
    // k-means' own label where it saw the face (the same unless Lloyd hit its iteration cap)
    (*labels)[f] = activeIndex[r] >= 0 ? km.labels[activeIndex[r]] : nearest;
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
  const ProgressCallback& progress)
{
  const int nf = graph.numberOfFaces;
  CheckSegmentationInput("SpectralSegmentation", graph, geometry, weights, params);
  CheckTuning(tuning);
  const auto sub = [&](double from, double to) -> ProgressCallback {
    if (!progress)
    {
      return nullptr;
    }
    return [&progress, from, to](double t) { return progress(from + (to - from) * t); };
  };

  SpectralSegmentationResult result;
  const LandmarkDistances ld = ComputeLandmarkDistances(
    graph, weights, params.numberOfLandmarks, params.numberOfThreads, sub(0.0, 0.6));
  result.landmarks = ld.landmarks;

  const int m = std::max(params.numberOfParts, params.maxParts) + 1;
  const SpectralEmbedding embedding =
    ComputeSpectralEmbedding(ld, tuning.sigmaScale, m, params.numberOfThreads);
  result.eigenvalues = embedding.eigenvalues;
  result.sigma = embedding.sigma;
  result.exact = embedding.exact;
  ReportProgress(progress, 0.8);

  int k = params.numberOfParts > 0
    ? params.numberOfParts
    : EigengapNumberOfParts(embedding.eigenvalues, params.maxParts);
  k = std::min(k, static_cast<int>(embedding.vectors.cols()));
  result.clusterCount = k;

  EmbeddingClusters clusters =
    ClusterSpectralEmbedding(embedding.vectors, k, geometry.areas, tuning, params.numberOfThreads);
  std::vector<int> labels = std::move(clusters.labels);
  std::vector<bool> fuzzy = std::move(clusters.ambiguous);
  result.outlierFaces = clusters.outlierFaces;
  ReportProgress(progress, 0.95);

  if (tuning.refineBoundaries && k > 1)
  {
    AddBoundaryRings(graph, labels, tuning.refineRings, fuzzy);
    for (int f = 0; f < nf; ++f)
    {
      fuzzy[f] = fuzzy[f] && labels[f] >= 0;
      result.fuzzyFaces += fuzzy[f] ? 1 : 0;
    }
    CutCapacityParameters cp;
    cp.convexEta = tuning.convexEta;
    result.refinedFaces = RefineBoundariesByMinCut(
      graph, BoundaryCutCapacities(geometry, graph, cp), labels, fuzzy);
  }

  PartLabels parts =
    MergeSmallIslands(graph, geometry.areas, labels, tuning.minPartAreaFraction);
  result.labels = std::move(parts.labels);
  result.numberOfParts = parts.numberOfParts;
  ReportProgress(progress, 1.0);
  return result;
}

SpectralSegmentationResult SpectralSegmentation(const DualGraph& graph,
  const FaceGeometry& geometry, const Eigen::VectorXd& weights,
  const SpectralSegmentationParameters& params, const ProgressCallback& progress)
{
  return SpectralSegmentation(
    graph, geometry, weights, params, SpectralSegmentationTuning(), progress);
}

} // namespace partaware
