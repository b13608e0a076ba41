// Unit tests of VsiWeights.h: the VSI difference, VSI and SDF edge weights, and the T shape's
// flat part boundary through the whole reference point -> VSI -> weight chain.
#include "DualGraph.h"
#include "Mesh.h"
#include "RayCaster.h"
#include "ReferencePoints.h"
#include "VolumetricShapeImage.h"
#include "VsiWeightsInternal.h"

#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <vector>

namespace
{
using namespace partaware;

const float kNaN = std::numeric_limits<float>::quiet_NaN();

/// A dual graph of `numberOfFaces` faces and the dual `edges`, as VsiWeights() sees it: each
/// edge's shared mesh edge has the same two indices, the adjacency comes from BuildAdjacency().
DualGraph GraphOfEdges(int numberOfFaces, const std::vector<std::array<int, 2>>& edges)
{
  DualGraph g;
  g.numberOfFaces = numberOfFaces;
  g.edges = edges;
  g.sharedEdges = edges;
  BuildAdjacency(g);
  return g;
}

/// Two faces (0 and 1) joined by one dual edge.
DualGraph TwoFaceGraph()
{
  return GraphOfEdges(2, { { 0, 1 } });
}

ReachMatrix Rows(const std::vector<std::vector<double>>& rows)
{
  ReachMatrix m(rows.size(), rows[0].size());
  for (std::size_t i = 0; i < rows.size(); ++i)
  {
    for (std::size_t k = 0; k < rows[i].size(); ++k)
    {
      m(i, k) = rows[i][k];
    }
  }
  return m;
}

// ---- the VSI difference ------------------------------------------------------------------------

TEST(VsiDifference, IdenticalImagesGiveZero)
{
  const std::vector<double> a = { 1.0f, 2.5f, 0.25f, 7.0f, 3.0f, kNaN };
  EXPECT_EQ(VsiDifference(a.data(), a.data(), 6), 0.0);
  const ReachMatrix m = Rows({ a, a });
  const Eigen::VectorXd w = VsiWeights(m, TwoFaceGraph());
  ASSERT_EQ(w.size(), 1);
  EXPECT_EQ(w[0], 0.0);
}

TEST(VsiDifference, HandComputedGaussianWeighting)
{
  // Reach differences 0, 1, 2 -> d = 0, 1, 4: mu = 5/3, sigma^2 = 26/9 (population),
  // mu + 2 sigma = 5.07 keeps all three; (d - mu)^2 / (2 sigma^2) = (25/9, 4/9, 49/9) * 9/52.
  const std::vector<double> a = { 3.0f, 3.0f, 3.0f };
  const std::vector<double> b = { 3.0f, 2.0f, 5.0f };
  const double w0 = std::exp(-25.0 / 52.0), w1 = std::exp(-4.0 / 52.0), w2 = std::exp(-49.0 / 52.0);
  const double expected = (0.0 * w0 + 1.0 * w1 + 4.0 * w2) / (w0 + w1 + w2); // = 1.2848
  EXPECT_NEAR(VsiDifference(a.data(), b.data(), 3), expected, 1e-12);
  EXPECT_NEAR(expected, 1.2848, 1e-4);
  // symmetric
  EXPECT_NEAR(VsiDifference(b.data(), a.data(), 3), expected, 1e-12);
}

TEST(VsiDifference, OutlierAboveTwoDeviationsIsIgnored)
{
  // Seven differences of 1 and one of 7: d = 1 (x7), 49. mu = 7, sigma^2 = (7*36 + 42^2)/8
  // = 252, mu + 2 sigma = 38.7 < 49: the outlier gets weight 0, the rest equal weights, so
  // diff = 1 exactly, where the plain mean would be 7.
  std::vector<double> a(8, 2.0f), b(8, 3.0f);
  b[5] = 9.0f;
  EXPECT_DOUBLE_EQ(VsiDifference(a.data(), b.data(), 8), 1.0);
  // With a looser cut (3 deviations: 54.6 > 49) the outlier counts with its Gaussian weight.
  const double sigma = std::sqrt(252.0);
  const double wIn = std::exp(-36.0 / (2 * 252.0)), wOut = std::exp(-42.0 * 42.0 / (2 * 252.0));
  EXPECT_NEAR(
    VsiDifference(a.data(), b.data(), 8, 3.0), (7 * wIn + 49 * wOut) / (7 * wIn + wOut), 1e-12);
  (void)sigma;
}

TEST(VsiDifference, ConstantDifferencesAndMissingPairs)
{
  // sigma = 0: every d_k = 4, the result is mu = 4.
  const std::vector<double> a = { 1.0f, 2.0f, 3.0f, 4.0f };
  const std::vector<double> b = { 3.0f, 0.0f, 5.0f, 2.0f };
  EXPECT_DOUBLE_EQ(VsiDifference(a.data(), b.data(), 4), 4.0);
  // pairs missing on either side are skipped: only k = 0 and 3 remain (d = 4, 0)
  const std::vector<double> c = { 1.0f, kNaN, 3.0f, 4.0f };
  const std::vector<double> d = { 3.0f, 0.0f, kNaN, 4.0f };
  // d = (4, 0): mu = 2, sigma = 2, limit 6; both weights exp(-4/8): mean 2
  EXPECT_DOUBLE_EQ(VsiDifference(c.data(), d.data(), 4), 2.0);
  // nothing in common: NaN
  const std::vector<double> e = { kNaN, 1.0f, kNaN, kNaN };
  const std::vector<double> f = { 1.0f, kNaN, kNaN, kNaN };
  EXPECT_TRUE(std::isnan(VsiDifference(e.data(), f.data(), 4)));
  EXPECT_THROW(VsiDifference(a.data(), b.data(), 4, -1.0), std::invalid_argument);
}

TEST(VsiWeights, EdgesWithoutCommonPairsGetTheMeanWeight)
{
  // faces 0-1-2-3 in a path; face 3 has no reach in common with face 2.
  const DualGraph g = GraphOfEdges(4, { { 0, 1 }, { 1, 2 }, { 2, 3 } });
  const ReachMatrix m = Rows({ { 1, 1 }, { 3, 3 }, { 4, kNaN }, { kNaN, 2 } });
  const Eigen::VectorXd w = VsiWeights(m, g);
  EXPECT_DOUBLE_EQ(w[0], 4.0);
  EXPECT_DOUBLE_EQ(w[1], 1.0);
  EXPECT_DOUBLE_EQ(w[2], 2.5); // mean of 4 and 1
  // no usable edge at all: 0
  const ReachMatrix none = Rows({ { kNaN }, { kNaN }, { kNaN }, { kNaN } });
  EXPECT_EQ(VsiWeights(none, g), Eigen::VectorXd::Zero(3));
  EXPECT_THROW(VsiWeights(Rows({ { 1 }, { 2 } }), g), std::invalid_argument);
}

TEST(VsiWeights, GlobalFitUsesPooledStatistics)
{
  const DualGraph g = GraphOfEdges(3, { { 0, 1 }, { 1, 2 } });
  // edge 0: differences (1, 1, 1) -> d = (1, 1, 1); edge 1: (0, 0, 3) -> d = (0, 0, 9)
  const ReachMatrix m = Rows({ { 0, 0, 0 }, { 1, 1, 1 }, { 1, 1, 4 } });
  VsiWeightTuning global;
  global.fit = VsiGaussianFit::Global;
  const Eigen::VectorXd w = VsiWeights(m, g, global);
  // pooled d = (1, 1, 1, 0, 0, 9): mu = 2, sigma^2 = (3*1 + 2*4 + 49)/6 = 10, limit 8.32:
  // edge 0 keeps its three equal values -> 1; edge 1 drops 9 and keeps the two zeros -> 0.
  EXPECT_DOUBLE_EQ(w[0], 1.0);
  EXPECT_DOUBLE_EQ(w[1], 0.0);
  // per edge: edge 0 is constant -> 1; edge 1: mu = 3, sigma^2 = 18, limit 11.5 keeps 9:
  VsiWeightTuning edgeFit;
  edgeFit.fit = VsiGaussianFit::PerEdge;
  const Eigen::VectorXd p = VsiWeights(m, g, edgeFit);
  EXPECT_DOUBLE_EQ(p[0], 1.0);
  const double w0 = std::exp(-9.0 / 36.0), w9 = std::exp(-36.0 / 36.0);
  EXPECT_NEAR(p[1], 9.0 * w9 / (2 * w0 + w9), 1e-12);
  // clipped (the default): the same pooled fit, but 9 is clipped to the limit 2 + 2 sqrt(10)
  // instead of dropped, and the values are averaged: edge 0 -> 1, edge 1 -> limit / 3.
  VsiWeightTuning clipped;
  clipped.fit = VsiGaussianFit::Clipped;
  const Eigen::VectorXd c = VsiWeights(m, g, clipped);
  EXPECT_DOUBLE_EQ(c[0], 1.0);
  EXPECT_NEAR(c[1], (2.0 + 2.0 * std::sqrt(10.0)) / 3.0, 1e-12);
  // a looser limit (3 deviations: 11.5 > 9) keeps the value: the plain mean 3
  clipped.outlierDeviations = 3.0;
  EXPECT_NEAR(VsiWeights(m, g, clipped)[1], 3.0, 1e-12);
  EXPECT_EQ(VsiWeightTuning().fit, VsiGaussianFit::Clipped);
}

TEST(VsiWeights, PublicRulesAreTheirTunings)
{
  // CLIPPED and GLOBAL are the pooled fits with c = 2; MEDIAN is no fit after one median pass
  const DualGraph g = GraphOfEdges(3, { { 0, 1 }, { 1, 2 } });
  const ReachMatrix m = Rows({ { 0, 0, 0 }, { 1, 1, 1 }, { 1, 1, 4 } });
  EXPECT_EQ(VsiWeightParameters().weighting, VsiWeighting::Clipped);
  VsiWeightParameters p;
  VsiWeightTuning t;
  t.fit = VsiGaussianFit::Clipped;
  EXPECT_EQ(VsiWeights(m, g, p), VsiWeights(m, g, t));
  EXPECT_NEAR(VsiWeights(m, g, p)[1], (2.0 + 2.0 * std::sqrt(10.0)) / 3.0, 1e-12);
  p.weighting = VsiWeighting::Global;
  t.fit = VsiGaussianFit::Global;
  EXPECT_EQ(VsiWeights(m, g, p), VsiWeights(m, g, t));
  EXPECT_DOUBLE_EQ(VsiWeights(m, g, p)[1], 0.0); // the 9 is dropped as an outlier
  p.weighting = VsiWeighting::Median;
  t.fit = VsiGaussianFit::None;
  EXPECT_EQ(VsiWeights(m, g, p), VsiWeights(MedianFilterReaches(m, g, 1), g, t));
}

TEST(VsiWeights, UnweightedIsThePlainMean)
{
  const ReachMatrix m = Rows({ { 2, 2, 2, 2, 2, 2, 2, 2 }, { 3, 3, 3, 3, 3, 9, 3, 3 } });
  VsiWeightTuning none;
  none.fit = VsiGaussianFit::None;
  EXPECT_DOUBLE_EQ(VsiWeights(m, TwoFaceGraph(), none)[0], 7.0); // (7 * 1 + 49) / 8
  VsiWeightTuning perEdgeFit;
  perEdgeFit.fit = VsiGaussianFit::PerEdge;
  EXPECT_DOUBLE_EQ(VsiWeights(m, TwoFaceGraph(), perEdgeFit)[0], 1.0); // the outlier cut
}

TEST(VsiWeights, ClipSlopeBetweenHardClipAndNoClip)
{
  // The GlobalFitUsesPooledStatistics graph: pooled limit L = 2 + 2 sqrt(10), edge 1 has d =
  // (0, 0, 9) with 9 > L: it counts as L + s (9 - L).
  const DualGraph g = GraphOfEdges(3, { { 0, 1 }, { 1, 2 } });
  const ReachMatrix m = Rows({ { 0, 0, 0 }, { 1, 1, 1 }, { 1, 1, 4 } });
  const double limit = 2.0 + 2.0 * std::sqrt(10.0);
  for (const double slope : { 0.0, 0.25, 1.0 })
  {
    VsiWeightTuning p;
    p.clipSlope = slope;
    const Eigen::VectorXd w = VsiWeights(m, g, p);
    EXPECT_DOUBLE_EQ(w[0], 1.0);
    EXPECT_NEAR(w[1], (limit + slope * (9.0 - limit)) / 3.0, 1e-12) << slope;
  }
  VsiWeightTuning bad;
  bad.clipSlope = 1.5;
  EXPECT_THROW(VsiWeights(m, g, bad), std::invalid_argument);
  bad.clipSlope = -0.1;
  EXPECT_THROW(VsiWeights(m, g, bad), std::invalid_argument);
  bad.clipSlope = 0.0;
  bad.medianRings = -1;
  EXPECT_THROW(VsiWeights(m, g, bad), std::invalid_argument);
}

TEST(VsiWeights, CrossSectionCountsThePairsAcrossTheStep)
{
  // Two pairs: the step from face 0 to face 1 runs along pair 0's direction, so only pair 1
  // (the one across the step) counts; without the weighting both do.
  const Points directions = SphereDirections(4);
  Points centroids(2, 3);
  centroids.row(0) = Eigen::RowVector3d(1.0, 2.0, 3.0);
  centroids.row(1) = centroids.row(0) + 0.25 * directions.row(0);
  const ReachMatrix m = Rows({ { 1.0, 1.0 }, { 5.0, 2.0 } }); // d = (16, 1)
  VsiWeightParameters p;
  p.crossSectionPower = 2.0;
  const double c = directions.row(0).dot(directions.row(2));
  const double w1 = std::pow(1.0 - c * c, 2.0); // pair 0: (1 - 1)^2 = 0
  EXPECT_NEAR(VsiWeights(m, TwoFaceGraph(), centroids, p)[0], w1 * 1.0 / w1, 1e-12);
  EXPECT_DOUBLE_EQ(VsiWeights(m, TwoFaceGraph(), p)[0], 8.5); // no centroids: all pairs
  p.crossSectionPower = 0.0;
  EXPECT_DOUBLE_EQ(VsiWeights(m, TwoFaceGraph(), centroids, p)[0], 8.5);
  // The weight depends on the step's direction only, not on its length or sign.
  p.crossSectionPower = 192.0;
  Points swapped = centroids;
  swapped.row(1) = centroids.row(0) - 3.0 * directions.row(0);
  EXPECT_NEAR(VsiWeights(m, TwoFaceGraph(), centroids, p)[0],
    VsiWeights(m, TwoFaceGraph(), swapped, p)[0], 1e-12);
  // A step of length 0 counts every pair alike.
  Points same = centroids;
  same.row(1) = centroids.row(0);
  EXPECT_DOUBLE_EQ(VsiWeights(m, TwoFaceGraph(), same, p)[0], 8.5);
  p.crossSectionPower = -1.0;
  EXPECT_THROW(VsiWeights(m, TwoFaceGraph(), centroids, p), std::invalid_argument);
  p.crossSectionPower = 2.0;
  EXPECT_THROW(VsiWeights(m, TwoFaceGraph(), Points(3, 3), p), std::invalid_argument);
}

TEST(VsiWeights, CrossSectionWeightsFollowTheirPowerWholeOrNot)
{
  // Three pairs, a step along neither: diff = sum_k w_k d_k / sum_k w_k with
  // w_k = (1 - (d_k . u)^2)^p, for an odd whole power (computed by repeated squaring) and a
  // fractional one (std::pow).
  const Points directions = SphereDirections(6);
  const Eigen::RowVector3d u = Eigen::RowVector3d(1.0, 2.0, 2.0) / 3.0;
  Points centroids(2, 3);
  centroids.row(0) = Eigen::RowVector3d(-4.0, 0.5, 7.0);
  centroids.row(1) = centroids.row(0) + 0.01 * u;
  const ReachMatrix m = Rows({ { 0.0, 0.0, 0.0 }, { 4.0, 1.0, 2.0 } }); // d = (16, 1, 4)
  const double d[3] = { 16.0, 1.0, 4.0 };
  for (const double power : { 3.0, 2.5, 7.0 })
  {
    double sum = 0.0, weights = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      const double c = directions.row(2 * k).dot(u);
      const double w = std::pow(1.0 - c * c, power);
      sum += w * d[k];
      weights += w;
    }
    VsiWeightParameters p;
    p.crossSectionPower = power;
    EXPECT_NEAR(VsiWeights(m, TwoFaceGraph(), centroids, p)[0], sum / weights, 1e-12) << power;
  }
}

