// The dual of the metric Voronoi regions: known duals of the tetrahedron and octahedron, and a
// valid closed, outward-oriented triangle mesh over farthest-point samples of a sphere.
#include "SampleTessellation.h"

#include "DualGraph.h"
#include "FarthestPointSampling.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <map>
#include <numeric>
#include <set>

using namespace partaware;

namespace
{
TriangleMesh Octahedron()
{
  TriangleMesh m;
  m.vertices.resize(6, 3);
  m.vertices << 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1;
  m.faces.resize(8, 3);
  m.faces << 0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5;
  return m;
}

/// Checks that `t` is a closed, consistently and outward-oriented (seen from the origin)
/// triangle mesh over its vertices with no degenerate or repeated triangle; returns V - E + F.
int CheckClosedOutward(const SampleTessellation& t)
{
  std::map<std::pair<int, int>, int> directed;
  std::set<std::array<int, 3>> keys;
  for (Eigen::Index i = 0; i < t.triangles.rows(); ++i)
  {
    const int a = t.triangles(i, 0), b = t.triangles(i, 1), c = t.triangles(i, 2);
    EXPECT_TRUE(a != b && b != c && a != c) << "triangle " << i;
    for (int v : { a, b, c })
      EXPECT_TRUE(v >= 0 && v < t.vertices.rows());
    std::array<int, 3> key = { a, b, c };
    std::sort(key.begin(), key.end());
    EXPECT_TRUE(keys.insert(key).second) << "repeated triangle " << i;
    const Eigen::Vector3d pa = t.vertices.row(a), pb = t.vertices.row(b), pc = t.vertices.row(c);
    EXPECT_GT((pb - pa).cross(pc - pa).dot(pa + pb + pc), 0.0) << "inward triangle " << i;
    ++directed[{ a, b }];
    ++directed[{ b, c }];
    ++directed[{ c, a }];
  }
  for (const auto& [edge, n] : directed)
  {
    EXPECT_EQ(n, 1) << "edge " << edge.first << "-" << edge.second << " used twice";
    EXPECT_EQ(directed.count({ edge.second, edge.first }), 1u)
      << "boundary edge " << edge.first << "-" << edge.second;
  }
  const int edges = static_cast<int>(directed.size()) / 2;
  return static_cast<int>(t.vertices.rows()) - edges + static_cast<int>(t.triangles.rows());
}
} // namespace

TEST(SampleTessellation, TetrahedronIsSelfDual)
{
  // every face its own region: the 4 vertices each see 3 regions -> 4 triangles
  const TriangleMesh m = test::MakeTetrahedron();
  const std::vector<int> samples = { 0, 1, 2, 3 }, region = { 0, 1, 2, 3 };
  const SampleTessellation t = TessellateSamples(m, ComputeFaceGeometry(m), samples, region);
  EXPECT_EQ(t.vertices.rows(), 4);
  EXPECT_EQ(t.triangles.rows(), 4);
  EXPECT_EQ(t.tripleVertices, 4);
  EXPECT_EQ(t.skippedVertices, 0);
  EXPECT_EQ(CheckClosedOutward(t), 2);
}

TEST(SampleTessellation, OctahedronGivesTheCube)
{
  // the dual of the octahedron is the cube: 6 square Voronoi vertices, 2 triangles each
  const TriangleMesh m = Octahedron();
  std::vector<int> samples(8);
  std::iota(samples.begin(), samples.end(), 0);
  const SampleTessellation t = TessellateSamples(m, ComputeFaceGeometry(m), samples, samples);
  EXPECT_EQ(t.vertices.rows(), 8);
  EXPECT_EQ(t.triangles.rows(), 12);
  EXPECT_EQ(t.polygonVertices, 6);
  EXPECT_EQ(t.duplicateTriangles, 0);
  EXPECT_EQ(CheckClosedOutward(t), 2);
}

TEST(SampleTessellation, SphereSamplesGiveAClosedSurface)
{
  const TriangleMesh mesh = test::MakeIcosphere(4); // 5120 faces
  const FaceGeometry geometry = ComputeFaceGeometry(mesh);
  const DualGraph graph = BuildDualGraph(mesh);
  FarthestPointSamplingParameters p;
  p.samplingRate = 0.02;
  const FarthestPointSamplingResult r =
    FarthestPointSampling(graph, GeodesicWeights(mesh, geometry, graph), p);
  const SampleTessellation t = TessellateSamples(mesh, geometry, r.samples, r.region);
  EXPECT_EQ(t.vertices.rows(), static_cast<Eigen::Index>(r.samples.size()));
  for (size_t i = 0; i < r.samples.size(); ++i)
    EXPECT_EQ(Eigen::RowVector3d(t.vertices.row(i)),
      Eigen::RowVector3d(geometry.centroids.row(r.samples[i])));
  EXPECT_EQ(t.skippedVertices, 0);
  EXPECT_EQ(CheckClosedOutward(t), 2);
  // a closed triangulation of a sphere over V vertices has 2V - 4 triangles
  EXPECT_EQ(t.triangles.rows(), 2 * t.vertices.rows() - 4);
}

TEST(SampleTessellation, BadLabelsThrow)
{
  const TriangleMesh m = test::MakeTetrahedron();
  const FaceGeometry g = ComputeFaceGeometry(m);
  EXPECT_THROW(TessellateSamples(m, g, { 0, 1 }, { 0, 1, 2, 0 }), std::invalid_argument);
  EXPECT_THROW(TessellateSamples(m, g, { 0, 1 }, { 0, 1 }), std::invalid_argument);
  EXPECT_THROW(TessellateSamples(m, g, { 0, 9 }, { 0, 1, 1, 0 }), std::invalid_argument);
}
