// Helpers shared by the segmentation tests (TestSpectralSegmentation, TestFuzzySegmentation):
// a mesh with its dual graph, geometry and geodesic-angular weights, two disjoint spheres, the
// dumbbell's split check, PSB model 1 with its human segmentations, and the quality check
// against trivial labellings (slabs along the main axis, random labels).
#pragma once

#include "DualGraph.h"
#include "Mesh.h"
#include "OffIO.h"
#include "PartAwareMetric.h"
#include "SegIO.h"
#include "SegmentationEvaluation.h"
#include "TestMeshes.h"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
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

/// Both segmentation methods on the two disjoint spheres, automatic and k = 2: each sphere is
/// one part. `segment(prepared, parameters)` runs the method; `check(result)` adds its own
/// expectations.
template <typename Parameters, typename Segment, typename Check>
void ExpectSpheresAreTheParts(Segment segment, Check check)
{
  const Prepared p = Prepare(TwoSpheres());
  const int first = MakeIcosphere(2).NumberOfFaces();
  for (int k : { 0, 2 })
  {
    Parameters params;
    params.numberOfParts = k;
    params.numberOfLandmarks = 100;
    const auto r = segment(p, params);
    EXPECT_EQ(r.clusterCount, 2);
    ASSERT_EQ(r.numberOfParts, 2);
    check(r);
    for (int f = 0; f < p.mesh.NumberOfFaces(); ++f)
      ASSERT_EQ(r.labels[f], r.labels[0] == 0 ? (f < first ? 0 : 1) : (f < first ? 1 : 0));
  }
}

/// A method three times on a dumbbell, k = 3, 120 landmarks: on 1 thread, on 2, and on 2 again.
/// The labels must be the same; the method's own bitwise checks compare the returned results.
template <typename Parameters, typename Segment>
auto ThreeRuns(Segment segment)
{
  const Prepared p = Prepare(MakeDumbbell(24, 0.12));
  Parameters params;
  params.numberOfParts = 3;
  params.numberOfLandmarks = 120;
  params.numberOfThreads = 1;
  const auto one = segment(p, params);
  params.numberOfThreads = 2;
  const auto two = segment(p, params);
  const auto again = segment(p, params);
  EXPECT_EQ(one.labels, two.labels);
  EXPECT_EQ(two.labels, again.labels);
  return std::make_pair(one, two);
}

/// Reads PSB model 1 from PsbDirWithModelOne() (use with ASSERT_NO_FATAL_FAILURE, after
/// skipping the test when that is empty).
inline void LoadPsbModelOne(PsbModelOne& model)
{
  const std::filesystem::path psb(PsbDirWithModelOne());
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

/// `k` slabs of equal width along the main axis of the mesh (the principal axis of the
/// area-weighted face centroids): a labelling that knows nothing of parts.
inline std::vector<int> SlabLabels(const TriangleMesh& mesh, int k)
{
  const FaceGeometry g = ComputeFaceGeometry(mesh);
  const Eigen::RowVector3d mean =
    (g.areas.asDiagonal() * g.centroids).colwise().sum() / g.areas.sum();
  const Eigen::MatrixXd centred = g.centroids.rowwise() - mean;
  const Eigen::Matrix3d covariance = centred.transpose() * g.areas.asDiagonal() * centred;
  const Eigen::Vector3d axis = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(covariance)
                                 .eigenvectors()
                                 .col(2); // the largest eigenvalue comes last
  const Eigen::VectorXd t = centred * axis;
  const double lo = t.minCoeff(), width = (t.maxCoeff() - lo) / k;
  std::vector<int> labels(mesh.NumberOfFaces());
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
    labels[f] = std::min(k - 1, static_cast<int>((t(f) - lo) / width));
  return labels;
}

/// Uniformly random labels in [0, k), from a fixed seed.
inline std::vector<int> RandomLabels(int faces, int k, unsigned seed = 1)
{
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> label(0, k - 1);
  std::vector<int> labels(faces);
  for (int& l : labels)
    l = label(rng);
  return labels;
}

/// How much better than slabs or random labels a method must be on PSB model 1.
constexpr double kBeatTrivialBy = 0.01;

/// The quality check of a method on PSB model 1: its Rand Index error against the humans is at
/// most `bound`, and below that of k slabs along the main axis and of k random labels by at
/// least `margin` each. Prints the three errors (re-measure a bound from this line).
inline void ExpectBeatsTrivialLabellings(
  const PsbModelOne& model, const std::vector<int>& labels, double bound, double margin)
{
  const TriangleMesh& mesh = model.tri.mesh;
  const auto error = [&](const std::vector<int>& l) {
    return EvaluateAgainstReferences(mesh, l, model.humans).randIndexError;
  };
  const double method = error(labels);
  const double slabs = error(SlabLabels(mesh, model.k));
  const double random = error(RandomLabels(mesh.NumberOfFaces(), model.k));
  std::printf("  Rand Index error: method %.4f, %d slabs %.4f, %d random labels %.4f\n", method,
    model.k, slabs, model.k, random);
  EXPECT_LE(method, bound) << "worse than the measured quality allows";
  EXPECT_LE(method, slabs - margin) << "does not beat slabs along the main axis";
  EXPECT_LE(method, random - margin) << "does not beat random labels";
}

/// The benchmark check of a method on PSB model 1 (skip the test first when PsbDirWithModelOne()
/// is empty): loads the model, runs `segment(prepared, parameters)` with k from
/// nseg-by-model.txt, prints the sizes, the timing and the error, expects k parts and checks
/// ExpectBeatsTrivialLabellings with `bound`. `report(result)` prints the method's own lines.
template <typename Parameters, typename Segment, typename Report>
void ExpectPsbModelOneQuality(const char* method, Segment segment, double bound, Report report)
{
  PsbModelOne model;
  ASSERT_NO_FATAL_FAILURE(LoadPsbModelOne(model));
  const TriangleMesh& mesh = model.tri.mesh;
  const auto t0 = std::chrono::steady_clock::now();
  const Prepared p = Prepare(mesh);
  const auto t1 = std::chrono::steady_clock::now();
  Parameters params;
  params.numberOfParts = model.k;
  const auto r = segment(p, params);
  const auto t2 = std::chrono::steady_clock::now();
  const SegmentationScores scores = EvaluateAgainstReferences(mesh, r.labels, model.humans);
  const auto ms = [](auto a, auto b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
  };
  std::printf("PSB 1: %d faces, k = %d, parts = %d, fuzzy = %d, refined = %d\n",
    mesh.NumberOfFaces(), model.k, r.numberOfParts, r.fuzzyFaces, r.refinedFaces);
  std::printf("  weights %.0f ms, %s %.0f ms, Rand Index error %.4f (vs %zu humans)\n",
    ms(t0, t1), method, ms(t1, t2), scores.randIndexError, model.humans.size());
  report(r);
  EXPECT_EQ(r.numberOfParts, model.k);
  ExpectBeatsTrivialLabellings(model, r.labels, bound, kBeatTrivialBy);
}

} // namespace test
} // namespace partaware
