#include "FuzzySegmentation.h"

#include "SegmentationPostProcessing.h"
#include "ShortestPaths.h"
#include "SpectralSegmentation.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace partaware
{
namespace
{

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

void CheckInput(const DualGraph& graph, const FaceGeometry& geometry,
  const Eigen::VectorXd& weights, const FuzzySegmentationParameters& p)
{
  const int nf = graph.numberOfFaces;
  const auto fail = [](const std::string& what) {
    throw std::invalid_argument("FuzzySegmentation: " + what);
  };
  if (nf < 1 || geometry.areas.size() != nf)
  {
    fail("the dual graph has " + std::to_string(nf) + " faces and the face geometry " +
      std::to_string(geometry.areas.size()) + "; both must be the same, >= 1");
  }
  if (weights.size() != graph.NumberOfEdges())
  {
    fail(std::to_string(weights.size()) + " weights for " +
      std::to_string(graph.NumberOfEdges()) + " dual edges");
  }
  if (!weights.allFinite() || (weights.size() > 0 && weights.minCoeff() < 0.0))
  {
    fail("edge weights must be finite and >= 0");
  }
  if (p.numberOfParts < 0 || p.numberOfParts > nf)
  {
    fail("numberOfParts must lie in [0, number of faces = " + std::to_string(nf) + "], got " +
      std::to_string(p.numberOfParts));
  }
  if (p.maxParts < 2)
  {
    fail("maxParts must be >= 2, got " + std::to_string(p.maxParts));
  }
  if (p.numberOfLandmarks < 1 || p.maxIterations < 0)
  {
    fail("numberOfLandmarks must be >= 1 and maxIterations >= 0");
  }
  if (!(p.epsilon >= 0.0 && p.epsilon <= 0.5))
  {
    fail("epsilon must lie in [0, 0.5], got " + std::to_string(p.epsilon));
  }
  if (!(p.minPartAreaFraction >= 0.0 && p.minPartAreaFraction < 1.0))
  {
    fail("minPartAreaFraction must lie in [0, 1)");
  }
}

/// Memberships P_f(j) ∝ 1 / d(f, rep_j) for the representative rows `reps` of d.
RowMatrix Memberships(const LandmarkDistanceMatrix& d, const std::vector<int>& reps, int threads)
{
  const int nf = static_cast<int>(d.cols());
  const int k = static_cast<int>(reps.size());
  RowMatrix p = RowMatrix::Zero(nf, k);
#pragma omp parallel for schedule(static) num_threads(threads)
  for (int f = 0; f < nf; ++f)
  {
    int atZero = -1;
    double sum = 0.0;
    for (int j = 0; j < k; ++j)
    {
      const double dist = d(reps[j], f);
      if (dist <= 0.0)
      {
        atZero = j;
        break;
      }
      if (std::isfinite(dist))
      {
        p(f, j) = 1.0 / dist;
        sum += p(f, j);
      }
    }
    if (atZero >= 0)
    {
      p.row(f).setZero();
      p(f, atZero) = 1.0;
    }
    else if (sum > 0.0)
    {
      p.row(f) /= sum;
    }
  }
  return p;
}

} // namespace

FuzzySegmentationResult FuzzySegmentation(const DualGraph& graph, const FaceGeometry& geometry,
  const Eigen::VectorXd& weights, const FuzzySegmentationParameters& params,
  const ProgressCallback& progress)
{
  CheckInput(graph, geometry, weights, params);
  const int nf = graph.numberOfFaces;
  const int threads = params.numberOfThreads > 0 ? params.numberOfThreads : omp_get_max_threads();
  ProgressCallback landmarkProgress;
  if (progress)
  {
    landmarkProgress = [&progress](double t) { return progress(0.7 * t); };
  }
  const LandmarkDistances ld = ComputeLandmarkDistances(
    graph, weights, params.numberOfLandmarks, params.numberOfThreads, landmarkProgress);
  const LandmarkDistanceMatrix& d = ld.distances;
  const int s = static_cast<int>(ld.landmarks.size());

  // Infinite distances (other components) count as `big` in sums and comparisons.
  double maxFinite = 0.0;
  for (int l = 0; l < s; ++l)
  {
    for (int f = 0; f < nf; ++f)
    {
      if (std::isfinite(d(l, f)))
      {
        maxFinite = std::max(maxFinite, d(l, f));
      }
    }
  }
  const double big = 2.0 * maxFinite + 1.0;
  const auto capped = [big](double x) { return std::isfinite(x) ? x : big; };

  // 1. Max-min representatives among the landmarks. The most central candidate (smallest sum
  //    of distances, KT03 §4.1) starts the sequence but is not kept: the first representative
  //    is the candidate farthest from it, so k = 2 gives two mutually far faces as in KT03's
  //    binary case, and G(2) measures the first real separation.
  std::vector<double> rowSum(s, 0.0);
#pragma omp parallel for schedule(static) num_threads(threads)
  for (int l = 0; l < s; ++l)
  {
    double sum = 0.0;
    for (int f = 0; f < nf; ++f)
    {
      sum += capped(d(l, f));
    }
    rowSum[l] = sum;
  }
  const int central =
    static_cast<int>(std::min_element(rowSum.begin(), rowSum.end()) - rowSum.begin());
  const int wanted = std::min(s, std::max(params.numberOfParts, params.maxParts + 1));
  std::vector<double> nearestRep(s);
  for (int l = 0; l < s; ++l)
  {
    nearestRep[l] = capped(d(central, ld.landmarks[l]));
  }
  std::vector<int> reps;     // rows of d
  std::vector<double> gain;  // gain[i]: distance of representative i to the previous ones
  while (static_cast<int>(reps.size()) < wanted)
  {
    const int next =
      static_cast<int>(std::max_element(nearestRep.begin(), nearestRep.end()) - nearestRep.begin());
    if (!reps.empty() && !(nearestRep[next] > 0.0))
    {
      break; // every candidate coincides with a representative
    }
    gain.push_back(reps.empty() ? big : nearestRep[next]);
    reps.push_back(next);
    if (reps.size() == 1)
    {
      std::fill(nearestRep.begin(), nearestRep.end(), std::numeric_limits<double>::infinity());
    }
    for (int l = 0; l < s; ++l)
    {
      nearestRep[l] = std::min(nearestRep[l], capped(d(next, ld.landmarks[l])));
    }
  }
  int k = params.numberOfParts;
  if (k == 0)
  {
    k = std::min(2, static_cast<int>(reps.size()));
    double bestDrop = -std::numeric_limits<double>::infinity();
    for (int c = 2; c <= params.maxParts && c < static_cast<int>(reps.size()); ++c)
    {
      const double drop = gain[c - 1] - gain[c]; // G(c) − G(c+1), 1-based c
      if (drop > bestDrop)
      {
        bestDrop = drop;
        k = c;
      }
    }
  }
  k = std::min(k, static_cast<int>(reps.size()));
  reps.resize(k);

  // 2. Memberships and representative updates (KT03 §4.2), candidates = landmarks.
  FuzzySegmentationResult result;
  RowMatrix p = Memberships(d, reps, threads);
  for (int it = 0; it < params.maxIterations && k > 1; ++it)
  {
    RowMatrix cost(s, k);
#pragma omp parallel for schedule(static) num_threads(threads)
    for (int l = 0; l < s; ++l)
    {
      Eigen::RowVectorXd sum = Eigen::RowVectorXd::Zero(k);
      for (int f = 0; f < nf; ++f)
      {
        sum += capped(d(l, f)) * p.row(f);
      }
      cost.row(l) = sum;
    }
    std::vector<int> next = reps;
    for (int j = 0; j < k; ++j)
    {
      int arg = 0;
      for (int l = 1; l < s; ++l)
      {
        if (cost(l, j) < cost(arg, j))
        {
          arg = l;
        }
      }
      // keep representatives distinct: a taken candidate leaves the old one in place
      if (std::find(next.begin(), next.begin() + j, arg) == next.begin() + j)
      {
        next[j] = arg;
      }
    }
    result.iterations = it + 1;
    if (next == reps)
    {
      break;
    }
    reps = next;
    p = Memberships(d, reps, threads);
  }
  ReportProgress(progress, 0.9);

  // 3. Crisp and fuzzy faces; provisional labels = most probable cluster.
  std::vector<int> labels(nf, -1);
  result.fuzzyMask.assign(nf, false);
  double fuzzyArea = 0.0, totalArea = 0.0;
  for (int f = 0; f < nf; ++f)
  {
    totalArea += geometry.areas(f);
    int j1 = -1, j2 = -1;
    for (int j = 0; j < k; ++j)
    {
      if (j1 < 0 || p(f, j) > p(f, j1))
      {
        j2 = j1;
        j1 = j;
      }
      else if (j2 < 0 || p(f, j) > p(f, j2))
      {
        j2 = j;
      }
    }
    if (p(f, j1) <= 0.0)
    {
      continue; // reaches no representative
    }
    labels[f] = j1;
    const double p2 = j2 >= 0 ? p(f, j2) : 0.0;
    if (p(f, j1) / (p(f, j1) + p2) <= 0.5 + params.epsilon)
    {
      result.fuzzyMask[f] = true;
      ++result.fuzzyFaces;
      fuzzyArea += geometry.areas(f);
    }
  }
  result.fuzzyAreaFraction = totalArea > 0.0 ? fuzzyArea / totalArea : 0.0;

  // 4. Minimum cuts inside the fuzzy region.
  if (result.fuzzyFaces > 0)
  {
    std::vector<int> cutLabels(nf);
    for (int f = 0; f < nf; ++f)
    {
      cutLabels[f] = std::max(0, labels[f]); // unreached faces are never movable
    }
    CutCapacityParameters cp;
    cp.convexEta = params.convexEta;
    result.refinedFaces = RefineBoundariesByMinCut(
      graph, BoundaryCutCapacities(geometry, graph, cp), cutLabels, result.fuzzyMask);
    for (int f = 0; f < nf; ++f)
    {
      if (labels[f] >= 0)
      {
        labels[f] = cutLabels[f];
      }
    }
  }

  // 5. Connected parts.
  PartLabels parts = MergeSmallIslands(graph, geometry.areas, labels, params.minPartAreaFraction);
  result.labels = std::move(parts.labels);
  result.numberOfParts = parts.numberOfParts;
  result.partCluster = std::move(parts.sourceLabel);
  result.clusterCount = k;
  result.representatives.resize(k);
  for (int j = 0; j < k; ++j)
  {
    result.representatives[j] = ld.landmarks[reps[j]];
  }
  result.memberships = p;
  ReportProgress(progress, 1.0);
  return result;
}

} // namespace partaware
