#include "SpectralSegmentation.h"

#include "Parallel.h"
#include "SegmentationPostProcessing.h"
#include "ShortestPaths.h"

#include <Eigen/Eigenvalues>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <queue>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>

namespace partaware
{
namespace
{

using internal::ThreadCount;

/// Eigen's own GEMM threading picks blocking sizes from its thread count, which would make the
/// results depend on it; inside this scope every Eigen product runs sequentially and the
/// parallelism is ours (fixed tiles). Restores Eigen's previous thread count on exit. Not
/// meant to run concurrently with other code that calls Eigen::setNbThreads.
class EigenSequentialScope
{
public:
  EigenSequentialScope()
    : Saved(Eigen::nbThreads())
  {
    Eigen::setNbThreads(1);
  }
  ~EigenSequentialScope() { Eigen::setNbThreads(Saved); }
  EigenSequentialScope(const EigenSequentialScope&) = delete;
  EigenSequentialScope& operator=(const EigenSequentialScope&) = delete;

private:
  int Saved;
};

void CheckWeights(const DualGraph& graph, const Eigen::VectorXd& weights, const char* who)
{
  if (weights.size() != graph.NumberOfEdges())
  {
    throw std::invalid_argument(std::string(who) + ": " + std::to_string(weights.size()) +
      " weights for " + std::to_string(graph.NumberOfEdges()) + " dual edges");
  }
  if (!weights.allFinite() || (weights.size() > 0 && weights.minCoeff() < 0.0))
  {
    throw std::invalid_argument(std::string(who) + ": edge weights must be finite and >= 0");
  }
}

/// Uniform double in [0, 1) from a 64-bit engine (the same on every platform, unlike
/// std::uniform_real_distribution).
double Uniform01(std::mt19937_64& rng)
{
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

/// Pseudo-inverse square root (power = -0.5) or pseudo-inverse (power = -1) of a symmetric
/// matrix, keeping only the eigenvalues above max(1e-10 λ_max, |λ_min|). A Gaussian of graph
/// distances is not positive definite: on PSB meshes A has ~100 of 300 eigenvalues below zero,
/// down to −2 % of λ_max. Positive eigenvalues smaller than the most negative one are as much
/// noise as signal, and inverting them made the Nyström eigenvalues of N exceed 1 (up to 10 at
/// σ = 0.15 mean distance); dropping them keeps N's spectrum in [−1, 1].
Eigen::MatrixXd SymmetricPseudoInversePower(const Eigen::MatrixXd& m, double power)
{
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(m);
  const Eigen::VectorXd& values = eig.eigenvalues();
  const double largest = values.size() > 0 ? values.maxCoeff() : 0.0;
  const double smallest = values.size() > 0 ? values.minCoeff() : 0.0;
  const double cutoff = std::max(1e-10 * largest, -smallest);
  Eigen::VectorXd scaled = Eigen::VectorXd::Zero(values.size());
  for (int i = 0; i < values.size(); ++i)
  {
    if (largest > 0.0 && values(i) > cutoff)
    {
      scaled(i) = std::pow(values(i), power);
    }
  }
  const Eigen::MatrixXd& p = eig.eigenvectors();
  return p * scaled.asDiagonal() * p.transpose();
}

/// Applies the affinity kernel in place; unreachable pairs get affinity 0.
void ApplyKernel(LandmarkDistanceMatrix& d, AffinityKernel kernel, double sigma, int threads)
{
  const int rows = static_cast<int>(d.rows());
  const double inv2s2 = 1.0 / (2.0 * sigma * sigma);
  const double invS = 1.0 / sigma;
#pragma omp parallel for schedule(static) num_threads(threads)
  for (int r = 0; r < rows; ++r)
  {
    for (Eigen::Index c = 0; c < d.cols(); ++c)
    {
      const double x = d(r, c);
      if (!std::isfinite(x))
      {
        d(r, c) = 0.0;
      }
      else
      {
        d(r, c) =
          kernel == AffinityKernel::Gaussian ? std::exp(-x * x * inv2s2) : std::exp(-x * invS);
      }
    }
  }
}

/// Mean of the finite entries (row sums in parallel, combined in row order).
double MeanFiniteDistance(const LandmarkDistanceMatrix& d, int threads)
{
  const int rows = static_cast<int>(d.rows());
  std::vector<double> sums(rows, 0.0);
  std::vector<long long> counts(rows, 0);
#pragma omp parallel for schedule(static) num_threads(threads)
  for (int r = 0; r < rows; ++r)
  {
    for (Eigen::Index c = 0; c < d.cols(); ++c)
    {
      if (std::isfinite(d(r, c)))
      {
        sums[r] += d(r, c);
        ++counts[r];
      }
    }
  }
  double sum = 0.0;
  long long count = 0;
  for (int r = 0; r < rows; ++r)
  {
    sum += sums[r];
    count += counts[r];
  }
  return count > 0 ? sum / static_cast<double>(count) : 0.0;
}

/// Squared Euclidean distance of two rows of length dim.
inline double SquaredDistance(const double* a, const double* b, int dim)
{
  double s = 0.0;
  for (int j = 0; j < dim; ++j)
  {
    const double t = a[j] - b[j];
    s += t * t;
  }
  return s;
}

/// Largest point set KMeans() restarts on; bigger sets are subsampled for the restarts.
constexpr int kKMeansSample = 4096;

/// k-means++ seeding (Arthur & Vassilvitskii 2007): k rows of x.
PointMatrix KMeansPlusPlusSeeds(const PointMatrix& x, int k, std::uint64_t seed)
{
  const int n = static_cast<int>(x.rows());
  const int dim = static_cast<int>(x.cols());
  std::mt19937_64 rng(seed);
  PointMatrix centers(k, dim);
  std::vector<double> d2(n, std::numeric_limits<double>::infinity());
  int pick = std::min(n - 1, static_cast<int>(Uniform01(rng) * n));
  for (int c = 0; c < k; ++c)
  {
    centers.row(c) = x.row(pick);
    double total = 0.0;
    for (int i = 0; i < n; ++i)
    {
      d2[i] = std::min(d2[i], SquaredDistance(x.row(i).data(), centers.row(c).data(), dim));
      total += d2[i];
    }
    if (c + 1 == k)
    {
      break;
    }
    if (!(total > 0.0))
    {
      pick = (pick + 1) % n; // all points coincide with centres: any point will do
      continue;
    }
    const double target = Uniform01(rng) * total;
    double cumulative = 0.0;
    pick = -1;
    for (int i = 0; i < n; ++i)
    {
      cumulative += d2[i];
      if (d2[i] > 0.0 && cumulative > target)
      {
        pick = i;
        break;
      }
    }
    if (pick < 0) // rounding at the very end of the scan
    {
      for (int i = n - 1; i >= 0; --i)
      {
        if (d2[i] > 0.0)
        {
          pick = i;
          break;
        }
      }
    }
  }
  return centers;
}

/// Lloyd iterations from the given centres, accelerated by Hamerly's bounds (G. Hamerly,
/// "Making k-means even faster", SDM 2010): an upper bound on the distance to the assigned
/// centre and a lower bound on the distance to every other centre let most points skip the
/// scan of all centres; the assignments are those of plain Lloyd. Sequential.
KMeansResult Lloyd(const PointMatrix& x, PointMatrix centers, int maxIterations)
{
  const int n = static_cast<int>(x.rows());
  const int dim = static_cast<int>(x.cols());
  const int k = static_cast<int>(centers.rows());
  KMeansResult r;
  r.centers = std::move(centers);
  const auto point = [&](int i) { return x.data() + static_cast<std::ptrdiff_t>(i) * dim; };
  const auto centre = [&](int c) { return r.centers.data() + static_cast<std::ptrdiff_t>(c) * dim; };

  // Hamerly-accelerated Lloyd iterations.
  std::vector<int>& a = r.labels;
  a.assign(n, 0);
  std::vector<double> upper(n), lower(n);
  const auto fullScan = [&](int i) {
    double b1 = std::numeric_limits<double>::infinity(), b2 = b1;
    int arg = 0;
    for (int c = 0; c < k; ++c)
    {
      const double dd = SquaredDistance(point(i), centre(c), dim);
      if (dd < b1)
      {
        b2 = b1;
        b1 = dd;
        arg = c;
      }
      else if (dd < b2)
      {
        b2 = dd;
      }
    }
    upper[i] = std::sqrt(b1);
    lower[i] = std::sqrt(b2);
    return arg;
  };
  for (int i = 0; i < n; ++i)
  {
    a[i] = fullScan(i);
  }
  PointMatrix sums(k, dim);
  PointMatrix old(k, dim);
  std::vector<int> counts(k);
  std::vector<double> half(k), moved(k);
  for (int it = 0; it < maxIterations; ++it)
  {
    // Update step.
    old = r.centers;
    sums.setZero();
    std::fill(counts.begin(), counts.end(), 0);
    for (int i = 0; i < n; ++i)
    {
      double* s = sums.data() + static_cast<std::ptrdiff_t>(a[i]) * dim;
      const double* p = point(i);
      for (int j = 0; j < dim; ++j)
      {
        s[j] += p[j];
      }
      ++counts[a[i]];
    }
    bool reseeded = false;
    for (int c = 0; c < k; ++c)
    {
      if (counts[c] > 0)
      {
        r.centers.row(c) = sums.row(c) / counts[c];
        continue;
      }
      // Empty cluster: re-seed with the point farthest from its centre.
      int far = 0;
      double farD = -1.0;
      for (int i = 0; i < n; ++i)
      {
        const double dd = SquaredDistance(point(i), centre(a[i]), dim);
        if (dd > farD)
        {
          farD = dd;
          far = i;
        }
      }
      r.centers.row(c) = x.row(far);
      a[far] = c;
      reseeded = true;
    }
    double maxMoved = 0.0, secondMoved = 0.0;
    int maxMover = -1;
    for (int c = 0; c < k; ++c)
    {
      moved[c] = std::sqrt(SquaredDistance(centre(c), old.data() + static_cast<std::ptrdiff_t>(c) * dim, dim));
      if (moved[c] > maxMoved)
      {
        secondMoved = maxMoved;
        maxMoved = moved[c];
        maxMover = c;
      }
      else if (moved[c] > secondMoved)
      {
        secondMoved = moved[c];
      }
    }
    // Assignment step with the bounds.
    for (int c = 0; c < k; ++c)
    {
      double m = std::numeric_limits<double>::infinity();
      for (int c2 = 0; c2 < k; ++c2)
      {
        if (c2 != c)
        {
          m = std::min(m, SquaredDistance(centre(c), centre(c2), dim));
        }
      }
      half[c] = 0.5 * std::sqrt(m);
    }
    bool changed = reseeded;
    for (int i = 0; i < n; ++i)
    {
      if (reseeded)
      {
        const int arg = fullScan(i);
        changed = changed || arg != a[i];
        a[i] = arg;
        continue;
      }
      upper[i] += moved[a[i]];
      lower[i] -= a[i] == maxMover ? secondMoved : maxMoved;
      const double bound = std::max(half[a[i]], lower[i]);
      if (upper[i] <= bound)
      {
        continue;
      }
      upper[i] = std::sqrt(SquaredDistance(point(i), centre(a[i]), dim));
      if (upper[i] <= bound)
      {
        continue;
      }
      const int arg = fullScan(i);
      if (arg != a[i])
      {
        a[i] = arg;
        changed = true;
      }
    }
    if (!changed)
    {
      break;
    }
  }
  r.inertia = 0.0;
  for (int i = 0; i < n; ++i)
  {
    r.inertia += SquaredDistance(point(i), centre(a[i]), dim);
  }
  return r;
}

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

void CheckParameters(const SpectralSegmentationParameters& p, int nf)
{
  const auto fail = [](const std::string& what) {
    throw std::invalid_argument("SpectralSegmentation: " + what);
  };
  if (p.numberOfParts < 0 || p.numberOfParts > nf)
  {
    fail("numberOfParts must lie in [0, number of faces = " + std::to_string(nf) + "], got " +
      std::to_string(p.numberOfParts));
  }
  if (p.maxParts < 2)
  {
    fail("maxParts must be >= 2, got " + std::to_string(p.maxParts));
  }
  if (p.numberOfLandmarks < 1)
  {
    fail("numberOfLandmarks must be >= 1, got " + std::to_string(p.numberOfLandmarks));
  }
  if (!(p.sigmaScale > 0.0) || !std::isfinite(p.sigmaScale))
  {
    fail("sigmaScale must be > 0, got " + std::to_string(p.sigmaScale));
  }
  if (p.kmeansRestarts < 1 || p.kmeansMaxIterations < 1)
  {
    fail("kmeansRestarts and kmeansMaxIterations must be >= 1");
  }
  if (!(p.refineEpsilon >= 0.0 && p.refineEpsilon <= 0.5) || p.refineRings < 0)
  {
    fail("refineEpsilon must lie in [0, 0.5] and refineRings be >= 0");
  }
  if (!(p.minPartAreaFraction >= 0.0 && p.minPartAreaFraction < 1.0))
  {
    fail("minPartAreaFraction must lie in [0, 1)");
  }
}

} // namespace

std::vector<int> FarthestPointLandmarks(
  const DualGraph& graph, const Eigen::VectorXd& weights, int count)
{
  CheckWeights(graph, weights, "FarthestPointLandmarks");
  if (count < 1)
  {
    throw std::invalid_argument(
      "FarthestPointLandmarks: count must be >= 1, got " + std::to_string(count));
  }
  const int nf = graph.numberOfFaces;
  std::vector<int> landmarks;
  if (count >= nf)
  {
    for (int f = 0; f < nf; ++f)
    {
      landmarks.push_back(f);
    }
    return landmarks;
  }
  constexpr double inf = std::numeric_limits<double>::infinity();
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
  // Dijkstra from `source`, only where it improves `dist` (the source's Voronoi cell).
  const auto relaxFrom = [&](int source, std::vector<double>& dist) {
    dist[source] = 0.0;
    heap.emplace(0.0, source);
    while (!heap.empty())
    {
      const auto [du, u] = heap.top();
      heap.pop();
      if (du > dist[u])
      {
        continue;
      }
      for (int k = graph.offsets[u]; k < graph.offsets[u + 1]; ++k)
      {
        const int e = graph.adjacentEdges[k];
        const int v = graph.Opposite(e, u);
        const double dv = du + weights(e);
        if (dv < dist[v])
        {
          dist[v] = dv;
          heap.emplace(dv, v);
        }
      }
    }
  };
  const auto argmax = [](const std::vector<double>& d) {
    return static_cast<int>(std::max_element(d.begin(), d.end()) - d.begin()); // first maximum
  };

  std::vector<double> fromZero(nf, inf);
  relaxFrom(0, fromZero);
  std::vector<double> nearest(nf, inf);
  int next = argmax(fromZero);
  while (static_cast<int>(landmarks.size()) < count)
  {
    landmarks.push_back(next);
    relaxFrom(next, nearest);
    next = argmax(nearest);
  }
  return landmarks;
}

LandmarkDistances ComputeLandmarkDistances(const DualGraph& graph, const Eigen::VectorXd& weights,
  int count, int numberOfThreads, const ProgressCallback& progress)
{
  LandmarkDistances result;
  result.landmarks = FarthestPointLandmarks(graph, weights, count);
  ReportProgress(progress, 0.1);
  const ShortestPaths paths(graph, weights);
  const int s = static_cast<int>(result.landmarks.size());
  const int nf = graph.numberOfFaces;
  result.distances.resize(s, nf);
  const int threads = ThreadCount(numberOfThreads);
  const int chunk = std::max(16, 8 * threads);
  for (int begin = 0; begin < s; begin += chunk)
  {
    const int end = std::min(s, begin + chunk);
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
    for (int l = begin; l < end; ++l)
    {
      const std::vector<double> row = paths.Distances({ result.landmarks[l] });
      std::copy(row.begin(), row.end(), result.distances.row(l).data());
    }
    ReportProgress(progress, 0.1 + 0.9 * end / s);
  }
  return result;
}

namespace
{

/// G = X Xᵀ (s × s) by fixed 64 × 64 tiles of the upper triangle, in parallel; each tile is one
/// sequential product, so the result does not depend on the thread count. Double precision:
/// the one-shot method multiplies G by Ã^{-1/2} on both sides, which amplifies rounding by
/// 1 / (smallest kept eigenvalue of Ã); a float G left its vectors orthonormal only to ~1e-3.
Eigen::MatrixXd TiledGram(const LandmarkDistanceMatrix& x, int threads)
{
  const int s = static_cast<int>(x.rows());
  Eigen::MatrixXd g(s, s);
  const int bs = 64;
  const int nb = (s + bs - 1) / bs;
  std::vector<std::pair<int, int>> blocks;
  for (int i = 0; i < nb; ++i)
  {
    for (int j = i; j < nb; ++j)
    {
      blocks.emplace_back(i, j);
    }
  }
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (int b = 0; b < static_cast<int>(blocks.size()); ++b)
  {
    const int i0 = blocks[b].first * bs, i1 = std::min(s, i0 + bs);
    const int j0 = blocks[b].second * bs, j1 = std::min(s, j0 + bs);
    const Eigen::MatrixXd block =
      x.middleRows(i0, i1 - i0) * x.middleRows(j0, j1 - j0).transpose();
    g.block(i0, j0, i1 - i0, j1 - j0) = block;
    if (j0 != i0)
    {
      g.block(j0, i0, j1 - j0, i1 - i0) = block.transpose();
    }
  }
  return g;
}

/// Xᵀ P (#F × m) by fixed tiles of 1024 faces, in parallel.
Eigen::MatrixXd TiledTransposeProduct(
  const LandmarkDistanceMatrix& x, const Eigen::MatrixXd& p, int threads)
{
  const int nf = static_cast<int>(x.cols());
  Eigen::MatrixXd v(nf, p.cols());
  const int tile = 1024;
  const int nTiles = (nf + tile - 1) / tile;
#pragma omp parallel for schedule(static) num_threads(threads)
  for (int t = 0; t < nTiles; ++t)
  {
    const int f0 = t * tile, f1 = std::min(nf, f0 + tile);
    v.middleRows(f0, f1 - f0) = x.middleCols(f0, f1 - f0).transpose() * p;
  }
  return v;
}

/// Column sums of X (length #F), each summed over the rows in order, faces in parallel.
Eigen::VectorXd ColumnSums(const LandmarkDistanceMatrix& x, const Eigen::VectorXd& rowWeights,
  int threads)
{
  const int s = static_cast<int>(x.rows());
  const int nf = static_cast<int>(x.cols());
  Eigen::VectorXd out(nf);
  const int tile = 1024;
  const int nTiles = (nf + tile - 1) / tile;
#pragma omp parallel for schedule(static) num_threads(threads)
  for (int t = 0; t < nTiles; ++t)
  {
    const int f0 = t * tile, f1 = std::min(nf, f0 + tile);
    for (int f = f0; f < f1; ++f)
    {
      double sum = 0.0;
      for (int l = 0; l < s; ++l)
      {
        sum += x(l, f) * rowWeights(l);
      }
      out(f) = sum;
    }
  }
  return out;
}

/// Scales X(l, f) by rowScale(l) * colScale(f) in place.
void ScaleRowsAndColumns(LandmarkDistanceMatrix& x, const Eigen::VectorXd& rowScale,
  const Eigen::VectorXd& colScale, int threads)
{
  const int s = static_cast<int>(x.rows());
#pragma omp parallel for schedule(static) num_threads(threads)
  for (int l = 0; l < s; ++l)
  {
    x.row(l) = (x.row(l).array() * colScale.transpose().array() * rowScale(l)).matrix();
  }
}

/// The `count` leading eigenpairs of a symmetric matrix, in decreasing order.
void LeadingEigenpairs(
  const Eigen::MatrixXd& m, int count, Eigen::VectorXd* values, Eigen::MatrixXd* vectors)
{
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (m + m.transpose()));
  *values = eig.eigenvalues().tail(count).reverse();
  *vectors = eig.eigenvectors().rightCols(count).rowwise().reverse();
}

/// Eigenvalues of a normalised affinity lie in [−1, 1]. A Nyström eigenpair above this ceiling
/// whose vector is concentrated on fewer than kSpuriousParticipation × #F faces (participation
/// number (Σ v²)² / Σ v⁴) is an artefact of the approximation and is skipped: seen with
/// eigenvalues up to 1.8 and 3–8 faces on PSB meshes at σ = 0.2–0.25 mean distance. The
/// genuine leading eigenvector can also come out slightly above 1 (1.011 on PSB 143), but it
/// spreads over the whole mesh, so the ceiling alone would be wrong.
constexpr double kNystromEigenvalueCeiling = 1.01;
constexpr double kSpuriousParticipation = 0.01;
/// Floor of μ = 1 − λ of EigengapCriterion::Ratio: near-disconnected pieces have μ ≈ 0 up to
/// the Nyström error (±0.002 on PSB meshes), which must not make a ratio.
constexpr double kEigengapFloor = 0.01;

/// Eigenpairs computed beyond the m asked for, so that skipped ones can be replaced.
constexpr int kSpareEigenpairs = 4;

/// Exact: every face is a landmark, in id order, so c is the full affinity W.
void ExactEmbedding(const LandmarkDistanceMatrix& c, int m, SpectralEmbedding& out)
{
  const Eigen::VectorXd isd = c.rowwise().sum().array().rsqrt();
  const Eigen::MatrixXd n = isd.asDiagonal() * Eigen::MatrixXd(c) * isd.asDiagonal();
  LeadingEigenpairs(n, m, &out.eigenvalues, &out.vectors);
}

/// One-shot Nyström (Fowlkes et al. 2004), see NystromMethod::OneShot. c is s × #F affinity.
void OneShotEmbedding(LandmarkDistanceMatrix& c, const std::vector<int>& landmarks, int m,
  int threads, SpectralEmbedding& out)
{
  const int s = static_cast<int>(c.rows());
  const int nf = static_cast<int>(c.cols());
  const auto landmarkBlock = [&]() {
    Eigen::MatrixXd a(s, s);
    for (int i = 0; i < s; ++i)
    {
      for (int j = 0; j < s; ++j)
      {
        a(i, j) = c(i, landmarks[j]);
      }
    }
    return Eigen::MatrixXd(0.5 * (a + a.transpose()));
  };

  // Degrees: exact row sums [A B] 1 for the landmarks, Cᵀ A⁺ (C 1) for the other faces
  // (Fowlkes et al.'s d̂). The landmark rows are used as they are because after the
  // truncation of A⁺, A A⁺ C 1 can be far below C 1 for a landmark in a sparsely sampled spot.
  // The true degree of a face is at least its affinity to the landmarks, Σ_l W(l, f) (all
  // entries of W are >= 0 and the landmarks are part of its row); an estimate below that bound
  // is raised to it. Without the bound a few faces near a landmark got a tiny d̂ and with it
  // an eigenvalue of N up to 1.8 localised on them (PSB 301, σ = 0.25 mean distance).
  const Eigen::VectorXd rowSums = c.rowwise().sum();
  const Eigen::VectorXd x = SymmetricPseudoInversePower(landmarkBlock(), -1.0) * rowSums;
  Eigen::VectorXd degree = ColumnSums(c, x, threads);
  const Eigen::VectorXd lowerBound = ColumnSums(c, Eigen::VectorXd::Ones(s), threads);
  for (int f = 0; f < nf; ++f)
  {
    degree(f) = std::max(degree(f), lowerBound(f));
  }
  for (int l = 0; l < s; ++l)
  {
    degree(landmarks[l]) = rowSums(l);
  }
  Eigen::VectorXd isd(nf);
  for (int f = 0; f < nf; ++f)
  {
    if (!(degree(f) > 0.0))
    {
      ++out.degreeFallbacks; // a face the approximation cannot place: no embedding
    }
    isd(f) = degree(f) > 0.0 ? 1.0 / std::sqrt(degree(f)) : 0.0;
  }
  Eigen::VectorXd isdL(s);
  for (int l = 0; l < s; ++l)
  {
    isdL(l) = isd(landmarks[l]);
  }

  // C̃ = D_L^{-1/2} C D^{-1/2}, Ã = C̃(:, landmarks), Q = Ã^{-1/2} C̃ C̃ᵀ Ã^{-1/2} = U Λ Uᵀ,
  // V = C̃ᵀ Ã^{-1/2} U Λ^{-1/2}.
  ScaleRowsAndColumns(c, isdL, isd, threads);
  const Eigen::MatrixXd anInvSqrt = SymmetricPseudoInversePower(landmarkBlock(), -0.5);
  const Eigen::MatrixXd q = anInvSqrt * TiledGram(c, threads) * anInvSqrt;
  // A few extra pairs in case spurious ones have to be skipped.
  const int wanted = std::min(s, m + kSpareEigenpairs);
  Eigen::VectorXd lambda;
  Eigen::MatrixXd u;
  LeadingEigenpairs(q, wanted, &lambda, &u);
  Eigen::VectorXd invSqrtLambda(lambda.size());
  for (int i = 0; i < lambda.size(); ++i)
  {
    invSqrtLambda(i) = lambda(i) > 0.0 ? 1.0 / std::sqrt(lambda(i)) : 0.0;
  }
  const Eigen::MatrixXd v =
    TiledTransposeProduct(c, anInvSqrt * u * invSqrtLambda.asDiagonal(), threads);
  std::vector<int> keep;
  for (int i = 0; i < lambda.size() && static_cast<int>(keep.size()) < m; ++i)
  {
    if (lambda(i) > kNystromEigenvalueCeiling)
    {
      const double fourth = v.col(i).array().pow(4).sum();
      const double participation = fourth > 0.0 ? v.col(i).squaredNorm() * v.col(i).squaredNorm() / fourth : 0.0;
      if (participation < kSpuriousParticipation * nf)
      {
        ++out.spuriousEigenpairs;
        continue;
      }
    }
    keep.push_back(i);
  }
  out.eigenvalues.resize(keep.size());
  out.vectors.resize(nf, keep.size());
  for (size_t j = 0; j < keep.size(); ++j)
  {
    out.eigenvalues(j) = lambda(keep[j]);
    out.vectors.col(j) = v.col(keep[j]);
  }
}

/// Landmark-product approximation, see NystromMethod::LandmarkProduct.
void LandmarkProductEmbedding(LandmarkDistanceMatrix& c, int m, int threads, SpectralEmbedding& out)
{
  const int s = static_cast<int>(c.rows());
  const int nf = static_cast<int>(c.cols());
  // Degrees of W' = Cᵀ C: d = Cᵀ (C 1), positive wherever a landmark is reachable.
  const Eigen::VectorXd degree = ColumnSums(c, c.rowwise().sum(), threads);
  Eigen::VectorXd isd(nf);
  for (int f = 0; f < nf; ++f)
  {
    if (!(degree(f) > 0.0))
    {
      ++out.degreeFallbacks;
    }
    isd(f) = degree(f) > 0.0 ? 1.0 / std::sqrt(degree(f)) : 0.0;
  }
  // N' = Bᵀ B with B = C D^{-1/2}; B Bᵀ = U Σ² Uᵀ gives N' = V Σ² Vᵀ, V = Bᵀ U Σ^{-1}.
  ScaleRowsAndColumns(c, Eigen::VectorXd::Ones(s), isd, threads);
  Eigen::MatrixXd u;
  LeadingEigenpairs(TiledGram(c, threads), m, &out.eigenvalues, &u);
  m = static_cast<int>(out.eigenvalues.size());
  Eigen::VectorXd invSigma(m);
  for (int i = 0; i < m; ++i)
  {
    invSigma(i) = out.eigenvalues(i) > 0.0 ? 1.0 / std::sqrt(out.eigenvalues(i)) : 0.0;
  }
  out.vectors = TiledTransposeProduct(c, u * invSigma.asDiagonal(), threads);
}

} // namespace

SpectralEmbedding ComputeSpectralEmbedding(const LandmarkDistances& landmarkDistances,
  const SpectralSegmentationParameters& params, int m)
{
  const EigenSequentialScope sequentialEigen;
  const int s = static_cast<int>(landmarkDistances.landmarks.size());
  const int nf = static_cast<int>(landmarkDistances.distances.cols());
  if (s < 1 || landmarkDistances.distances.rows() != s)
  {
    throw std::invalid_argument("ComputeSpectralEmbedding: no landmark distances");
  }
  const int threads = ThreadCount(params.numberOfThreads);
  SpectralEmbedding out;
  m = std::max(1, std::min(m, s));

  const double mean = MeanFiniteDistance(landmarkDistances.distances, threads);
  out.sigma = params.sigmaScale * (mean > 0.0 ? mean : 1.0);
  LandmarkDistanceMatrix c = landmarkDistances.distances; // becomes the affinity, s x #F
  ApplyKernel(c, params.kernel, out.sigma, threads);
  if (s == nf)
  {
    out.exact = true;
    ExactEmbedding(c, m, out);
  }
  else if (params.nystromMethod == NystromMethod::OneShot)
  {
    OneShotEmbedding(c, landmarkDistances.landmarks, m, threads, out);
  }
  else
  {
    LandmarkProductEmbedding(c, m, threads, out);
  }
  return out;
}

int EigengapNumberOfParts(
  const Eigen::VectorXd& eigenvalues, int maxParts, EigengapCriterion criterion)
{
  const int n = static_cast<int>(eigenvalues.size());
  const int hi = std::min(maxParts, n - 1);
  if (hi < 2)
  {
    return std::max(1, std::min(n, 2));
  }
  const auto mu = [&](int i) { return std::max(1.0 - eigenvalues(i), kEigengapFloor); };
  int best = 2;
  double score = -std::numeric_limits<double>::infinity();
  for (int k = 2; k <= hi; ++k)
  {
    // 1-based: λ_k − λ_{k+1}, or μ_{k+1} / μ_k
    const double g = criterion == EigengapCriterion::Difference
      ? eigenvalues(k - 1) - eigenvalues(k)
      : mu(k) / mu(k - 1);
    if (g > score)
    {
      score = g;
      best = k;
    }
  }
  return best;
}

KMeansResult KMeans(const PointMatrix& points, int k, int restarts, unsigned seed,
  int maxIterations, int numberOfThreads)
{
  if (k < 1 || k > points.rows())
  {
    throw std::invalid_argument("KMeans: k must lie in [1, " + std::to_string(points.rows()) +
      "], got " + std::to_string(k));
  }
  if (restarts < 1 || maxIterations < 1)
  {
    throw std::invalid_argument("KMeans: restarts and maxIterations must be >= 1");
  }
  // Restarts on an evenly strided subsample (every point when n <= kKMeansSample).
  const int n = static_cast<int>(points.rows());
  const int stride = (n + kKMeansSample - 1) / kKMeansSample;
  PointMatrix sampleStorage;
  if (stride > 1)
  {
    sampleStorage.resize((n + stride - 1) / stride, points.cols());
    for (int i = 0, r = 0; i < n; i += stride, ++r)
    {
      sampleStorage.row(r) = points.row(i);
    }
  }
  const PointMatrix& sample = stride > 1 ? sampleStorage : points;
  const int kk = std::min(k, static_cast<int>(sample.rows()));
  std::vector<KMeansResult> runs(restarts);
#pragma omp parallel for schedule(dynamic, 1) num_threads(ThreadCount(numberOfThreads))
  for (int r = 0; r < restarts; ++r)
  {
    runs[r] = Lloyd(sample,
      KMeansPlusPlusSeeds(sample, kk, static_cast<std::uint64_t>(seed) + r), maxIterations);
  }
  int best = 0;
  for (int r = 1; r < restarts; ++r)
  {
    if (runs[r].inertia < runs[best].inertia)
    {
      best = r;
    }
  }
  if (stride == 1 && kk == k)
  {
    return std::move(runs[best]);
  }
  PointMatrix centers(k, points.cols());
  centers.topRows(kk) = runs[best].centers;
  for (int c = kk; c < k; ++c)
  {
    centers.row(c) = points.row(c); // only when the sample has fewer than k points
  }
  return Lloyd(points, std::move(centers), maxIterations);
}


EmbeddingClusters ClusterSpectralEmbedding(const Eigen::MatrixXd& vectors, int k,
  const Eigen::VectorXd& areas, const SpectralSegmentationParameters& params)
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
    km = KMeans(ya, std::min(kk, static_cast<int>(active.size())), params.kmeansRestarts,
      params.seed, params.kmeansMaxIterations, params.numberOfThreads);
    if (round == kOutlierRounds || kk < 2 || !(params.minPartAreaFraction > 0.0))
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
      if (clusterArea[km.labels[r]] >= params.minPartAreaFraction * totalArea)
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
      (*ambiguous)[f] = d1 + d2 > 0.0 && d2 / (d1 + d2) < 0.5 + params.refineEpsilon;
    }
  }
  return out;
}

