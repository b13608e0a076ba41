// Shape distributions (paper §5.4, Osada et al. 2002): histogram distances with known values, the
// D2 histogram of a sphere against its analytic distribution, invariance to face order, rigid
// motion, scale and remeshing, discrimination, thread-count independence, bad parameters.
#include "ShapeDistributionInternal.h"

#include "DualGraph.h"
#include "PartAwareMetric.h"
#include "ShortestPaths.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

using namespace partaware;

namespace
{

/// Every triangle split into four at its edge midpoints (same surface, finer dual graph).
TriangleMesh Subdivide(const TriangleMesh& m)
{
  std::map<std::pair<int, int>, int> midpoint;
  std::vector<Eigen::Vector3d> v;
  for (int i = 0; i < m.NumberOfVertices(); ++i)
    v.push_back(m.vertices.row(i).transpose());
  auto mid = [&](int a, int b) {
    const auto key = std::make_pair(std::min(a, b), std::max(a, b));
    auto it = midpoint.find(key);
    if (it != midpoint.end())
      return it->second;
    v.push_back(0.5 * (v[a] + v[b]));
    return midpoint[key] = static_cast<int>(v.size()) - 1;
  };
  std::vector<std::array<int, 3>> f;
  for (int t = 0; t < m.NumberOfFaces(); ++t)
  {
    const int a = m.faces(t, 0), b = m.faces(t, 1), c = m.faces(t, 2);
    const int ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
    f.push_back({ a, ab, ca });
    f.push_back({ ab, b, bc });
    f.push_back({ ca, bc, c });
    f.push_back({ ab, bc, ca });
  }
  TriangleMesh out;
  out.vertices.resize(v.size(), 3);
  for (size_t i = 0; i < v.size(); ++i)
    out.vertices.row(i) = v[i].transpose();
  out.faces.resize(f.size(), 3);
  for (size_t i = 0; i < f.size(); ++i)
    out.faces.row(i) << f[i][0], f[i][1], f[i][2];
  return out;
}

/// x -> scale * R x + t with R a rotation about an oblique axis.
TriangleMesh RotateScale(const TriangleMesh& m, double scale)
{
  const Eigen::Matrix3d r =
    Eigen::AngleAxisd(0.7, Eigen::Vector3d(1.0, 2.0, -0.5).normalized()).toRotationMatrix();
  TriangleMesh out = m;
  for (int i = 0; i < m.NumberOfVertices(); ++i)
    out.vertices.row(i) =
      (scale * (r * m.vertices.row(i).transpose()) + Eigen::Vector3d(3, -1, 2)).transpose();
  return out;
}

/// The faces in a random order (fixed seed); perm[new] = old.
TriangleMesh PermuteFaces(const TriangleMesh& m, std::vector<int>& perm)
{
  perm.resize(m.NumberOfFaces());
  std::iota(perm.begin(), perm.end(), 0);
  std::mt19937 engine(7);
  std::shuffle(perm.begin(), perm.end(), engine);
  TriangleMesh out = m;
  for (int f = 0; f < m.NumberOfFaces(); ++f)
    out.faces.row(f) = m.faces.row(perm[f]);
  return out;
}

/// Geodesic (dual-graph) shape distribution of a mesh.
ShapeDistribution Geodesic(const TriangleMesh& mesh, const ShapeDistributionParameters& p)
{
  const FaceGeometry g = ComputeFaceGeometry(mesh);
  const DualGraph graph = BuildDualGraph(mesh);
  const EdgeWeightSet terms = SurfaceEdgeWeights(mesh, g, graph);
  const ShortestPaths paths(graph, terms.geodesic);
  return ComputeShapeDistribution(g, paths, p);
}

ShapeDistribution D2(const TriangleMesh& mesh, const ShapeDistributionParameters& p)
{
  return ComputeD2ShapeDistribution(ComputeFaceGeometry(mesh), p);
}

double Emd(const ShapeDistribution& a, const ShapeDistribution& b, const ShapeDistributionParameters& p)
{
  return CompareHistograms(a.frequency, b.frequency, HistogramMetric::EMD, p.range / p.numberOfBins);
}

TriangleMesh TwoSpheres()
{
  const TriangleMesh a = test::MakeIcosphere(2);
  TriangleMesh m;
  m.vertices.resize(2 * a.NumberOfVertices(), 3);
  m.faces.resize(2 * a.NumberOfFaces(), 3);
  m.vertices.topRows(a.NumberOfVertices()) = a.vertices;
  m.vertices.bottomRows(a.NumberOfVertices()) = a.vertices;
  m.vertices.bottomRows(a.NumberOfVertices()).col(0).array() += 5.0;
  m.faces.topRows(a.NumberOfFaces()) = a.faces;
  m.faces.bottomRows(a.NumberOfFaces()) = a.faces.array() + a.NumberOfVertices();
  return m;
}

} // namespace