TEST(MedianFilterReaches, RemovesSpikesKeepsSteps)
{
  // A path of 6 faces 0-1-2-3-4-5. Pair 0: a step between faces 2 and 3 (1 | 3); pair 1: a
  // spike at face 1; pair 2: missing at faces 0 and 4.
  const DualGraph g = GraphOfEdges(6, { { 0, 1 }, { 1, 2 }, { 2, 3 }, { 3, 4 }, { 4, 5 } });
  const ReachMatrix m = Rows({ { 1, 2, kNaN }, { 1, 9, 4 }, { 1, 2, 6 }, { 3, 2, 8 },
    { 3, 2, kNaN }, { 3, 2, 5 } });
  const ReachMatrix f = MedianFilterReaches(m, g, 1, 1);
  // pair 0, the step: face 2 sees {1, 1, 3} -> 1, face 3 sees {1, 3, 3} -> 3: it stays put.
  // The end faces see two values: {1, 1} and {3, 3}.
  const std::vector<double> step = { 1, 1, 1, 3, 3, 3 };
  // pair 1, the spike at face 1: {2, 9, 2} -> 2; faces 0 and 2 see {2, 9} and {9, 2, 2}.
  const std::vector<double> spike = { 5.5f, 2, 2, 2, 2, 2 };
  // pair 2, with the missing values left out: face 0 {4} -> 4, face 1 {4, 6} -> 5, face 2
  // {4, 6, 8} -> 6, face 3 {6, 8} -> 7, face 4 {8, 5} -> 6.5, face 5 {5} -> 5.
  const std::vector<double> missing = { 4, 5, 6, 7, 6.5f, 5 };
  for (int face = 0; face < 6; ++face)
  {
    EXPECT_FLOAT_EQ(f(face, 0), step[face]) << face;
    EXPECT_FLOAT_EQ(f(face, 1), spike[face]) << face;
    EXPECT_FLOAT_EQ(f(face, 2), missing[face]) << face;
  }
  // all missing stays missing; 0 passes is the identity; two passes: face 0 of pair 1 sees
  // {5.5, 2} -> 3.75
  const ReachMatrix allMissing = Rows({ { kNaN }, { kNaN }, { kNaN }, { kNaN }, { kNaN }, { kNaN } });
  EXPECT_TRUE(std::isnan(MedianFilterReaches(allMissing, g, 1)(2, 0)));
  const ReachMatrix same = MedianFilterReaches(m, g, 0);
  EXPECT_FLOAT_EQ(same(1, 1), 9.0f);
  EXPECT_FLOAT_EQ(MedianFilterReaches(m, g, 2)(0, 1), 3.75f);
  // a graph without its CSR adjacency is handled; bad arguments are rejected
  DualGraph bare = g;
  bare.offsets.clear();
  bare.adjacentEdges.clear();
  EXPECT_EQ(MedianFilterReaches(m, bare, 1), f);
  EXPECT_THROW(MedianFilterReaches(m, g, -1), std::invalid_argument);
  EXPECT_THROW(MedianFilterReaches(Rows({ { 1 } }), g, 1), std::invalid_argument);
  // VsiWeights with medianRings = the weights of the filtered reaches
  VsiWeightTuning p;
  p.medianRings = 1;
  VsiWeightTuning plain;
  EXPECT_EQ(VsiWeights(m, g, p), VsiWeights(f, g, plain));
}

