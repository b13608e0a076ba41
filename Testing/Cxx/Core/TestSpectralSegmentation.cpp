// Spectral segmentation (Liu & Zhang 2004 with Nyström): landmarks, embedding, k-means, the
// dumbbell split at its neck, disjoint components, exact vs Nyström, determinism; a PSB check.
#include "DualGraph.h"
#include "Mesh.h"
#include "OffIO.h"
#include "PartAwareMetric.h"
#include "KMeans.h"
#include "Landmarks.h"
#include "SegIO.h"
#include "SegmentationEvaluation.h"
#include "SegmentationInternal.h"
#include "ShortestPaths.h"
#include "SpectralEmbedding.h"
#include "SpectralSegmentation.h"
#include "TestMeshes.h"
#include "TestSegmentationHelpers.h"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>
#include <string>

using namespace partaware;

namespace
{

using partaware::test::ExpectSplitAtNeck;
using partaware::test::MakeDumbbell;
using partaware::test::Prepare;
using partaware::test::Prepared;
using partaware::test::TwoSpheres;

double SignedVolume(const TriangleMesh& m)
{
  double v = 0;
  for (int f = 0; f < m.NumberOfFaces(); ++f)
    v += m.vertices.row(m.faces(f, 0))
           .dot(m.vertices.row(m.faces(f, 1)).cross(m.vertices.row(m.faces(f, 2)))) /
      6.0;
  return v;
}

/// Rand index between two labellings (fraction of face pairs on which they agree).
double RandIndex(const std::vector<int>& x, const std::vector<int>& y)
{
  std::map<std::pair<int, int>, double> joint;
  std::map<int, double> a, b;
  for (size_t i = 0; i < x.size(); ++i)
  {
    joint[{ x[i], y[i] }] += 1;
    a[x[i]] += 1;
    b[y[i]] += 1;
  }
  const auto pairs = [](double n) { return n * (n - 1) / 2; };
  double sa = 0, sb = 0, sj = 0;
  for (auto& [k, n] : a)
    sa += pairs(n);
  for (auto& [k, n] : b)
    sb += pairs(n);
  for (auto& [k, n] : joint)
    sj += pairs(n);
  return 1.0 - (sa + sb - 2 * sj) / pairs(static_cast<double>(x.size()));
}

} // namespace

TEST(SpectralSegmentation, DumbbellMeshIsClosedAndOutward)
{
  const TriangleMesh m = MakeDumbbell(24, 0.12);
  EXPECT_EQ(ValidateMesh(m), "");
  EXPECT_GT(SignedVolume(m), 0.0);
  const DualGraph g = BuildDualGraph(m);
  EXPECT_EQ(g.NumberOfEdges(), 3 * m.NumberOfFaces() / 2); // closed manifold
}

TEST(SpectralSegmentation, FarthestPointLandmarksMatchBruteForce)
{
  TriangleMesh mesh = test::MakeGrid(14);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> jitter(-0.02, 0.02);
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
    mesh.vertices.row(v) += Eigen::RowVector3d(jitter(rng), jitter(rng), jitter(rng));
  const Prepared p = Prepare(mesh);
  const int count = 25;
  const std::vector<int> landmarks = FarthestPointLandmarks(p.graph, p.weights, count);
  ASSERT_EQ(static_cast<int>(landmarks.size()), count);

  const ShortestPaths sp(p.graph, p.weights);
  const std::vector<double> d0 = sp.Distances({ 0 });
  std::vector<int> expected = { static_cast<int>(
    std::max_element(d0.begin(), d0.end()) - d0.begin()) };
  std::vector<double> nearest = sp.Distances({ expected[0] });
  while (static_cast<int>(expected.size()) < count)
  {
    const int next = static_cast<int>(std::max_element(nearest.begin(), nearest.end()) - nearest.begin());
    expected.push_back(next);
    const std::vector<double> d = sp.Distances({ next });
    for (size_t f = 0; f < d.size(); ++f)
      nearest[f] = std::min(nearest[f], d[f]);
  }
  EXPECT_EQ(landmarks, expected);
  // count >= #F: every face, in order
  const std::vector<int> all = FarthestPointLandmarks(p.graph, p.weights, 100000);
  ASSERT_EQ(static_cast<int>(all.size()), p.mesh.NumberOfFaces());
  for (int f = 0; f < p.mesh.NumberOfFaces(); ++f)
    EXPECT_EQ(all[f], f);
  EXPECT_THROW(FarthestPointLandmarks(p.graph, p.weights, 0), std::invalid_argument);
}