TEST(ShapeDistribution, HistogramDistancesKnownValues)
{
  const std::vector<double> p = { 1, 0, 0, 0 }, q = { 0, 0, 0, 1 }, r = { 0, 1, 0, 0 };
  EXPECT_DOUBLE_EQ(CompareHistograms(p, q, HistogramMetric::L1), 2.0);
  EXPECT_DOUBLE_EQ(CompareHistograms(p, q, HistogramMetric::ChiSquare), 1.0);
  // all mass moved 3 bins of width 0.5
  EXPECT_DOUBLE_EQ(CompareHistograms(p, q, HistogramMetric::EMD, 0.5), 1.5);
  // a one-bin shift costs L1 and chi2 as much as a three-bin one, EMD a third
  EXPECT_DOUBLE_EQ(CompareHistograms(p, r, HistogramMetric::L1), 2.0);
  EXPECT_DOUBLE_EQ(CompareHistograms(p, r, HistogramMetric::ChiSquare), 1.0);
  EXPECT_DOUBLE_EQ(CompareHistograms(p, r, HistogramMetric::EMD, 0.5), 0.5);
  const std::vector<double> h = { 0.5, 0.5, 0, 0 }, g = { 0.25, 0.25, 0.25, 0.25 };
  // CDFs 0.5 1 1 1 and 0.25 0.5 0.75 1: |diff| 0.25 0.5 0.25 0
  EXPECT_DOUBLE_EQ(CompareHistograms(h, g, HistogramMetric::EMD), 1.0);
  EXPECT_DOUBLE_EQ(CompareHistograms(h, g, HistogramMetric::L1), 1.0);
  // 1/2 (2 * 0.0625 / 0.75 + 2 * 0.0625 / 0.25) = 1/3
  EXPECT_NEAR(CompareHistograms(h, g, HistogramMetric::ChiSquare), 1.0 / 3.0, 1e-15);
  for (auto m : { HistogramMetric::EMD, HistogramMetric::L1, HistogramMetric::ChiSquare })
  {
    EXPECT_EQ(CompareHistograms(h, h, m), 0.0);
    EXPECT_DOUBLE_EQ(CompareHistograms(h, g, m), CompareHistograms(g, h, m));
    EXPECT_EQ(HistogramMetricFromName(HistogramMetricName(m)), m);
  }
  EXPECT_THROW(CompareHistograms(p, { 1, 0 }, HistogramMetric::L1), std::invalid_argument);
  EXPECT_THROW(CompareHistograms({}, {}, HistogramMetric::L1), std::invalid_argument);
  EXPECT_THROW(CompareHistograms(p, { NAN, 0, 0, 1 }, HistogramMetric::EMD), std::invalid_argument);
  EXPECT_THROW(CompareHistograms(p, q, HistogramMetric::EMD, 0.0), std::invalid_argument);
  EXPECT_THROW(HistogramMetricFromName("l2"), std::invalid_argument);
  EXPECT_EQ(HistogramDistance(p, q), CompareHistograms(p, q, HistogramMetric::L1));
}