SpectralSegmentationResult SpectralSegmentation(const DualGraph& graph,
  const FaceGeometry& geometry, const Eigen::VectorXd& weights,
  const SpectralSegmentationParameters& params, const ProgressCallback& progress)
{
  const int nf = graph.numberOfFaces;
  if (nf < 1 || geometry.areas.size() != nf)
  {
    throw std::invalid_argument("SpectralSegmentation: the dual graph has " + std::to_string(nf) +
      " faces and the face geometry " + std::to_string(geometry.areas.size()) +
      "; both must be the same, >= 1");
  }
  CheckWeights(graph, weights, "SpectralSegmentation");
  CheckParameters(params, nf);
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
  const SpectralEmbedding embedding = ComputeSpectralEmbedding(ld, params, m);
  result.eigenvalues = embedding.eigenvalues;
  result.sigma = embedding.sigma;
  result.exact = embedding.exact;
  ReportProgress(progress, 0.8);

  int k = params.numberOfParts > 0
    ? params.numberOfParts
    : EigengapNumberOfParts(embedding.eigenvalues, params.maxParts, params.eigengapCriterion);
  k = std::min(k, static_cast<int>(embedding.vectors.cols()));
  result.clusterCount = k;

  EmbeddingClusters clusters = ClusterSpectralEmbedding(embedding.vectors, k, geometry.areas, params);
  std::vector<int> labels = std::move(clusters.labels);
  std::vector<bool> fuzzy = std::move(clusters.ambiguous);
  result.outlierFaces = clusters.outlierFaces;
  ReportProgress(progress, 0.95);

  if (params.refineBoundaries && k > 1)
  {
    AddBoundaryRings(graph, labels, params.refineRings, fuzzy);
    for (int f = 0; f < nf; ++f)
    {
      fuzzy[f] = fuzzy[f] && labels[f] >= 0;
      result.fuzzyFaces += fuzzy[f] ? 1 : 0;
    }
    CutCapacityParameters cp;
    cp.convexEta = params.convexEta;
    result.refinedFaces = RefineBoundariesByMinCut(
      graph, BoundaryCutCapacities(geometry, graph, cp), labels, fuzzy);
  }

  PartLabels parts = MergeSmallIslands(graph, geometry.areas, labels, params.minPartAreaFraction);
  result.labels = std::move(parts.labels);
  result.numberOfParts = parts.numberOfParts;
  ReportProgress(progress, 1.0);
  return result;
}

} // namespace partaware