TEST(VsiWeights, ThreadIndependentAndDeterministic)
{
  const TriangleMesh mesh = test::MakeIcosphere(4, 1.0);
  const DualGraph graph = BuildDualGraph(mesh);
  std::mt19937 rng(21);
  std::uniform_real_distribution<float> u(0.5f, 2.0f);
  ReachMatrix reaches(mesh.NumberOfFaces(), 50);
  for (int f = 0; f < reaches.rows(); ++f)
  {
    for (int k = 0; k < 50; ++k)
    {
      reaches(f, k) = (f * 50 + k) % 37 == 0 ? kNaN : u(rng);
    }
  }
  for (const VsiGaussianFit fit : { VsiGaussianFit::PerEdge, VsiGaussianFit::Global,
         VsiGaussianFit::None, VsiGaussianFit::Clipped })
  {
    VsiWeightTuning one, two;
    one.fit = two.fit = fit;
    one.numberOfThreads = 1;
    two.numberOfThreads = 2;
    const Eigen::VectorXd a = VsiWeights(reaches, graph, one);
    const Eigen::VectorXd b = VsiWeights(reaches, graph, two);
    EXPECT_EQ(a, b) << int(fit);
    EXPECT_EQ(b, VsiWeights(reaches, graph, two)) << int(fit);
    EXPECT_TRUE(a.allFinite());
    EXPECT_GE(a.minCoeff(), 0.0);
    one.medianRings = two.medianRings = 2;
    one.clipSlope = two.clipSlope = 0.3;
    EXPECT_EQ(VsiWeights(reaches, graph, one), VsiWeights(reaches, graph, two)) << int(fit);
  }
}