TEST(ShapeDistribution, SamplingIsAreaWeighted)
{
  // two triangles, one with 3x the area of the other
  FaceGeometry g;
  g.centroids.resize(2, 3);
  g.centroids << 0, 0, 0, 1, 0, 0;
  g.normals = Points::Zero(2, 3);
  g.areas.resize(2);
  g.areas << 1.0, 3.0;
  const std::vector<int> s = SampleFacesByArea(g, 40000, 3);
  const double big = std::count(s.begin(), s.end(), 1) / 40000.0;
  EXPECT_NEAR(big, 0.75, 0.01); // 4.6 standard deviations
  EXPECT_EQ(SampleFacesByArea(g, 100, 3), SampleFacesByArea(g, 100, 3));
  EXPECT_NE(SampleFacesByArea(g, 100, 3), SampleFacesByArea(g, 100, 4));
  g.areas << 0.0, 2.0; // a zero-area face is never drawn
  const std::vector<int> z = SampleFacesByArea(g, 1000, 3);
  EXPECT_EQ(std::count(z.begin(), z.end(), 0), 0);
  g.areas << 0.0, 0.0;
  EXPECT_THROW(SampleFacesByArea(g, 10, 3), std::invalid_argument);
  EXPECT_THROW(SampleFacesByArea(g, 0, 3), std::invalid_argument);
}

TEST(ShapeDistribution, SphereD2MatchesTheAnalyticDistribution)
{
  // Points uniform on a sphere of radius r: the chord length d has density d / (2 r^2) on
  // [0, 2r] and mean 4r/3, so x = d / mean has CDF F(x) = 4 x^2 / 9 on [0, 1.5].
  const TriangleMesh sphere = test::MakeIcosphere(4, 2.0); // 5120 faces
  ShapeDistributionParameters p;
  p.numberOfSamples = 1500;
  p.numberOfBins = 30;
  p.range = 1.5;
  const ShapeDistribution h = D2(sphere, p);
  ASSERT_EQ(h.frequency.size(), 30u);
  EXPECT_EQ(h.numberOfPairs, 1500LL * 1499 / 2);
  EXPECT_EQ(h.numberOfSkippedPairs, 0);
  EXPECT_NEAR(std::accumulate(h.frequency.begin(), h.frequency.end(), 0.0), 1.0, 1e-12);
  EXPECT_NEAR(h.binCenters[0], 0.025, 1e-15);
  EXPECT_NEAR(h.binCenters[29], 1.475, 1e-15);
  // centroids lie at radius 2 * 0.9992 (level 4): the mean is 4r/3 within 1% (sampling)
  EXPECT_NEAR(h.meanDistance, 4.0 * 2.0 / 3.0, 0.01 * 8.0 / 3.0);
  std::vector<double> analytic(30);
  for (int k = 0; k < 30; ++k)
  {
    const double a = k * 0.05, b = (k + 1) * 0.05;
    analytic[k] = 4.0 / 9.0 * (b * b - a * a);
  }
  // EMD of 1500 samples against the exact law: measured 0.006 (means units); a wrong law, e.g.
  // the uniform one on [0, 1.5], is 0.125 away
  EXPECT_LT(CompareHistograms(h.frequency, analytic, HistogramMetric::EMD, 0.05), 0.02);
  EXPECT_GT(
    CompareHistograms(std::vector<double>(30, 1.0 / 30), analytic, HistogramMetric::EMD, 0.05), 0.1);
}