TEST(SpectralSegmentation, LandmarkDistanceRowsAreDijkstraRows)
{
  const Prepared p = Prepare(MakeDumbbell(12, 0.25));
  const LandmarkDistances ld = ComputeLandmarkDistances(p.graph, p.weights, 20, 2);
  const ShortestPaths sp(p.graph, p.weights);
  ASSERT_EQ(ld.distances.rows(), 20);
  for (int l = 0; l < 20; ++l)
  {
    const std::vector<double> d = sp.Distances({ ld.landmarks[l] });
    for (int f = 0; f < p.mesh.NumberOfFaces(); ++f)
      ASSERT_EQ(ld.distances(l, f), d[f]);
  }
}

// The kernel's transparent-huge-page policy: "always", "madvise" or "never" (empty when the
// file is absent, as on systems without THP).
std::string TransparentHugePagePolicy()
{
  std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string line;
  std::getline(in, line);
  const std::size_t open = line.find('['), close = line.find(']');
  return open == std::string::npos || close == std::string::npos
    ? std::string()
    : line.substr(open + 1, close - open - 1);
}

/// AnonHugePages (kB) of the mapping of this process that contains `address`, -1 if none.
long long AnonHugePagesAt(const void* address)
{
  std::ifstream smaps("/proc/self/smaps");
  const auto a = reinterpret_cast<std::uintptr_t>(address);
  bool inside = false;
  std::string line;
  while (std::getline(smaps, line))
  {
    std::uintptr_t lo = 0, hi = 0;
    char dash = 0;
    std::istringstream range(line);
    if (range >> std::hex >> lo >> dash >> hi && dash == '-' && line.find(' ') != std::string::npos &&
      line.find(':') > line.find(' '))
    {
      inside = a >= lo && a < hi;
      continue;
    }
    if (inside && line.rfind("AnonHugePages:", 0) == 0)
    {
      return std::stoll(line.substr(14));
    }
  }
  return -1;
}

TEST(SpectralSegmentation, LandmarkDistanceRowsAreOnHugePagesWhereTheSystemAllows)
{
  const std::string policy = TransparentHugePagePolicy();
  if (policy != "always" && policy != "madvise")
  {
    GTEST_SKIP() << "transparent huge pages are '" << policy << "' here";
  }
  // 100 rows × 20,480 faces: 16 MB, of which the whole 2 MiB pages are advised.
  const TriangleMesh m = test::MakeIcosphere(5);
  const FaceGeometry geo = ComputeFaceGeometry(m);
  const DualGraph g = BuildDualGraph(m);
  const LandmarkDistances ld = ComputeLandmarkDistances(g, GeodesicWeights(m, geo, g), 100, 2);
  ASSERT_EQ(ld.distances.size(), 100 * 20480);
  const long long huge = AnonHugePagesAt(ld.distances.data() + ld.distances.size() / 2);
  EXPECT_GE(huge, 2048) << "the middle of the 16 MB matrix is not on a 2 MiB page";
}

