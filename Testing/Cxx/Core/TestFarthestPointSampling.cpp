// Max-min (farthest-point) sampling: hand-checked orders, brute force against one Dijkstra per
// sample, the incremental algorithm against naive recomputation, invariants, errors, and the
// measured claim (samples concentrate near the T's flat part boundary under the sampling
// metric, more than under the geodesic metric).
#include "FarthestPointSampling.h"

#include "DualGraph.h"
#include "OffIO.h"
#include "PartAwareMetric.h"
#include "RayCaster.h"
#include "ReferencePoints.h"
#include "SamplingEvaluation.h"
#include "ShortestPaths.h"
#include "TestMeshes.h"
#include "VolumetricShapeImage.h"
#include "VsiWeights.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

using namespace partaware;

namespace
{
/// Part-aware minus geodesic concentration required on the T shape, whole band and its flat
/// front/back part. Measured (BenchSampling, 3 % band, 10 % samples): 1.81 - 1.05 = 0.76 and
/// 1.41 - 1.09 = 0.32; over rates 5/10/20 % and bands 2/3/5 % the smallest differences are 0.40
/// and 0.17. The margins are about half the differences at the tested setting.
constexpr double kTShapeMargin = 0.4;
constexpr double kTShapeFlatMargin = 0.15;

/// The path graph 0 - 1 - ... - (n-1) with the given weights.
DualGraph PathGraph(int n)
{
  DualGraph g;
  g.numberOfFaces = n;
  for (int i = 0; i + 1 < n; ++i)
  {
    g.edges.push_back({ i, i + 1 });
    g.sharedEdges.push_back({ 0, 0 });
  }
  g.offsets.assign(n + 1, 0);
  for (const auto& e : g.edges)
  {
    ++g.offsets[e[0] + 1];
    ++g.offsets[e[1] + 1];
  }
  for (int i = 0; i < n; ++i)
    g.offsets[i + 1] += g.offsets[i];
  g.adjacentEdges.resize(2 * g.edges.size());
  std::vector<int> fill(g.offsets.begin(), g.offsets.end() - 1);
  for (int e = 0; e < g.NumberOfEdges(); ++e)
  {
    g.adjacentEdges[fill[g.edges[e][0]]++] = e;
    g.adjacentEdges[fill[g.edges[e][1]]++] = e;
  }
  return g;
}

/// Random positive weights (no exact ties between path lengths in practice).
Eigen::VectorXd RandomWeights(const DualGraph& g, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.1, 1.0);
  Eigen::VectorXd w(g.NumberOfEdges());
  for (int e = 0; e < w.size(); ++e)
    w(e) = u(rng);
  return w;
}

FarthestPointSamplingParameters Count(int n)
{
  FarthestPointSamplingParameters p;
  p.numberOfSamples = n;
  return p;
}

/// The face farthest from the sources (ties: lowest id), excluding the sources.
int NaiveFarthest(const std::vector<double>& d, const std::vector<int>& samples)
{
  int best = -1;
  for (int f = 0; f < static_cast<int>(d.size()); ++f)
  {
    if (std::find(samples.begin(), samples.end(), f) != samples.end())
      continue;
    if (best < 0 || d[f] > d[best])
      best = f;
  }
  return best;
}
} // namespace