TEST(ShapeDistribution, InvariantToFaceOrder)
{
  const TriangleMesh mesh = test::MakeDumbbell(24, 0.1);
  std::vector<int> perm;
  const TriangleMesh shuffled = PermuteFaces(mesh, perm);
  ShapeDistributionParameters p;
  p.numberOfSamples = 200;
  const ShapeDistribution a = Geodesic(mesh, p), b = Geodesic(shuffled, p);
  // the same faces are drawn (sampling follows the geometry, not the face order)
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (size_t i = 0; i < a.samples.size(); ++i)
    EXPECT_EQ(a.samples[i], perm[b.samples[i]]);
  for (size_t k = 0; k < a.frequency.size(); ++k)
    EXPECT_DOUBLE_EQ(a.frequency[k], b.frequency[k]) << "bin " << k;
  EXPECT_NEAR(a.meanDistance, b.meanDistance, 1e-12 * a.meanDistance);
  EXPECT_EQ(D2(mesh, p).frequency, D2(shuffled, p).frequency);
}

TEST(ShapeDistribution, InvariantToRotationScaleAndRemeshing)
{
  // The dumbbell against a rotated, 3x scaled, subdivided (4x the faces) copy, and against a
  // sphere, at the default S = 512, B = 64, R = 4. Measured (EMD, means): two seeds on the same
  // mesh 0.012 (geodesic) / 0.014 (D2), the copy 0.009 / 0.009, the sphere 0.130 / 0.164.
  // The copy is within the sampling noise: rotation and scale change nothing after the mean
  // normalisation, and subdivision keeps the dual graph's zig-zag factor (which does not depend
  // on the resolution, see TestDualGraph). Bound: 0.04 (about 3x the noise); the sphere must be
  // > 0.1 away and > 5x farther than the copy.
  const TriangleMesh mesh = test::MakeDumbbell(24, 0.1);
  const TriangleMesh copy = Subdivide(RotateScale(mesh, 3.0));
  const TriangleMesh sphere = test::MakeIcosphere(3);
  ShapeDistributionParameters p;
  ShapeDistributionParameters other = p;
  other.seed = 99;
  for (bool geodesic : { true, false })
  {
    SCOPED_TRACE(geodesic ? "geodesic" : "D2");
    auto f = geodesic ? &Geodesic : &D2;
    const ShapeDistribution a = f(mesh, p), b = f(copy, p), c = f(sphere, p), d = f(mesh, other);
    const double noise = Emd(a, d, p), same = Emd(a, b, p), different = Emd(a, c, p);
    std::printf("%s: seeds %.4f, copy %.4f, sphere %.4f\n", geodesic ? "geodesic" : "D2", noise,
      same, different);
    EXPECT_LT(noise, 0.04);
    EXPECT_LT(same, 0.04);
    EXPECT_GT(different, 0.1);
    EXPECT_GT(different, 5 * same);
    if (!geodesic) // D2 distances are in model units: the scale is what the mean divides out
      EXPECT_NEAR(b.meanDistance / a.meanDistance, 3.0, 0.1);
  }
}

TEST(ShapeDistribution, ThreadCountAndRunToRun)
{
  const TriangleMesh mesh = test::MakeDumbbell(24, 0.1);
  ShapeDistributionParameters p;
  p.numberOfSamples = 100;
  p.numberOfThreads = 1;
  const ShapeDistribution one = Geodesic(mesh, p);
  p.numberOfThreads = 2;
  const ShapeDistribution two = Geodesic(mesh, p), again = Geodesic(mesh, p);
  EXPECT_EQ(one.frequency, two.frequency);
  EXPECT_EQ(one.meanDistance, two.meanDistance);
  EXPECT_EQ(two.frequency, again.frequency);
  EXPECT_EQ(one.samples, again.samples);
}