TEST(SpectralSegmentation, ExactEmbeddingMatchesDenseEigenDecomposition)
{
  const Prepared p = Prepare(MakeDumbbell(10, 0.3));
  const int nf = p.mesh.NumberOfFaces();
  const SpectralSegmentationTuning tuning;
  const LandmarkDistances ld = ComputeLandmarkDistances(p.graph, p.weights, nf);
  const SpectralEmbedding e = ComputeSpectralEmbedding(ld, tuning.sigmaScale, 5);
  ASSERT_TRUE(e.exact);

  const ShortestPaths sp(p.graph, p.weights);
  Eigen::MatrixXd d(nf, nf);
  for (int i = 0; i < nf; ++i)
  {
    const std::vector<double> row = sp.Distances({ i });
    for (int j = 0; j < nf; ++j)
      d(i, j) = row[j];
  }
  const double sigma = tuning.sigmaScale * d.mean();
  EXPECT_NEAR(e.sigma, sigma, 1e-9 * sigma);
  const Eigen::MatrixXd w = (-d.array().square() / (2 * sigma * sigma)).exp().matrix();
  const Eigen::VectorXd isd = w.rowwise().sum().array().rsqrt();
  const Eigen::MatrixXd n = isd.asDiagonal() * w * isd.asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(n);
  for (int i = 0; i < 5; ++i)
  {
    EXPECT_NEAR(e.eigenvalues(i), eig.eigenvalues()(nf - 1 - i), 1e-9);
    // Eigenvectors up to sign, where the eigenvalue is simple (the rotational symmetry of the
    // dumbbell makes some of them double); else the same eigenspace.
    const Eigen::VectorXd v = e.vectors.col(i);
    Eigen::MatrixXd space(nf, 0);
    for (int j = 0; j < nf; ++j)
      if (std::abs(eig.eigenvalues()(j) - e.eigenvalues(i)) < 1e-7)
      {
        space.conservativeResize(nf, space.cols() + 1);
        space.col(space.cols() - 1) = eig.eigenvectors().col(j);
      }
    ASSERT_GE(space.cols(), 1);
    EXPECT_NEAR((space.transpose() * v).norm(), 1.0, 1e-6) << "eigenvector " << i;
  }
  EXPECT_NEAR(e.eigenvalues(0), 1.0, 1e-9); // the normalised affinity's top eigenvalue
}

TEST(SpectralSegmentation, NystromVectorsAreOrthonormalAndCloseToExact)
{
  const Prepared p = Prepare(MakeDumbbell(12, 0.25));
  const int nf = p.mesh.NumberOfFaces();
  const double sigmaScale = SpectralSegmentationTuning().sigmaScale;
  const LandmarkDistances all = ComputeLandmarkDistances(p.graph, p.weights, nf);
  const LandmarkDistances some = ComputeLandmarkDistances(p.graph, p.weights, 60);
  const SpectralEmbedding exact = ComputeSpectralEmbedding(all, sigmaScale, 4);
  const SpectralEmbedding nys = ComputeSpectralEmbedding(some, sigmaScale, 4);
  ASSERT_TRUE(exact.exact);
  ASSERT_FALSE(nys.exact);
  const Eigen::MatrixXd gram = nys.vectors.transpose() * nys.vectors;
  EXPECT_LT((gram - Eigen::MatrixXd::Identity(4, 4)).cwiseAbs().maxCoeff(), 1e-8);
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(nys.eigenvalues(i), exact.eigenvalues(i), 0.02) << "eigenvalue " << i;
  // The Fiedler vector (the one that separates the two bells) agrees.
  EXPECT_GT(std::abs(nys.vectors.col(1).dot(exact.vectors.col(1))), 0.98);
}

TEST(SpectralSegmentation, ExactAndNystromAgree)
{
  const Prepared p = Prepare(MakeDumbbell(12, 0.25));
  SpectralSegmentationParameters params;
  params.numberOfParts = 2;
  params.numberOfLandmarks = p.mesh.NumberOfFaces();
  const SpectralSegmentationResult exact = SpectralSegmentation(p.graph, p.geometry, p.weights, params);
  params.numberOfLandmarks = 60;
  const SpectralSegmentationResult nys = SpectralSegmentation(p.graph, p.geometry, p.weights, params);
  EXPECT_TRUE(exact.exact);
  EXPECT_FALSE(nys.exact);
  // The neck itself is a tie on this symmetric shape (a cut at either crease costs the same),
  // so compare the two bells.
  std::vector<int> a, b;
  for (int f = 0; f < p.mesh.NumberOfFaces(); ++f)
    if (std::abs(p.geometry.centroids(f, 2)) > 0.5)
    {
      a.push_back(exact.labels[f]);
      b.push_back(nys.labels[f]);
    }
  EXPECT_EQ(RandIndex(a, b), 1.0);
  ExpectSplitAtNeck(p, exact.labels, 0.0);
  ExpectSplitAtNeck(p, nys.labels, 0.0);
}