TEST(SdfWeights, AbsoluteDiameterDifferences)
{
  const DualGraph g = GraphOfEdges(3, { { 0, 1 }, { 0, 2 } });
  Eigen::VectorXd d(3);
  d << 1.0, 3.5, 0.25;
  const Eigen::VectorXd w = SdfWeights(d, g);
  EXPECT_DOUBLE_EQ(w[0], 2.5);
  EXPECT_DOUBLE_EQ(w[1], 0.75);
  EXPECT_THROW(SdfWeights(Eigen::VectorXd::Zero(2), g), std::invalid_argument);
  d[1] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(SdfWeights(d, g), std::invalid_argument);
}

// ---- the T shape -------------------------------------------------------------------------------

TEST(VsiWeights, TShapeFlatPartBoundary)
{
  if (!HasEmbree())
  {
    GTEST_SKIP() << "needs the Embree backend (about 0.7M rays)";
  }
  // The T (see test::MakeTShape): the front and back faces (y = +-0.5) are one plane across
  // the junction: there the part boundary z = 2, |x| < 0.5 is flat.
  const TriangleMesh mesh = test::MakeTShape();
  const FaceGeometry geometry = ComputeFaceGeometry(mesh);
  const DualGraph graph = BuildDualGraph(mesh);
  const auto caster = CreateRayCaster("embree", mesh);
  // The outlier rules on the smoothed inscribed-sphere centres (no recentring pass): the
  // ratios below were measured on those points.
  ReferencePointParameters centres;
  centres.recentringPasses = 0;
  const ReferencePoints references =
    ComputeReferencePoints(mesh, geometry, graph, *caster, centres);
  const VolumetricShapeImages vsi =
    ComputeVolumetricShapeImages(mesh, references.points, *caster, {});
  VsiWeightTuning perEdgeFit;
  perEdgeFit.fit = VsiGaussianFit::PerEdge;
  const Eigen::VectorXd perEdge = VsiWeights(vsi.reaches, graph, perEdgeFit);
  VsiWeightTuning globalFit;
  globalFit.fit = VsiGaussianFit::Global;
  const Eigen::VectorXd global = VsiWeights(vsi.reaches, graph, globalFit);
  const Eigen::VectorXd angular = AngularWeights(geometry, graph);

  std::vector<int> boundary, inside;
  for (int e = 0; e < graph.NumberOfEdges(); ++e)
  {
    const int i = graph.edges[e][0], j = graph.edges[e][1];
    const Eigen::RowVector3d a = mesh.vertices.row(graph.sharedEdges[e][0]);
    const Eigen::RowVector3d b = mesh.vertices.row(graph.sharedEdges[e][1]);
    const bool front =
      std::abs(geometry.normals(i, 1)) > 0.9 && std::abs(geometry.normals(j, 1)) > 0.9;
    if (front && std::abs(a.z() - 2.0) < 1e-9 && std::abs(b.z() - 2.0) < 1e-9 &&
      std::max(std::abs(a.x()), std::abs(b.x())) <= 0.5 + 1e-9)
    {
      boundary.push_back(e);
      continue;
    }
    // inside a part: both faces at least 1 (one stem width) away from the junction block
    auto farFromJunction = [&](int f)
    {
      const Eigen::RowVector3d c = geometry.centroids.row(f);
      return c.z() < 1.0 || std::abs(c.x()) > 1.5;
    };
    if (farFromJunction(i) && farFromJunction(j))
    {
      inside.push_back(e);
    }
  }
  ASSERT_EQ(boundary.size(), 20u); // 10 mesh edges on the front plane, 10 on the back
  auto mean = [](const Eigen::VectorXd& w, const std::vector<int>& set)
  {
    double s = 0.0;
    for (const int e : set)
    {
      s += w[e];
    }
    return s / set.size();
  };
  for (const int e : boundary)
  {
    EXPECT_EQ(angular[e], 0.0) << "the boundary is flat";
  }
  VsiWeightTuning unweighted;
  unweighted.fit = VsiGaussianFit::None;
  const Eigen::VectorXd plain = VsiWeights(vsi.reaches, graph, unweighted);
  const double ratio = mean(perEdge, boundary) / mean(perEdge, inside);
  const double globalRatio = mean(global, boundary) / mean(global, inside);
  const double plainRatio = mean(plain, boundary) / mean(plain, inside);
  const Eigen::VectorXd clipped = VsiWeights(vsi.reaches, graph, VsiWeightTuning());
  const double clippedRatio = mean(clipped, boundary) / mean(clipped, inside);
  std::printf("T shape: %d faces, %d boundary / %d inside edges; per-edge fit: boundary mean "
              "%.4g, inside mean %.4g, ratio %.1f; global fit: ratio %.1f; unweighted: ratio "
              "%.1f; clipped (default): ratio %.1f; angular on boundary %.3g\n",
    mesh.NumberOfFaces(), int(boundary.size()), int(inside.size()), mean(perEdge, boundary),
    mean(perEdge, inside), ratio, globalRatio, plainRatio, clippedRatio, mean(angular, boundary));
  // The median filter of the reaches (one pass) removes single-face spikes but keeps the
  // junction's step: with no outlier rule the contrast rises (measured 15.0 -> 17.9).
  VsiWeightTuning medianPlain;
  medianPlain.fit = VsiGaussianFit::None;
  medianPlain.medianRings = 1;
  const Eigen::VectorXd median = VsiWeights(vsi.reaches, graph, medianPlain);
  const double medianRatio = mean(median, boundary) / mean(median, inside);
  std::printf("median filter + no outlier rule: ratio %.1f\n", medianRatio);
  EXPECT_GT(medianRatio, plainRatio);
  // Demanded ratio: 2.5 (measured 3.2 with the default parameters; 4.1 with 10 passes and 8
  // Euclidean neighbours, 2.6 with 3 passes and 8).
  // Why not 10: inside a box part the reach along a fixed direction does not change when the
  // point moves (the chord ends on the same two planes), so inside weights come only from
  // reference-point noise (the medial sheets of a box are its diagonal planes, and points near
  // them step by about a cell per edge). Across the flat boundary only the ray pairs at small
  // elevation switch between a stem chord (~1) and a bar chord (~4); they are a minority of
  // the 50 pairs, and the paper's cut at mu + 2 sigma discards a minority of large d_k when
  // fewer than ~20 % of the pairs carry it. That is also why the unweighted mean separates
  // the T better, while the global fit, whose mu and sigma describe typical edges, cuts the
  // boundary edges' large values as outliers and loses the contrast entirely.
  // The default (clipped: pooled fit, outliers clipped to mu + 2 sigma, not dropped) keeps most
  // of the per-edge contrast (measured 2.9): the clip caps the few large d_k at the limit but
  // still counts them, so it demands the same 2.5; dropping them (global) must lose it.
  // With the pairs weighted by the cross-section rule (VsiWeightParameters::crossSectionPower)
  // the 20 edges on z = 2 are not what stands out: that rule is checked on the distance along
  // the front (Tool.TJunction), not by this ratio.
  const Eigen::VectorXd crossSection = VsiWeights(vsi.reaches, graph, geometry.centroids);
  std::printf("cross-section: ratio %.1f\n",
    mean(crossSection, boundary) / mean(crossSection, inside));
  EXPECT_GT(ratio, 2.5);
  EXPECT_GT(clippedRatio, 2.5);
  EXPECT_GT(plainRatio, ratio);
  EXPECT_GT(plainRatio, clippedRatio);
  EXPECT_LT(globalRatio, 0.5 * clippedRatio);
}

} // namespace