TEST(ShapeDistribution, PairsAcrossComponentsAreSkipped)
{
  const TriangleMesh m = TwoSpheres();
  ShapeDistributionParameters p;
  p.numberOfSamples = 300;
  const ShapeDistribution g = Geodesic(m, p);
  const long long total = 300LL * 299 / 2;
  EXPECT_EQ(g.numberOfPairs + g.numberOfSkippedPairs, total);
  // equal areas: a pair is split with probability 1/2 (2 sigma of 300 samples: 0.06)
  EXPECT_NEAR(static_cast<double>(g.numberOfSkippedPairs) / total, 0.5, 0.06);
  EXPECT_NEAR(std::accumulate(g.frequency.begin(), g.frequency.end(), 0.0), 1.0, 1e-12);
  const ShapeDistribution d = D2(m, p);
  EXPECT_EQ(d.numberOfSkippedPairs, 0);
  EXPECT_EQ(d.numberOfPairs, total);
  // same samples: the D2 pairs closer than 2.5 (the gap between the unit spheres is 3) are
  // exactly the pairs the geodesic histogram counted
  double near = 0.0;
  for (size_t k = 0; k < d.frequency.size(); ++k)
    if (d.binCenters[k] * d.meanDistance < 2.5)
      near += d.frequency[k] * d.numberOfPairs;
  EXPECT_NEAR(near, static_cast<double>(g.numberOfPairs), 1e-6);
}

TEST(ShapeDistribution, PairsBeyondTheRangeGoToTheLastBin)
{
  const TriangleMesh mesh = test::MakeDumbbell(24, 0.1);
  ShapeDistributionParameters p;
  p.numberOfSamples = 200;
  p.range = 1.0; // half of the pairs at least lie beyond the mean
  const ShapeDistribution h = D2(mesh, p);
  EXPECT_GT(h.numberOfPairsBeyondRange, 0);
  EXPECT_GE(h.frequency.back() * h.numberOfPairs, h.numberOfPairsBeyondRange);
  EXPECT_NEAR(std::accumulate(h.frequency.begin(), h.frequency.end(), 0.0), 1.0, 1e-12);
}

TEST(ShapeDistribution, BadParametersAndInputAreErrors)
{
  const TriangleMesh mesh = test::MakeIcosphere(1);
  const FaceGeometry g = ComputeFaceGeometry(mesh);
  const DualGraph graph = BuildDualGraph(mesh);
  const ShortestPaths paths(graph, SurfaceEdgeWeights(mesh, g, graph).geodesic);
  auto bad = [&](auto change) {
    ShapeDistributionParameters p;
    change(p);
    EXPECT_FALSE(p.Validate().empty());
    EXPECT_THROW(ComputeShapeDistribution(g, paths, p), std::invalid_argument);
    EXPECT_THROW(ComputeD2ShapeDistribution(g, p), std::invalid_argument);
  };
  bad([](ShapeDistributionParameters& p) { p.numberOfSamples = 1; });
  bad([](ShapeDistributionParameters& p) { p.numberOfSamples = 10001; });
  bad([](ShapeDistributionParameters& p) { p.numberOfBins = 0; });
  bad([](ShapeDistributionParameters& p) { p.range = 0.0; });
  bad([](ShapeDistributionParameters& p) { p.range = NAN; });
  bad([](ShapeDistributionParameters& p) { p.numberOfThreads = -1; });
  EXPECT_TRUE(ShapeDistributionParameters().Validate().empty());
  // empty mesh; a graph of another mesh
  EXPECT_THROW(ComputeD2ShapeDistribution(FaceGeometry(), ShapeDistributionParameters()),
    std::invalid_argument);
  const FaceGeometry other = ComputeFaceGeometry(test::MakeIcosphere(2));
  EXPECT_THROW(ComputeShapeDistribution(other, paths, ShapeDistributionParameters()),
    std::invalid_argument);
  // all samples on one face: every distance is 0, no scale to normalise by
  TriangleMesh one;
  one.vertices.resize(3, 3);
  one.vertices << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  one.faces.resize(1, 3);
  one.faces << 0, 1, 2;
  EXPECT_THROW(D2(one, ShapeDistributionParameters()), std::invalid_argument);
  // the progress callback can stop the computation
  EXPECT_THROW(ComputeShapeDistribution(g, paths, ShapeDistributionParameters(),
                 [](double) { return false; }),
    Aborted);
}