TEST(FarthestPointSampling, PathGraphByHand)
{
  // unit weights on 0-1-2-3-4: farthest from face 0 is 4; then 0 (distance 4); then 2
  // (distance 2 from both); then 1 and 3 tie at distance 1: the lower id, 1, comes first.
  const DualGraph g = PathGraph(5);
  const Eigen::VectorXd w = Eigen::VectorXd::Ones(g.NumberOfEdges());
  const FarthestPointSamplingResult r = FarthestPointSampling(g, w, Count(5));
  EXPECT_EQ(r.samples, (std::vector<int>{ 4, 0, 2, 1, 3 }));
  EXPECT_EQ(r.numberOfComponents, 1);
  ASSERT_EQ(r.selectionDistance.size(), 5u);
  EXPECT_TRUE(std::isinf(r.selectionDistance[0]));
  EXPECT_DOUBLE_EQ(r.selectionDistance[1], 4.0);
  EXPECT_DOUBLE_EQ(r.selectionDistance[2], 2.0);
  EXPECT_DOUBLE_EQ(r.selectionDistance[3], 1.0);
  EXPECT_DOUBLE_EQ(r.selectionDistance[4], 1.0);
  // three samples {4, 0, 2}: face 1 is at distance 1 from 0 (sample index 1) and from 2 (index
  // 2): the tie goes to the earlier sample; face 3 likewise to sample 0 (face 4).
  const FarthestPointSamplingResult three = FarthestPointSampling(g, w, Count(3));
  EXPECT_EQ(three.region, (std::vector<int>{ 1, 1, 2, 0, 0 }));
  EXPECT_EQ(three.distance, (std::vector<double>{ 0, 1, 0, 1, 0 }));
}

TEST(FarthestPointSampling, FirstSampleIsFarthestFromFaceZero)
{
  const TriangleMesh mesh = test::MakeIcosphere(3);
  const DualGraph g = BuildDualGraph(mesh);
  const Eigen::VectorXd w = RandomWeights(g, 3);
  const std::vector<double> d0 = ShortestPaths(g, w).Distances({ 0 });
  const int expected = static_cast<int>(std::max_element(d0.begin(), d0.end()) - d0.begin());
  const FarthestPointSamplingResult a = FarthestPointSampling(g, w, Count(20));
  const FarthestPointSamplingResult b = FarthestPointSampling(g, w, Count(20));
  EXPECT_EQ(a.samples[0], expected);
  EXPECT_EQ(a.samples, b.samples); // run to run
  EXPECT_EQ(a.region, b.region);
  // an explicit first sample is honoured
  FarthestPointSamplingParameters p = Count(20);
  p.firstSample = 77;
  EXPECT_EQ(FarthestPointSampling(g, w, p).samples[0], 77);
}

TEST(FarthestPointSampling, CountAndRateHonouredNoRepeats)
{
  const TriangleMesh mesh = test::MakeIcosphere(3); // 1280 faces
  const DualGraph g = BuildDualGraph(mesh);
  const Eigen::VectorXd w = RandomWeights(g, 5);
  FarthestPointSamplingParameters rate;
  rate.samplingRate = 0.1;
  EXPECT_EQ(FarthestPointSampling(g, w, rate).samples.size(), 128u);
  rate.samplingRate = 0.05;
  EXPECT_EQ(FarthestPointSampling(g, w, rate).samples.size(), 64u);
  rate.samplingRate = 1e-6; // rounds to 0: at least one sample
  EXPECT_EQ(FarthestPointSampling(g, w, rate).samples.size(), 1u);
  for (int n : { 1, 2, 100, 1280 })
  {
    const FarthestPointSamplingResult r = FarthestPointSampling(g, w, Count(n));
    ASSERT_EQ(static_cast<int>(r.samples.size()), n);
    EXPECT_EQ(std::set<int>(r.samples.begin(), r.samples.end()).size(), r.samples.size());
    for (size_t k = 0; k < r.samples.size(); ++k)
    {
      EXPECT_EQ(r.region[r.samples[k]], static_cast<int>(k)); // a sample is in its own region
      EXPECT_EQ(r.distance[r.samples[k]], 0.0);
    }
  }
}

TEST(FarthestPointSampling, RegionsMatchOneDijkstraPerSample)
{
  const TriangleMesh mesh = test::MakeIcosphere(2); // 320 faces
  const DualGraph g = BuildDualGraph(mesh);
  const Eigen::VectorXd w = RandomWeights(g, 11);
  const FarthestPointSamplingResult r = FarthestPointSampling(g, w, Count(30));
  const ShortestPaths paths(g, w);
  std::vector<std::vector<double>> each;
  for (int s : r.samples)
    each.push_back(paths.Distances({ s }));
  for (int f = 0; f < g.numberOfFaces; ++f)
  {
    int best = 0;
    for (int k = 1; k < static_cast<int>(each.size()); ++k)
      if (each[k][f] < each[best][f])
        best = k;
    EXPECT_NEAR(r.distance[f], each[best][f], 1e-12) << "face " << f;
    EXPECT_EQ(r.region[f], best) << "face " << f;
  }
}

