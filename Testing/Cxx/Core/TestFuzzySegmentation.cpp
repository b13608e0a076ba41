// Fuzzy clustering with minimum-cut boundaries (Katz & Tal 2003): the dumbbell split at its
// neck with a fuzzy region around it, memberships, automatic k, disjoint components,
// determinism; a PSB check.
#include "DualGraph.h"
#include "FuzzySegmentation.h"
#include "Mesh.h"
#include "OffIO.h"
#include "PartAwareMetric.h"
#include "SegIO.h"
#include "SegmentationEvaluation.h"
#include "ShortestPaths.h"
#include "TestMeshes.h"
#include "TestSegmentationHelpers.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>

using namespace partaware;

namespace
{

using partaware::test::ExpectSplitAtNeck;
using partaware::test::MakeDumbbell;
using partaware::test::Prepare;
using partaware::test::Prepared;
using partaware::test::TwoSpheres;

} // namespace

TEST(FuzzySegmentation, DumbbellSplitsAtTheNeckWithAFuzzyRegionAroundIt)
{
  const Prepared p = Prepare(MakeDumbbell(32, 0.1));
  const int nf = p.mesh.NumberOfFaces();
  FuzzySegmentationParameters params;
  params.numberOfParts = 2;
  // The representatives are landmark faces, so where the memberships are equal (the band's
  // middle) moves with the landmark sample: with 200 landmarks the two sit within 0.06 of the
  // bells' poles and the band's middle is the neck's (150: 0.15 apart, and 2 of the 64 faces of
  // the neck's middle fall outside the band).
  params.numberOfLandmarks = 200;
  const FuzzySegmentationResult r = FuzzySegmentation(p.graph, p.geometry, p.weights, params);
  ASSERT_EQ(r.clusterCount, 2);
  EXPECT_EQ(r.numberOfParts, 2);
  ExpectSplitAtNeck(p, r.labels, 0.0);
  // one representative in each bell
  ASSERT_EQ(r.representatives.size(), 2u);
  EXPECT_LT(p.geometry.centroids(r.representatives[0], 2) * p.geometry.centroids(r.representatives[1], 2), 0.0);
  // memberships: #F x k, rows sum to 1, largest on the representative's own bell
  ASSERT_EQ(r.memberships.rows(), nf);
  ASSERT_EQ(r.memberships.cols(), 2);
  for (int f = 0; f < nf; ++f)
    ASSERT_NEAR(r.memberships.row(f).sum(), 1.0, 1e-12);
  const int lowRep = p.geometry.centroids(r.representatives[0], 2) < 0 ? 0 : 1;
  for (int f = 0; f < nf; ++f)
  {
    const double z = p.geometry.centroids(f, 2);
    if (z < -1.0)
      EXPECT_GT(r.memberships(f, lowRep), 0.5 + params.epsilon);
    if (z > 1.0)
      EXPECT_LT(r.memberships(f, lowRep), 0.5 - params.epsilon);
  }
  // the fuzzy region is a band that contains the neck's middle and is not the whole mesh
  ASSERT_EQ(static_cast<int>(r.fuzzyMask.size()), nf);
  int count = 0;
  double area = 0.0;
  for (int f = 0; f < nf; ++f)
  {
    if (r.fuzzyMask[f])
    {
      ++count;
      area += p.geometry.areas(f);
      EXPECT_LT(std::abs(p.geometry.centroids(f, 2)), 1.5);
    }
    if (std::abs(p.geometry.centroids(f, 2)) < 0.05)
      EXPECT_TRUE(r.fuzzyMask[f]) << "face " << f;
  }
  EXPECT_EQ(count, r.fuzzyFaces);
  EXPECT_NEAR(area / p.geometry.areas.sum(), r.fuzzyAreaFraction, 1e-12);
  EXPECT_GT(r.fuzzyAreaFraction, 0.0);
  EXPECT_LT(r.fuzzyAreaFraction, 0.5);
  // every face outside the fuzzy region keeps its most probable cluster
  for (int f = 0; f < nf; ++f)
  {
    if (!r.fuzzyMask[f])
    {
      int best;
      r.memberships.row(f).maxCoeff(&best);
      EXPECT_EQ(r.partCluster[r.labels[f]], best);
    }
  }
}

TEST(FuzzySegmentation, TheCutFollowsACrease)
{
  // With a narrow fuzzy band the cut could only land at the neck's middle; a wide band that
  // reaches a crease lets the minimum cut move there (a concave ring of cheap edges).
  const Prepared p = Prepare(MakeDumbbell(32, 0.1));
  FuzzySegmentationParameters params;
  params.numberOfParts = 2;
  params.epsilon = 0.3;
  const FuzzySegmentationResult r = FuzzySegmentation(p.graph, p.geometry, p.weights, params);
  ExpectSplitAtNeck(p, r.labels, 0.0);
  // boundary edges all at one crease: |z| of the shared edge = 0.5
  int boundary = 0;
  for (int e = 0; e < p.graph.NumberOfEdges(); ++e)
  {
    const auto& fe = p.graph.edges[e];
    if (r.labels[fe[0]] == r.labels[fe[1]])
      continue;
    ++boundary;
    const auto& se = p.graph.sharedEdges[e];
    EXPECT_NEAR(std::abs(p.mesh.vertices(se[0], 2)), 0.5, 1e-9);
    EXPECT_NEAR(std::abs(p.mesh.vertices(se[1], 2)), 0.5, 1e-9);
  }
  EXPECT_EQ(boundary, 32); // one ring of the 32 segments
  EXPECT_GT(r.refinedFaces, 0);
}