TEST(SpectralSegmentation, DumbbellSplitsAtTheNeck)
{
  const Prepared p = Prepare(MakeDumbbell(32, 0.1));
  SpectralSegmentationParameters params;
  params.numberOfParts = 2;
  const SpectralSegmentationResult r = SpectralSegmentation(p.graph, p.geometry, p.weights, params);
  EXPECT_EQ(r.clusterCount, 2);
  EXPECT_EQ(r.numberOfParts, 2);
  EXPECT_FALSE(r.exact);
  ExpectSplitAtNeck(p, r.labels, 0.0);
  // Without the cut refinement the split is still in the neck region.
  SpectralSegmentationTuning tuning;
  tuning.refineBoundaries = false;
  const SpectralSegmentationResult plain =
    SpectralSegmentation(p.graph, p.geometry, p.weights, params, tuning);
  EXPECT_EQ(plain.refinedFaces, 0);
  ExpectSplitAtNeck(p, plain.labels, 0.0);
}

TEST(SpectralSegmentation, AutomaticNumberOfPartsIsTwoOnTheDumbbell)
{
  const Prepared p = Prepare(MakeDumbbell(32, 0.1));
  // LZ04: the plain eigengap with LZ04's wide kernel (σ = mean distance)
  SpectralSegmentationTuning lz04;
  lz04.sigmaScale = 1.0;
  for (const SpectralSegmentationTuning& tuning : { lz04 })
  {
    const SpectralSegmentationResult r = SpectralSegmentation(
      p.graph, p.geometry, p.weights, SpectralSegmentationParameters(), tuning);
    // The automatic k comes from the boundary scores (PartHierarchy.h): the two spheres, or the
    // two spheres and the neck between the creases.
    EXPECT_GE(r.clusterCount, 2) << "sigmaScale " << tuning.sigmaScale;
    EXPECT_LE(r.clusterCount, 3) << "sigmaScale " << tuning.sigmaScale;
    EXPECT_EQ(r.numberOfParts, r.clusterCount);
    ASSERT_EQ(r.eigenvalues.size(), 11);
    EXPECT_EQ(EigengapNumberOfParts(r.eigenvalues, 10), 2);
    ExpectSplitAtNeck(p, r.labels, 0.0);
    for (int i = 1; i < r.eigenvalues.size(); ++i)
      EXPECT_LE(r.eigenvalues(i), r.eigenvalues(i - 1));
  }
}

TEST(SpectralSegmentation, DisjointSpheresAreTheTwoParts)
{
  test::ExpectSpheresAreTheParts<SpectralSegmentationParameters>(
    [](const Prepared& p, const SpectralSegmentationParameters& params) {
      return SpectralSegmentation(p.graph, p.geometry, p.weights, params);
    },
    [](const SpectralSegmentationResult& r) {
      EXPECT_NEAR(r.eigenvalues(1), 1.0, 1e-4); // two components: eigenvalue 1 twice
    });
}

TEST(SpectralSegmentation, DeterministicAndIndependentOfThreadCount)
{
  const auto [one, two] = test::ThreeRuns<SpectralSegmentationParameters>(
    [](const Prepared& p, const SpectralSegmentationParameters& params) {
      return SpectralSegmentation(p.graph, p.geometry, p.weights, params);
    });
  EXPECT_EQ(one.landmarks, two.landmarks);
  ASSERT_EQ(one.eigenvalues.size(), two.eigenvalues.size());
  for (int i = 0; i < one.eigenvalues.size(); ++i)
    EXPECT_EQ(one.eigenvalues(i), two.eigenvalues(i)); // bitwise
  EXPECT_EQ(one.sigma, two.sigma);
}

