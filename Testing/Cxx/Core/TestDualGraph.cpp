// Dual graph construction and the geodesic / angular edge weights of paper §3.
#include "DualGraph.h"
#include "ShortestPaths.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <utility>
#include <vector>

using namespace partaware;
using partaware::test::MakeGrid;
using partaware::test::MakeIcosphere;
using partaware::test::MakeLFold;

TEST(DualGraph, ClosedSphereHasThreeNeighboursPerFace)
{
  const TriangleMesh m = MakeIcosphere(2);
  const DualGraph g = BuildDualGraph(m);
  EXPECT_EQ(g.NumberOfEdges(), m.NumberOfFaces() * 3 / 2);
  for (int f = 0; f < m.NumberOfFaces(); ++f)
  {
    EXPECT_EQ(g.offsets[f + 1] - g.offsets[f], 3);
  }
  for (int e = 0; e < g.NumberOfEdges(); ++e)
  {
    EXPECT_LT(g.edges[e][0], g.edges[e][1]);
  }
  EXPECT_EQ(ConnectedComponents(g, nullptr), 1);
}

TEST(DualGraph, NonManifoldFinJoinsAllPairs)
{
  const TriangleMesh m = test::MakeNonManifoldFin();
  const DualGraph g = BuildDualGraph(m);
  EXPECT_EQ(g.NumberOfEdges(), 3);
}

// Brute force: every pair of distinct faces sharing an undirected mesh edge (a != b), keyed by
// (i, j); the first shared edge in (a, b) order is kept, as BuildDualGraph documents for folds.
std::map<std::pair<int, int>, std::array<int, 2>> ReferenceDualEdges(const TriangleMesh& m)
{
  std::map<std::array<int, 2>, std::set<int>> facesOfEdge;
  for (int f = 0; f < m.NumberOfFaces(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int a = m.faces(f, k), b = m.faces(f, (k + 1) % 3);
      if (a != b)
      {
        facesOfEdge[{ std::min(a, b), std::max(a, b) }].insert(f);
      }
    }
  }
  std::map<std::pair<int, int>, std::array<int, 2>> edges;
  for (const auto& [edge, faces] : facesOfEdge) // (a, b) order: the first inserted stays
  {
    for (int i : faces)
    {
      for (int j : faces)
      {
        if (i < j)
        {
          edges.emplace(std::make_pair(i, j), edge);
        }
      }
    }
  }
  return edges;
}

TEST(DualGraph, EdgesMatchABruteForceReferenceInFaceOrder)
{
  // A shuffled sphere with a fin (three faces on one edge), a fold (two faces sharing two
  // edges) and a face with a repeated vertex: the cases of the counting sort's buckets.
  TriangleMesh m = MakeIcosphere(2);
  std::vector<std::array<int, 3>> faces;
  for (int f = 0; f < m.NumberOfFaces(); ++f)
  {
    faces.push_back({ m.faces(f, 0), m.faces(f, 1), m.faces(f, 2) });
  }
  std::mt19937 rng(7);
  std::shuffle(faces.begin(), faces.end(), rng);
  const std::array<int, 3> first = faces[0];
  int other = 0; // a vertex that is not on the first face
  while (std::find(first.begin(), first.end(), other) != first.end())
  {
    ++other;
  }
  faces.push_back({ first[1], first[0], other });  // fin on edge (first[0], first[1])
  faces.push_back({ first[0], first[1], first[2] }); // fold: the same three vertices
  faces.push_back({ first[2], first[2], first[0] }); // repeated vertex
  m.faces.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (std::size_t f = 0; f < faces.size(); ++f)
  {
    m.faces.row(static_cast<Eigen::Index>(f)) << faces[f][0], faces[f][1], faces[f][2];
  }
  const DualGraph g = BuildDualGraph(m);
  const auto reference = ReferenceDualEdges(m);
  ASSERT_EQ(g.NumberOfEdges(), static_cast<int>(reference.size()));
  int e = 0;
  for (const auto& [faces, shared] : reference) // std::map: (i, j) order
  {
    EXPECT_EQ(g.edges[e][0], faces.first) << "edge " << e;
    EXPECT_EQ(g.edges[e][1], faces.second) << "edge " << e;
    EXPECT_EQ(g.sharedEdges[e], shared) << "edge " << e;
    ++e;
  }
}

TEST(DualGraph, NegativeVertexIndexIsRejected)
{
  TriangleMesh m = MakeIcosphere(1);
  m.faces(3, 1) = -1;
  EXPECT_THROW(BuildDualGraph(m), std::invalid_argument);
}

TEST(DualGraph, TwoComponents)
{
  TriangleMesh a = MakeIcosphere(1), m;
  m.vertices.resize(2 * a.vertices.rows(), 3);
  m.vertices << a.vertices, (a.vertices.array() + 5.0).matrix();
  m.faces.resize(2 * a.faces.rows(), 3);
  m.faces << a.faces, (a.faces.array() + static_cast<int>(a.vertices.rows())).matrix();
  std::vector<int> comp;
  const DualGraph g = BuildDualGraph(m);
  EXPECT_EQ(ConnectedComponents(g, &comp), 2);
  EXPECT_EQ(comp.front(), 0);
  EXPECT_EQ(comp.back(), 1);
}

TEST(DualGraph, GeodesicWeightOnTwoTriangleSquare)
{
  // unit square split along its diagonal: centroids (2/3,1/3), (1/3,2/3), midpoint (1/2,1/2)
  TriangleMesh m;
  m.vertices.resize(4, 3);
  m.vertices << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0;
  m.faces.resize(2, 3);
  m.faces << 0, 1, 2, 0, 2, 3;
  const DualGraph g = BuildDualGraph(m);
  ASSERT_EQ(g.NumberOfEdges(), 1);
  const Eigen::VectorXd w = GeodesicWeights(m, ComputeFaceGeometry(m), g);
  EXPECT_NEAR(w(0), 2.0 * std::sqrt(2.0) / 6.0, 1e-12);
  EXPECT_DOUBLE_EQ(AngularWeights(ComputeFaceGeometry(m), g)(0), 0.0);
}

