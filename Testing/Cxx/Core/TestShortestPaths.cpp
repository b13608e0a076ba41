// Boost.Graph Dijkstra on the dual graph: brute-force comparison and metric invariants.
#include "DualGraph.h"
#include "ShortestPaths.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <random>

using namespace partaware;

namespace
{
// A random connected "dual graph" (not from a mesh): a spanning path plus random chords.
DualGraph RandomGraph(int n, int extra, std::mt19937& rng)
{
  DualGraph g;
  g.numberOfFaces = n;
  std::uniform_int_distribution<int> pick(0, n - 1);
  for (int i = 0; i + 1 < n; ++i)
    g.edges.push_back({ i, i + 1 });
  for (int k = 0; k < extra; ++k)
  {
    int a = pick(rng), b = pick(rng);
    if (a == b)
      continue;
    g.edges.push_back({ std::min(a, b), std::max(a, b) });
  }
  g.sharedEdges.assign(g.edges.size(), { 0, 0 });
  return g;
}
} // namespace

TEST(ShortestPaths, MatchesFloydWarshall)
{
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial)
  {
    const int n = 30;
    const DualGraph g = RandomGraph(n, 40, rng);
    Eigen::VectorXd w(g.NumberOfEdges());
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int e = 0; e < w.size(); ++e)
      w(e) = (e % 7 == 0) ? 0.0 : u(rng); // zero weights are allowed
    Eigen::MatrixXd fw = Eigen::MatrixXd::Constant(n, n, kUnreachable);
    for (int i = 0; i < n; ++i)
      fw(i, i) = 0;
    for (int e = 0; e < g.NumberOfEdges(); ++e)
    {
      const int a = g.edges[e][0], b = g.edges[e][1];
      fw(a, b) = fw(b, a) = std::min(fw(a, b), w(e));
    }
    for (int k = 0; k < n; ++k)
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
          fw(i, j) = std::min(fw(i, j), fw(i, k) + fw(k, j));
    const ShortestPaths sp(g, w);
    for (int s = 0; s < n; ++s)
    {
      const std::vector<double> d = sp.Distances({ s });
      for (int t = 0; t < n; ++t)
        EXPECT_NEAR(d[t], fw(s, t), 1e-12);
    }
    // multi-source = min over the sources
    std::vector<int> nearest;
    const std::vector<double> d = sp.Distances({ 3, 17, 25 }, &nearest);
    const int src[3] = { 3, 17, 25 };
    for (int t = 0; t < n; ++t)
    {
      const double m = std::min({ fw(3, t), fw(17, t), fw(25, t) });
      EXPECT_NEAR(d[t], m, 1e-12);
      ASSERT_GE(nearest[t], 0);
      EXPECT_NEAR(fw(src[nearest[t]], t), m, 1e-12);
    }
  }
}

TEST(ShortestPaths, MetricInvariantsOnSphere)
{
  const TriangleMesh m = test::MakeIcosphere(3);
  const FaceGeometry geo = ComputeFaceGeometry(m);
  const DualGraph g = BuildDualGraph(m);
  const ShortestPaths sp(g, NormalizeWeights(GeodesicWeights(m, geo, g)));
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> pick(0, m.NumberOfFaces() - 1);
  std::vector<int> faces(12);
  for (int& f : faces)
    f = pick(rng);
  std::vector<std::vector<double>> d;
  for (int f : faces)
    d.push_back(sp.Distances({ f }));
  for (size_t a = 0; a < faces.size(); ++a)
  {
    EXPECT_EQ(d[a][faces[a]], 0.0);
    for (size_t b = 0; b < faces.size(); ++b)
    {
      EXPECT_NEAR(d[a][faces[b]], d[b][faces[a]], 1e-12); // symmetry
      for (size_t c = 0; c < faces.size(); ++c)           // triangle inequality
        EXPECT_LE(d[a][faces[c]], d[a][faces[b]] + d[b][faces[c]] + 1e-12);
    }
  }
}

TEST(ShortestPaths, UnreachableAcrossComponentsAndBadInput)
{
  DualGraph g;
  g.numberOfFaces = 4;
  g.edges = { { 0, 1 }, { 2, 3 } };
  g.sharedEdges = { { 0, 0 }, { 0, 0 } };
  Eigen::VectorXd w = Eigen::VectorXd::Ones(2);
  const ShortestPaths sp(g, w);
  std::vector<int> nearest;
  const std::vector<double> d = sp.Distances({ 0 }, &nearest);
  EXPECT_EQ(d[1], 1.0);
  EXPECT_EQ(d[2], kUnreachable);
  EXPECT_EQ(nearest[2], -1);
  EXPECT_THROW(sp.Distances({ 4 }), std::out_of_range);
  EXPECT_THROW(sp.Distances({}), std::out_of_range);
  w(1) = -1;
  EXPECT_THROW(ShortestPaths(g, w), std::invalid_argument);
  EXPECT_THROW(ShortestPaths(g, Eigen::VectorXd::Ones(3)), std::invalid_argument);
}

TEST(ShortestPaths, ParallelQueriesMatchSerial)
{
  const TriangleMesh m = test::MakeIcosphere(3);
  const FaceGeometry geo = ComputeFaceGeometry(m);
  const DualGraph g = BuildDualGraph(m);
  const ShortestPaths sp(g, GeodesicWeights(m, geo, g));
  const int q = 16;
  std::vector<std::vector<double>> serial(q), parallel(q);
  for (int s = 0; s < q; ++s)
    serial[s] = sp.Distances({ s * 37 });
#pragma omp parallel for num_threads(2)
  for (int s = 0; s < q; ++s)
    parallel[s] = sp.Distances({ s * 37 });
  for (int s = 0; s < q; ++s)
    EXPECT_EQ(serial[s], parallel[s]);
}
