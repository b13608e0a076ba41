// Helpers shared by the segmentation tests (TestSpectralSegmentation, TestFuzzySegmentation):
// a mesh with its dual graph, geometry and geodesic-angular weights, two disjoint spheres, the
// dumbbell's split check, and PSB model 1 with its human segmentations.
#pragma once

#include "DualGraph.h"
#include "Mesh.h"
#include "OffIO.h"
#include "PartAwareMetric.h"
#include "SegIO.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace partaware
{
namespace test
{

struct Prepared
{
  TriangleMesh mesh;
  DualGraph graph;
  FaceGeometry geometry;
  Eigen::VectorXd weights;
};

/// Geodesic-angular weights (the KT03 / LZ04 surface metric) of a mesh.
inline Prepared Prepare(TriangleMesh mesh)
{
  Prepared p;
  p.mesh = std::move(mesh);
  p.graph = BuildDualGraph(p.mesh);
  p.geometry = ComputeFaceGeometry(p.mesh);
  p.weights = BlendEdgeWeights(SurfaceEdgeWeights(p.mesh, p.geometry, p.graph),
    MetricWeights::Preset("geodesic-angular"));
  return p;
}

/// Two disjoint icospheres: radius 1 at the origin (faces first), radius 0.7 at x = 4.
inline TriangleMesh TwoSpheres()
{
  const TriangleMesh a = MakeIcosphere(2), b = MakeIcosphere(2, 0.7);
  TriangleMesh m;
  m.vertices.resize(a.NumberOfVertices() + b.NumberOfVertices(), 3);
  m.vertices << a.vertices, (b.vertices.rowwise() + Eigen::RowVector3d(4, 0, 0));
  m.faces.resize(a.NumberOfFaces() + b.NumberOfFaces(), 3);
  m.faces << a.faces, (b.faces.array() + a.NumberOfVertices()).matrix();
  return m;
}

/// Checks that the dumbbell is cut in its neck: all faces of one sphere (|z| beyond the creases
/// by `margin`) in one part, all of the other sphere in another.
inline void ExpectSplitAtNeck(const Prepared& p, const std::vector<int>& labels, double margin)
{
  std::set<int> low, high;
  for (int f = 0; f < p.mesh.NumberOfFaces(); ++f)
  {
    const double z = p.geometry.centroids(f, 2);
    if (z < -0.5 - margin)
      low.insert(labels[f]);
    if (z > 0.5 + margin)
      high.insert(labels[f]);
  }
  ASSERT_EQ(low.size(), 1u);
  ASSERT_EQ(high.size(), 1u);
  EXPECT_NE(*low.begin(), *high.begin());
}

/// The benchmark folder when PARTAWARE_PSB_DIR is set and holds off/1.off, else "".
inline std::string PsbDirWithModelOne()
{
  const char* dir = std::getenv("PARTAWARE_PSB_DIR");
  if (!dir || !std::filesystem::exists(std::filesystem::path(dir) / "off" / "1.off"))
  {
    return std::string();
  }
  return dir;
}

/// PSB model 1: its triangulated mesh, k from nseg-by-model.txt and every human segmentation.
struct PsbModelOne
{
  Triangulation tri;
  int k = 0;
  std::vector<std::vector<int>> humans;
};

/// Reads PSB model 1 from `dir` (use with ASSERT_NO_FATAL_FAILURE).
inline void LoadPsbModelOne(const std::string& dir, PsbModelOne& model)
{
  const std::filesystem::path psb(dir);
  model.tri = TriangulatePolygons(ReadOffFile((psb / "off" / "1.off").string()));
  std::ifstream nseg(psb / "nseg-by-model.txt");
  model.k = 0;
  nseg >> model.k;
  ASSERT_GE(model.k, 1);
  model.humans.clear();
  for (int i = 0;; ++i)
  {
    const auto path = psb / "seg" / "1" / ("1_" + std::to_string(i) + ".seg");
    if (!std::filesystem::exists(path))
      break;
    model.humans.push_back(ReadSegFile(path.string(), model.tri.mesh.NumberOfFaces()));
  }
  ASSERT_FALSE(model.humans.empty());
}

} // namespace test
} // namespace partaware