TEST(FarthestPointSampling, IncrementalEqualsNaiveRecomputation)
{
  for (unsigned seed : { 1u, 2u, 3u })
  {
    const TriangleMesh mesh = test::MakeIcosphere(3);
    const DualGraph g = BuildDualGraph(mesh);
    const Eigen::VectorXd w = RandomWeights(g, seed);
    const int count = 60;
    const FarthestPointSamplingResult r = FarthestPointSampling(g, w, Count(count));
    // naive: a full multi-source Dijkstra from all samples so far, then the farthest face
    const ShortestPaths paths(g, w);
    std::vector<int> naive = { r.samples[0] };
    std::vector<double> radius;
    while (static_cast<int>(naive.size()) < count)
    {
      const std::vector<double> d = paths.Distances(naive);
      const int next = NaiveFarthest(d, naive);
      radius.push_back(d[next]);
      naive.push_back(next);
    }
    EXPECT_EQ(r.samples, naive) << "seed " << seed;
    for (size_t k = 1; k < naive.size(); ++k)
      EXPECT_NEAR(r.selectionDistance[k], radius[k - 1], 1e-12);
    // max-min invariants: the radius never grows, and covers every face at the end
    for (size_t k = 2; k < naive.size(); ++k)
      EXPECT_LE(r.selectionDistance[k], r.selectionDistance[k - 1]);
    EXPECT_LE(*std::max_element(r.distance.begin(), r.distance.end()),
      r.selectionDistance.back());
  }
}

TEST(FarthestPointSampling, SeedsEveryComponent)
{
  // two spheres side by side: two components
  TriangleMesh a = test::MakeIcosphere(2), mesh;
  mesh.vertices.resize(2 * a.vertices.rows(), 3);
  mesh.faces.resize(2 * a.faces.rows(), 3);
  mesh.vertices << a.vertices, (a.vertices.rowwise() + Eigen::RowVector3d(5, 0, 0));
  mesh.faces << a.faces, (a.faces.array() + static_cast<int>(a.vertices.rows())).matrix();
  const DualGraph g = BuildDualGraph(mesh);
  const Eigen::VectorXd w = RandomWeights(g, 4);
  const FarthestPointSamplingResult r = FarthestPointSampling(g, w, Count(10));
  EXPECT_EQ(r.numberOfComponents, 2);
  EXPECT_LT(r.samples[0], 320);
  EXPECT_GE(r.samples[1], 320); // the second component's seed comes next
  EXPECT_TRUE(std::isinf(r.selectionDistance[1]));
  for (int f = 0; f < g.numberOfFaces; ++f)
  {
    ASSERT_TRUE(std::isfinite(r.distance[f]));
    EXPECT_EQ(r.samples[r.region[f]] < 320, f < 320); // regions stay in their component
  }
  EXPECT_THROW(FarthestPointSampling(g, w, Count(1)), std::invalid_argument);
}

TEST(FarthestPointSampling, BadInputThrows)
{
  const DualGraph g = PathGraph(5);
  const Eigen::VectorXd w = Eigen::VectorXd::Ones(g.NumberOfEdges());
  EXPECT_THROW(FarthestPointSampling(g, w, Count(6)), std::invalid_argument);
  EXPECT_THROW(FarthestPointSampling(g, w, Count(-1)), std::invalid_argument);
  FarthestPointSamplingParameters p;
  p.samplingRate = 0.0;
  EXPECT_THROW(FarthestPointSampling(g, w, p), std::invalid_argument);
  p.samplingRate = 1.5;
  EXPECT_THROW(FarthestPointSampling(g, w, p), std::invalid_argument);
  p = Count(2);
  p.firstSample = 5;
  EXPECT_THROW(FarthestPointSampling(g, w, p), std::invalid_argument);
  EXPECT_THROW(FarthestPointSampling(g, Eigen::VectorXd::Ones(3), Count(2)),
    std::invalid_argument);
  Eigen::VectorXd bad = w;
  bad(1) = std::nan("");
  EXPECT_THROW(FarthestPointSampling(g, bad, Count(2)), std::invalid_argument);
  bad(1) = -1.0;
  EXPECT_THROW(FarthestPointSampling(g, bad, Count(2)), std::invalid_argument);
  EXPECT_THROW(FarthestPointSampling(DualGraph(), Eigen::VectorXd(), Count(1)),
    std::invalid_argument);
  // the progress callback can stop the sampling
  EXPECT_THROW(FarthestPointSampling(g, w, Count(5), [](double) { return false; }), Aborted);
}

