// Tests of the vertex metric (VertexGraph.h) and of the k-d tree (KdTree.h).
#include "KdTree.h"
#include "ShortestPaths.h"
#include "VertexGraph.h"
#include "VsiWeightsInternal.h"

#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

using namespace partaware;

TEST(VertexGraph, TetrahedronHasSixEdgesOfEqualLength)
{
  const TriangleMesh m = test::MakeTetrahedron();
  const DualGraph g = BuildVertexGraph(m);
  EXPECT_EQ(g.numberOfFaces, 4);
  ASSERT_EQ(g.NumberOfEdges(), 6);
  for (int v = 0; v < 4; ++v)
    EXPECT_EQ(g.offsets[v + 1] - g.offsets[v], 3);
  for (int e = 0; e < 6; ++e)
  {
    EXPECT_LT(g.edges[e][0], g.edges[e][1]);
    if (e > 0)
      EXPECT_LT(g.edges[e - 1], g.edges[e]); // sorted, no duplicates
  }
  const Eigen::VectorXd len = EdgeLengthWeights(m, g);
  for (int e = 0; e < 6; ++e)
    EXPECT_NEAR(len(e), std::sqrt(8.0), 1e-12);
}

TEST(VertexGraph, GridDistancesAreEdgePathLengths)
{
  // 4 x 4 grid of the unit square: from corner (0,0) to corner (1,1) the union-jack diagonal
  // path gives sqrt(2); to (1,0) along the border 1.
  const TriangleMesh m = test::MakeGrid(4);
  const DualGraph g = BuildVertexGraph(m);
  EXPECT_EQ(g.numberOfFaces, 25);
  EXPECT_EQ(ConnectedComponents(g, nullptr), 1);
  const ShortestPaths paths(g, EdgeLengthWeights(m, g));
  const std::vector<double> d = paths.Distances({ 0 });
  EXPECT_NEAR(d[24], std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(d[4], 1.0, 1e-12);
}

TEST(VertexGraph, UnusedVertexIsItsOwnComponent)
{
  TriangleMesh m = test::MakeTetrahedron();
  m.vertices.conservativeResize(5, 3);
  m.vertices.row(4) << 5, 5, 5;
  EXPECT_EQ(ConnectedComponents(BuildVertexGraph(m), nullptr), 2);
}

TEST(VertexGraph, VertexReachesAreAreaWeightedOneRingMeans)
{
  // Two triangles of different areas sharing the edge (1, 2).
  TriangleMesh m;
  m.vertices.resize(4, 3);
  m.vertices << 0, 0, 0, 1, 0, 0, 0, 1, 0, 3, 1, 0;
  m.faces.resize(2, 3);
  m.faces << 0, 1, 2, 1, 3, 2; // areas 0.5 and 1.5
  const Eigen::VectorXd areas = ComputeFaceGeometry(m).areas;
  ASSERT_NEAR(areas(0), 0.5, 1e-12);
  ASSERT_NEAR(areas(1), 1.5, 1e-12);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  ReachMatrix faces(2, 2);
  faces << 1.0f, nan, 4.0f, 2.0f;
  const ReachMatrix v = VertexReaches(m, areas, faces);
  ASSERT_EQ(v.rows(), 4);
  EXPECT_FLOAT_EQ(v(0, 0), 1.0f); // face 0 only
  EXPECT_TRUE(std::isnan(v(0, 1)));
  EXPECT_FLOAT_EQ(v(1, 0), (0.5f * 1.0f + 1.5f * 4.0f) / 2.0f); // both faces
  EXPECT_FLOAT_EQ(v(1, 1), 2.0f);                              // the NaN of face 0 is ignored
  EXPECT_FLOAT_EQ(v(3, 0), 4.0f);
  EXPECT_THROW(VertexReaches(m, areas, ReachMatrix(3, 2)), std::invalid_argument);
}

TEST(VertexGraph, BlendIsNormalisedGeodesicPlusVsi)
{
  const TriangleMesh m = test::MakeIcosphere(1);
  const DualGraph g = BuildVertexGraph(m);
  const FaceGeometry geometry = ComputeFaceGeometry(m);
  // face reaches: the face centroid's height + 2, one pair
  ReachMatrix faces(m.NumberOfFaces(), 1);
  for (int f = 0; f < m.NumberOfFaces(); ++f)
    faces(f, 0) = static_cast<float>(geometry.centroids(f, 2) + 2.0);
  VsiWeightParameters vp;
  vp.weighting = VsiWeighting::Median;
  MetricWeights w;
  w.geodesic = 0.1;
  w.angular = 0.0;
  w.vsi = 0.9;
  const Eigen::VectorXd blended = VertexMetricWeights(m, g, faces, w, vp);
  const Eigen::VectorXd len = EdgeLengthWeights(m, g);
  const Eigen::VectorXd vsi = VsiWeights(VertexReaches(m, geometry.areas, faces), g, vp);
  const Eigen::VectorXd expected = 0.1 * len / len.maxCoeff() + 0.9 * vsi / vsi.maxCoeff();
  ASSERT_EQ(blended.size(), expected.size());
  EXPECT_LT((blended - expected).cwiseAbs().maxCoeff(), 1e-12);
  // with one pair and no outlier rule the VSI weight is the squared reach difference
  VsiWeightTuning plain;
  plain.fit = VsiGaussianFit::None;
  const int e = 0;
  const ReachMatrix vr = VertexReaches(m, geometry.areas, faces);
  const double d = vr(g.edges[e][0], 0) - vr(g.edges[e][1], 0);
  EXPECT_NEAR(VsiWeights(vr, g, plain)(e), d * d, 1e-5);

  // geodesic only: no reaches needed
  MetricWeights geodesic;
  geodesic.geodesic = 1.0;
  geodesic.angular = geodesic.vsi = 0.0;
  EXPECT_LT((VertexMetricWeights(m, g, ReachMatrix(), geodesic) - len / len.maxCoeff())
              .cwiseAbs()
              .maxCoeff(),
    1e-15);
  // the angular term does not exist on vertices; gamma without reaches is an error
  MetricWeights angular;
  EXPECT_THROW(VertexMetricWeights(m, g, faces, angular), std::invalid_argument);
  EXPECT_THROW(VertexMetricWeights(m, g, ReachMatrix(), w), std::invalid_argument);
}

TEST(KdTree, MatchesBruteForceInSevenDimensions)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  KdTree<Eigen::Dynamic>::Matrix data(500, 7), queries(100, 7);
  for (int i = 0; i < data.rows(); ++i)
    for (int j = 0; j < 7; ++j)
      data(i, j) = u(rng);
  for (int i = 0; i < queries.rows(); ++i)
    for (int j = 0; j < 7; ++j)
      queries(i, j) = u(rng);
  data.row(17) = data.row(3); // a duplicate: ties go to the lower index
  queries.row(0) = data.row(3);
  const KdTree<Eigen::Dynamic> tree(data);
  for (int q = 0; q < queries.rows(); ++q)
  {
    int best = -1;
    double bestD = std::numeric_limits<double>::infinity();
    for (int i = 0; i < data.rows(); ++i)
    {
      const double d = (data.row(i) - queries.row(q)).squaredNorm();
      if (d < bestD)
      {
        bestD = d;
        best = i;
      }
    }
    double d2 = -1;
    EXPECT_EQ(tree.Nearest(queries.row(q).transpose(), &d2), best) << "query " << q;
    EXPECT_DOUBLE_EQ(d2, bestD);
    std::vector<std::pair<double, int>> five;
    tree.Query(queries.row(q).transpose(), 5, -1, five);
    ASSERT_EQ(five.size(), 5u);
    EXPECT_EQ(five[0].second, best);
    for (int k = 1; k < 5; ++k)
      EXPECT_LE(five[k - 1].first, five[k].first);
  }
  EXPECT_EQ(tree.Nearest(queries.row(0).transpose()), 3);
}
