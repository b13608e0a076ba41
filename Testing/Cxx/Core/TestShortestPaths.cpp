// Boost.Graph Dijkstra on the dual graph: brute-force comparison and metric invariants.
#include "DualGraph.h"
#include "ShortestPaths.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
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

TEST(ShortestPaths, RowIntoABufferOverwritesItAndEqualsTheVector)
{
  // The landmark rows' form: written into a caller's buffer, which holds stale values from the
  // previous row (here NaN and another source's distances), across two components.
  TriangleMesh m = test::MakeIcosphere(2);
  const TriangleMesh second = test::MakeIcosphere(1);
  const Eigen::Index nf1 = m.faces.rows(), nv1 = m.vertices.rows();
  m.vertices.conservativeResize(nv1 + second.vertices.rows(), 3);
  m.vertices.bottomRows(second.vertices.rows()) = second.vertices.rowwise() + Eigen::RowVector3d(5, 0, 0);
  m.faces.conservativeResize(nf1 + second.faces.rows(), 3);
  m.faces.bottomRows(second.faces.rows()) = second.faces.array() + static_cast<int>(nv1);
  const FaceGeometry geo = ComputeFaceGeometry(m);
  const DualGraph g = BuildDualGraph(m);
  const ShortestPaths sp(g, GeodesicWeights(m, geo, g));
  const int n = sp.NumberOfNodes();
  std::vector<double> buffer(n, std::nan(""));
  for (int source : { 0, 17, static_cast<int>(nf1) + 3 })
  {
    sp.Distances(source, buffer.data());
    EXPECT_EQ(buffer, sp.Distances(std::vector<int>{ source })) << "source " << source;
    EXPECT_EQ(buffer[source], 0.0);
    EXPECT_EQ(buffer[source < nf1 ? n - 1 : 0], kUnreachable);
  }
  EXPECT_THROW(sp.Distances(n, buffer.data()), std::out_of_range);
  EXPECT_THROW(sp.Distances(-1, buffer.data()), std::out_of_range);
  EXPECT_THROW(sp.Distances(0, nullptr), std::invalid_argument);
}

TEST(ShortestPaths, PrunedSearchKeepsTheNearestSourceField)
{
  // Improve() from one source after another gives the multi-source distances, and each search
  // settles exactly the faces whose distance it lowered (the new source's Voronoi region).
  const partaware::TriangleMesh mesh = partaware::test::MakeIcosphere(3);
  const partaware::DualGraph graph = partaware::BuildDualGraph(mesh);
  const partaware::FaceGeometry geometry = partaware::ComputeFaceGeometry(mesh);
  const partaware::ShortestPaths paths(graph, partaware::GeodesicWeights(mesh, geometry, graph));
  const int n = mesh.NumberOfFaces();
  std::vector<double> field(n, partaware::kUnreachable);
  std::vector<int> sources;
  for (const int source : { 0, n / 3, n / 2, n - 1, 7 })
  {
    const std::vector<double> before = field;
    std::vector<int> settled;
    paths.Improve(source, field, [&](int face) { settled.push_back(face); });
    sources.push_back(source);
    ASSERT_FALSE(settled.empty());
    EXPECT_EQ(settled.front(), source);
    std::vector<char> seen(n, 0);
    for (int f : settled)
    {
      EXPECT_EQ(seen[f], 0) << "settled twice";
      seen[f] = 1;
    }
    for (int f = 0; f < n; ++f)
    {
      // settled = lowered (or the source itself); everything else is untouched
      EXPECT_EQ(seen[f] != 0, field[f] < before[f] || f == source) << f;
    }
    const std::vector<double> all = paths.Distances(sources);
    for (int f = 0; f < n; ++f)
    {
      EXPECT_DOUBLE_EQ(field[f], all[f]) << f;
    }
    if (sources.size() > 1)
    {
      EXPECT_LT(settled.size(), static_cast<std::size_t>(n)) << "the search is pruned";
    }
  }
  EXPECT_THROW(paths.Improve(-1, field), std::out_of_range);
  std::vector<double> wrongSize(3, 0.0);
  EXPECT_THROW(paths.Improve(0, wrongSize), std::invalid_argument);
  // an exception from the callback leaves the solver usable
  std::vector<double> fresh(n, partaware::kUnreachable);
  EXPECT_THROW(paths.Improve(0, fresh, [](int) { throw std::runtime_error("stop"); }),
    std::runtime_error);
  std::vector<double> again(n, partaware::kUnreachable);
  paths.Improve(0, again);
  EXPECT_EQ(again, paths.Distances({ 0 }));
}