TEST(SpectralSegmentation, KMeansFindsSeparatedBlobs)
{
  std::mt19937 rng(1);
  std::normal_distribution<double> noise(0.0, 0.1);
  const int per = 200;
  PointMatrix x(3 * per, 2);
  const double cx[3] = { 0, 3, 0 }, cy[3] = { 0, 0, 3 };
  for (int c = 0; c < 3; ++c)
    for (int i = 0; i < per; ++i)
      x.row(c * per + i) << cx[c] + noise(rng), cy[c] + noise(rng);
  const KMeansResult r = KMeans(x, 3, 5, 42, 100, 2);
  for (int c = 0; c < 3; ++c)
    for (int i = 0; i < per; ++i)
      EXPECT_EQ(r.labels[c * per + i], r.labels[c * per]);
  EXPECT_NE(r.labels[0], r.labels[per]);
  EXPECT_NE(r.labels[0], r.labels[2 * per]);
  EXPECT_NE(r.labels[per], r.labels[2 * per]);
  double inertia = 0;
  for (int i = 0; i < x.rows(); ++i)
    inertia += (x.row(i) - r.centers.row(r.labels[i])).squaredNorm();
  EXPECT_NEAR(r.inertia, inertia, 1e-9);
  for (unsigned s = 42; s < 47; ++s)
    EXPECT_LE(r.inertia, KMeans(x, 3, 1, s, 100, 1).inertia + 1e-12); // the best restart wins
  const KMeansResult single = KMeans(x, 3, 5, 42, 100, 1);
  EXPECT_EQ(single.labels, r.labels);
  EXPECT_THROW(KMeans(x, 0, 1, 0), std::invalid_argument);
  EXPECT_THROW(KMeans(x, 3, 0, 0), std::invalid_argument);
}

TEST(SpectralSegmentation, DegenerateClustersAreSetAside)
{
  // Two groups of 500 rows at angles 0 and 10 degrees on the unit circle and 3 outlier rows
  // at 180 degrees: for k = 2, k-means' best split is {both groups} against {the outliers}
  // (inertia ~ 1000 sin^2 5deg = 7.6 against ~ 3 * 3.9 = 11.8 the other way), and the outlier
  // cluster (0.3 % of the area, below minPartAreaFraction 0.5 %) would be merged away, leaving
  // one part. The outliers must be set aside and the groups split.
  const int per = 500;
  Eigen::MatrixXd v(2 * per + 3, 2);
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.002);
  const double pi = std::acos(-1.0);
  for (int i = 0; i < 2 * per; ++i)
  {
    const double a = (i < per ? 0.0 : 10.0) * pi / 180.0 + noise(rng);
    v.row(i) << std::cos(a), std::sin(a);
  }
  for (int i = 0; i < 3; ++i)
    v.row(2 * per + i) << -1.0, 0.001 * i;
  const Eigen::VectorXd areas = Eigen::VectorXd::Ones(v.rows());
  SpectralSegmentationTuning p;
  p.minPartAreaFraction = 0.0; // the plain k-means result first
  const EmbeddingClusters plain = ClusterSpectralEmbedding(v, 2, areas, p, 2);
  EXPECT_EQ(plain.outlierFaces, 0);
  EXPECT_EQ(plain.labels[0], plain.labels[per]) << "premise: k-means alone isolates the outliers";
  EXPECT_NE(plain.labels[0], plain.labels[2 * per]);

  p.minPartAreaFraction = 0.005;
  const EmbeddingClusters c = ClusterSpectralEmbedding(v, 2, areas, p, 2);
  EXPECT_EQ(c.outlierFaces, 3);
  for (int i = 0; i < 2 * per; ++i)
    ASSERT_EQ(c.labels[i], c.labels[i < per ? 0 : per]) << i;
  EXPECT_NE(c.labels[0], c.labels[per]);
  for (int i = 0; i < 3; ++i) // nearest centre: the 10-degree group is nearer to 180 degrees
    EXPECT_EQ(c.labels[2 * per + i], c.labels[per]);
  EXPECT_EQ(ClusterSpectralEmbedding(v, 2, areas, p, 1).labels, c.labels);
  EXPECT_THROW(ClusterSpectralEmbedding(v, 3, areas, p, 2), std::invalid_argument);
  EXPECT_THROW(
    ClusterSpectralEmbedding(v, 2, Eigen::VectorXd::Ones(3), p, 2), std::invalid_argument);
}