// The measured claim of §5.3 on the T shape: with the sampling preset (alpha 0.01, gamma 0.99)
// more samples fall near the flat boundary between post and bar than with geodesic max-min
// sampling of the same count. Band: faces within 3 % of the bounding-box diagonal of the cut.
// Measured (docs/results-sampling.md): see kTShapeMargin.
TEST(FarthestPointSampling, PartAwareConcentratesAtTheFlatBoundary)
{
  if (!HasEmbree())
    GTEST_SKIP() << "built without Embree";
  const TriangleMesh mesh =
    TriangulatePolygons(ReadOffFile(std::string(PARTAWARE_DATA_DIR) + "/t_shape.off")).mesh;
  const FaceGeometry geometry = ComputeFaceGeometry(mesh);
  const DualGraph graph = BuildDualGraph(mesh);
  EdgeWeightSet terms = SurfaceEdgeWeights(mesh, geometry, graph);
  const auto caster = CreateRayCaster("embree", mesh);
  const ReferencePoints refs =
    ComputeReferencePoints(mesh, geometry, graph, *caster, ReferencePointParameters());
  const VolumetricShapeImages vsi =
    ComputeVolumetricShapeImages(mesh, refs.points, *caster, VolumetricShapeImageParameters());
  terms.vsi = NormalizeWeights(VsiWeights(vsi.reaches, graph, VsiWeightParameters()));
  // the T's parts: the post is below z = 2, the bar above (Data/make_shapes.py)
  std::vector<int> labels(mesh.NumberOfFaces());
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
    labels[f] = geometry.centroids(f, 2) < 2.0 ? 0 : 1;
  const std::vector<char> band =
    BoundaryBand(mesh, geometry, graph, labels, 0.03 * BoundingBoxDiagonal(mesh));
  FarthestPointSamplingParameters p;
  p.samplingRate = 0.1;
  const auto partAware = FarthestPointSampling(
    graph, BlendEdgeWeights(terms, MetricWeights::Preset("sampling")), p);
  const auto geodesic = FarthestPointSampling(
    graph, BlendEdgeWeights(terms, MetricWeights::Preset("geodesic")), p);
  const BoundaryBandScore a = ScoreBoundaryBand(geometry, band, partAware.samples);
  const BoundaryBandScore b = ScoreBoundaryBand(geometry, band, geodesic.samples);
  std::printf("band area %.3f: part-aware %d samples (concentration %.2f), geodesic %d (%.2f)\n",
    a.areaFraction, a.samplesInBand, a.concentration, b.samplesInBand, b.concentration);
  EXPECT_GT(a.concentration, b.concentration + kTShapeMargin);
  // the flat part of the band only: the front and back faces (normal +-y), where the boundary
  // has no crease at all
  std::vector<char> flat = band;
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
    flat[f] = band[f] && std::abs(geometry.normals(f, 1)) > 0.99;
  const BoundaryBandScore fa = ScoreBoundaryBand(geometry, flat, partAware.samples);
  const BoundaryBandScore fb = ScoreBoundaryBand(geometry, flat, geodesic.samples);
  std::printf("flat band area %.3f: part-aware %d samples (concentration %.2f), geodesic %d "
              "(%.2f)\n",
    fa.areaFraction, fa.samplesInBand, fa.concentration, fb.samplesInBand, fb.concentration);
  EXPECT_GT(fa.concentration, fb.concentration + kTShapeFlatMargin);
}