TEST(FuzzySegmentation, RepresentativesAtTheFarPoles)
{
  // max-min representatives: one at the far pole of each bell, the split at the neck
  const Prepared p = Prepare(MakeDumbbell(32, 0.1));
  FuzzySegmentationParameters params;
  params.numberOfParts = 2;
  const FuzzySegmentationResult kept = FuzzySegmentation(p.graph, p.geometry, p.weights, params);
  for (int rep : kept.representatives)
    EXPECT_GT(std::abs(p.geometry.centroids(rep, 2)), 2.0); // near a far pole (|z| <= 2.45)
  EXPECT_LT(p.geometry.centroids(kept.representatives[0], 2) *
      p.geometry.centroids(kept.representatives[1], 2),
    0.0); // one per bell
  ExpectSplitAtNeck(p, kept.labels, 0.0);
  for (int f = 0; f < p.mesh.NumberOfFaces(); ++f)
    ASSERT_NEAR(kept.memberships.row(f).sum(), 1.0, 1e-12);
}

TEST(FuzzySegmentation, AutomaticNumberOfPartsIsTwoOnTheDumbbell)
{
  const Prepared p = Prepare(MakeDumbbell(32, 0.1));
  const FuzzySegmentationResult r = FuzzySegmentation(p.graph, p.geometry, p.weights);
  EXPECT_EQ(r.clusterCount, 2);
  ExpectSplitAtNeck(p, r.labels, 0.0);
}

TEST(FuzzySegmentation, DisjointSpheresAreTheTwoParts)
{
  test::ExpectSpheresAreTheParts<FuzzySegmentationParameters>(
    [](const Prepared& p, const FuzzySegmentationParameters& params) {
      return FuzzySegmentation(p.graph, p.geometry, p.weights, params);
    },
    [](const FuzzySegmentationResult& r) {
      EXPECT_EQ(r.fuzzyFaces, 0); // other component: membership exactly 0
    });
}

TEST(FuzzySegmentation, DeterministicAndIndependentOfThreadCount)
{
  const auto [one, two] = test::ThreeRuns<FuzzySegmentationParameters>(
    [](const Prepared& p, const FuzzySegmentationParameters& params) {
      return FuzzySegmentation(p.graph, p.geometry, p.weights, params);
    });
  EXPECT_EQ(one.representatives, two.representatives);
  EXPECT_EQ(one.fuzzyMask, two.fuzzyMask);
  EXPECT_TRUE(one.memberships == two.memberships); // bitwise
}

TEST(FuzzySegmentation, RejectsBadInputAndHonoursAbort)
{
  const Prepared p = Prepare(MakeDumbbell(10, 0.3));
  FuzzySegmentationParameters params;
  params.epsilon = 0.7;
  EXPECT_THROW(FuzzySegmentation(p.graph, p.geometry, p.weights, params), std::invalid_argument);
  params = FuzzySegmentationParameters();
  params.maxParts = 1;
  EXPECT_THROW(FuzzySegmentation(p.graph, p.geometry, p.weights, params), std::invalid_argument);
  params = FuzzySegmentationParameters();
  params.numberOfParts = -1;
  EXPECT_THROW(FuzzySegmentation(p.graph, p.geometry, p.weights, params), std::invalid_argument);
  EXPECT_THROW(FuzzySegmentation(p.graph, p.geometry, Eigen::VectorXd::Zero(2)), std::invalid_argument);
  FaceGeometry wrong = p.geometry;
  wrong.areas.resize(3);
  EXPECT_THROW(FuzzySegmentation(p.graph, wrong, p.weights), std::invalid_argument);
  EXPECT_THROW(FuzzySegmentation(p.graph, p.geometry, p.weights, FuzzySegmentationParameters(),
                 [](double t) { return t < 0.5; }),
    Aborted);
}

// The quality bound on the benchmark's first model: geodesic-angular weights, k = 15 from
// nseg-by-model.txt, Rand Index error against the 16 humans. Measured 0.0795 (15 slabs along the
// main axis: 0.0988, 15 random labels: 0.1134); the bound allows 0.005 above that. Re-measure
// after a change of the algorithm with
//   ctest -R FuzzySegmentation.PsbModelOne -V
// (the test prints the three errors) and update the value, keeping the margin.
// Seen to fail: with each next representative the landmark nearest (not farthest from) those
// chosen, the error is 0.5298.
constexpr double kPsbOneRandIndexError = 0.0795;
constexpr double kPsbOneRandIndexMargin = 0.005;

// Benchmark check on PSB model 1 (skipped without the data); prints timing, the fuzzy region
// and the errors.
TEST(FuzzySegmentation, PsbModelOne)
{
  if (test::PsbDirWithModelOne().empty())
    GTEST_SKIP() << "PARTAWARE_PSB_DIR not set or without off/1.off";
  test::ExpectPsbModelOneQuality<FuzzySegmentationParameters>(
    "fuzzy segmentation",
    [](const Prepared& p, const FuzzySegmentationParameters& params) {
      return FuzzySegmentation(p.graph, p.geometry, p.weights, params);
    },
    kPsbOneRandIndexError + kPsbOneRandIndexMargin,
    [](const FuzzySegmentationResult& r) {
      std::printf("  fuzzy region %.1f%% of the area\n", 100.0 * r.fuzzyAreaFraction);
    });
}