TEST(SpectralSegmentation, Eigengap)
{
  Eigen::VectorXd ev(8);
  ev << 1.0, 0.99, 0.97, 0.5, 0.45, 0.4, 0.1, 0.05;
  EXPECT_EQ(EigengapNumberOfParts(ev, 7), 3);
  EXPECT_EQ(EigengapNumberOfParts(ev, 2), 2);
  Eigen::VectorXd late(6);
  late << 1.0, 0.9, 0.8, 0.7, 0.1, 0.05;
  EXPECT_EQ(EigengapNumberOfParts(late, 5), 4);
  // a slowly decaying spectrum: the largest step is the late one
  Eigen::VectorXd slow(7);
  slow << 1.0, 0.995, 0.9, 0.8, 0.7, 0.55, 0.3;
  EXPECT_EQ(EigengapNumberOfParts(slow, 6), 6);
  Eigen::VectorXd table(7);
  table << 1.011, 1.0003, 0.9987, 0.9981, 0.9976, 0.8397, 0.7463; // PSB 143
  EXPECT_EQ(EigengapNumberOfParts(table, 6), 5);
  // fewer eigenvalues than asked for: the range is cut
  Eigen::VectorXd two(2);
  two << 1.0, 0.5;
  EXPECT_EQ(EigengapNumberOfParts(two, 10), 2);
}

TEST(SpectralSegmentation, RejectsBadInputAndHonoursAbort)
{
  const Prepared p = Prepare(MakeDumbbell(10, 0.3));
  SpectralSegmentationParameters params;
  params.maxParts = 1;
  EXPECT_THROW(SpectralSegmentation(p.graph, p.geometry, p.weights, params), std::invalid_argument);
  SpectralSegmentationTuning tuning;
  tuning.sigmaScale = 0.0;
  EXPECT_THROW(SpectralSegmentation(
                 p.graph, p.geometry, p.weights, SpectralSegmentationParameters(), tuning),
    std::invalid_argument);
  params = SpectralSegmentationParameters();
  params = SpectralSegmentationParameters();
  params.numberOfParts = p.mesh.NumberOfFaces() + 1;
  EXPECT_THROW(SpectralSegmentation(p.graph, p.geometry, p.weights, params), std::invalid_argument);
  EXPECT_THROW(SpectralSegmentation(p.graph, p.geometry, Eigen::VectorXd::Ones(3)),
    std::invalid_argument);
  Eigen::VectorXd negative = p.weights;
  negative(0) = -1;
  EXPECT_THROW(SpectralSegmentation(p.graph, p.geometry, negative), std::invalid_argument);

  std::vector<double> seen;
  const SpectralSegmentationResult r = SpectralSegmentation(p.graph, p.geometry, p.weights,
    SpectralSegmentationParameters(), [&](double t) {
      seen.push_back(t);
      return true;
    });
  ASSERT_FALSE(seen.empty());
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_DOUBLE_EQ(seen.back(), 1.0);
  EXPECT_THROW(SpectralSegmentation(p.graph, p.geometry, p.weights,
                 SpectralSegmentationParameters(), [](double t) { return t < 0.3; }),
    Aborted);
}

// The quality bound on the benchmark's first model: geodesic-angular weights, k = 15 from
// nseg-by-model.txt, Rand Index error against the 16 humans. Measured 0.0684 (15 slabs along the
// main axis: 0.0988, 15 random labels: 0.1134); the bound allows 0.003 above that. Re-measure
// after a change of the algorithm with
//   ctest -R SpectralSegmentation.PsbModelOne -V
// (the test prints the three errors) and update the value, keeping the margin.
// Seen to fail: without the swap moves of the boundary-score stage
// (SpectralSegmentationTuning::maxSwaps 0) the error is 0.0727 > 0.0714.
constexpr double kPsbOneRandIndexError = 0.0684;
constexpr double kPsbOneRandIndexMargin = 0.003;

// Benchmark check on PSB model 1 (skipped without the data); prints timing and the errors.
TEST(SpectralSegmentation, PsbModelOne)
{
  if (test::PsbDirWithModelOne().empty())
    GTEST_SKIP() << "PARTAWARE_PSB_DIR not set or without off/1.off";
  test::ExpectPsbModelOneQuality<SpectralSegmentationParameters>(
    "spectral segmentation",
    [](const Prepared& p, const SpectralSegmentationParameters& params) {
      return SpectralSegmentation(p.graph, p.geometry, p.weights, params);
    },
    kPsbOneRandIndexError + kPsbOneRandIndexMargin, [](const SpectralSegmentationResult&) {});
}