TEST(DualGraph, AngularWeightsZeroOnSphere)
{
  const TriangleMesh m = MakeIcosphere(3);
  const Eigen::VectorXd w = AngularWeights(ComputeFaceGeometry(m), BuildDualGraph(m));
  EXPECT_EQ(w.maxCoeff(), 0.0); // a sphere is convex everywhere
}

TEST(DualGraph, AngularWeightsOnlyOnConcaveCrease)
{
  const int n = 8;
  const TriangleMesh m = MakeLFold(n);
  const FaceGeometry geo = ComputeFaceGeometry(m);
  const DualGraph g = BuildDualGraph(m);
  const Eigen::VectorXd w = AngularWeights(geo, g);
  int creaseEdges = 0;
  for (int e = 0; e < g.NumberOfEdges(); ++e)
  {
    const double ax = m.vertices(g.sharedEdges[e][0], 0), az = m.vertices(g.sharedEdges[e][0], 2);
    const double bx = m.vertices(g.sharedEdges[e][1], 0), bz = m.vertices(g.sharedEdges[e][1], 2);
    const bool onCrease = ax == 0 && az == 0 && bx == 0 && bz == 0;
    if (onCrease)
    {
      ++creaseEdges;
      EXPECT_NEAR(w(e), 0.5, 1e-12); // acos(0)/pi for a right angle
    }
    else
    {
      EXPECT_EQ(w(e), 0.0);
    }
  }
  EXPECT_EQ(creaseEdges, n);

  // Flipping every face (normals to the other side) makes the crease convex: weights vanish.
  TriangleMesh flipped = m;
  flipped.faces.col(1).swap(flipped.faces.col(2));
  EXPECT_EQ(AngularWeights(ComputeFaceGeometry(flipped), BuildDualGraph(flipped)).maxCoeff(), 0.0);
}

TEST(DualGraph, NormalizeWeights)
{
  Eigen::VectorXd w(4);
  w << 0.0, 1.0, 2.0, 4.0;
  const Eigen::VectorXd n = NormalizeWeights(w);
  EXPECT_DOUBLE_EQ(n(0), 0.0);
  EXPECT_DOUBLE_EQ(n(1), 0.25);
  EXPECT_DOUBLE_EQ(n(3), 1.0);
  EXPECT_EQ(NormalizeWeights(Eigen::VectorXd::Zero(3)).maxCoeff(), 0.0);
  w(2) = std::nan("");
  EXPECT_THROW(NormalizeWeights(w), std::invalid_argument);
  w(2) = -1;
  EXPECT_THROW(NormalizeWeights(w), std::invalid_argument);
}

namespace
{
// Dual-graph geodesic distance from the face nearest the centre of a unit square grid of n x n
// cells to the face nearest `target`, and the straight-line distance between the two centroids.
std::pair<double, double> PlaneDistance(int n, const Eigen::RowVector3d& target)
{
  const TriangleMesh m = MakeGrid(n);
  const FaceGeometry geo = ComputeFaceGeometry(m);
  const DualGraph g = BuildDualGraph(m);
  const ShortestPaths sp(g, GeodesicWeights(m, geo, g));
  auto nearest = [&](const Eigen::RowVector3d& p) {
    int best = 0;
    for (int f = 1; f < m.NumberOfFaces(); ++f)
      if ((geo.centroids.row(f) - p).norm() < (geo.centroids.row(best) - p).norm())
        best = f;
    return best;
  };
  const int s = nearest(Eigen::RowVector3d(0.5, 0.5, 0)), t = nearest(target);
  return { sp.Distances({ s })[t], (geo.centroids.row(t) - geo.centroids.row(s)).norm() };
}
} // namespace

// The dual graph's centroid-midpoint-centroid paths (paper §3) zig-zag, so on a triangulated
// plane they overestimate the straight-line distance by a factor that depends on the
// tessellation and the direction but NOT on the resolution (measured on this union-jack grid:
// +27% along the axes, up to +44% near 30°; Katz & Tal's dual geodesics share this). What the
// metric needs is consistency: never shorter than the segment, proportional to it along a
// direction, and converging as the mesh is refined. Those are asserted here.
TEST(DualGraph, GeodesicDistanceOnPlaneIsConsistentWithEuclidean)
{
  const Eigen::RowVector3d c(0.5, 0.5, 0);
  for (double angle : { 0.0, 0.3, M_PI / 4 })
  {
    const Eigen::RowVector3d dir(std::cos(angle), std::sin(angle), 0);
    const auto near60 = PlaneDistance(60, c + 0.2 * dir);
    const auto far60 = PlaneDistance(60, c + 0.4 * dir);
    const auto far120 = PlaneDistance(120, c + 0.4 * dir);
    for (const auto& p : { near60, far60, far120 })
    {
      EXPECT_GE(p.first, p.second * (1 - 1e-12));
      EXPECT_LT(p.first, 1.5 * p.second);
    }
    const double ratioNear = near60.first / near60.second;
    const double ratioFar = far60.first / far60.second;
    const double ratioFine = far120.first / far120.second;
    EXPECT_NEAR(ratioFar / ratioNear, 1.0, 0.03) << "angle " << angle;  // proportional
    EXPECT_NEAR(ratioFine / ratioFar, 1.0, 0.03) << "angle " << angle;  // resolution-independent
  }
}
