// PartHierarchy (SegmentSpectralEmbedding, through SpectralSegmentation): exactly k connected
// parts whenever the mesh can hold them, extra cuts across smooth bodies rather than along
// them, the dumbbell's creases kept, the impossible cases explained; a PSB mesh with k in the
// hundreds.
#include "DualGraph.h"
#include "Landmarks.h"
#include "Mesh.h"
#include "OffIO.h"
#include "PartAwareMetric.h"
#include "PartHierarchy.h"
#include "SegmentationInternal.h"
#include "SegmentationEvaluation.h"
#include "SpectralEmbedding.h"
#include "SpectralSegmentation.h"
#include "TestMeshes.h"
#include "TestSegmentationHelpers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <set>

using namespace partaware;

namespace
{

using partaware::test::MakeDumbbell;
using partaware::test::Prepare;
using partaware::test::Prepared;

/// Number of edge-connected parts of a labelling (the benchmark's count).
int ConnectedParts(const DualGraph& graph, const std::vector<int>& labels)
{
  const std::vector<int> split = SplitIntoConnectedSegments(graph, labels);
  return static_cast<int>(std::set<int>(split.begin(), split.end()).size());
}

int DistinctLabels(const std::vector<int>& labels)
{
  return static_cast<int>(std::set<int>(labels.begin(), labels.end()).size());
}

/// A capsule: a cylinder of radius 0.5 and length `length` closed by two hemispheres; a smooth
/// body without a crease, elongated along z.
TriangleMesh MakeCapsule(double length, double spacing = 0.1)
{
  return MakeDumbbell(32, spacing, 0.5, 0.5, length);
}

/// SpectralSegmentation of a prepared mesh into k parts (0 = automatic).
SpectralSegmentationResult Segment(const Prepared& p, int k, int landmarks = 200)
{
  SpectralSegmentationParameters params;
  params.numberOfParts = k;
  params.numberOfLandmarks = landmarks;
  return SpectralSegmentation(p.graph, p.geometry, p.weights, params);
}

} // namespace

TEST(PartHierarchy, ExactlyKConnectedPartsOnTheDumbbell)
{
  const Prepared p = Prepare(MakeDumbbell(24, 0.12));
  for (int k : { 1, 2, 3, 4, 5, 7, 10, 16 })
  {
    const SpectralSegmentationResult r = Segment(p, k, 120);
    EXPECT_EQ(r.numberOfParts, k);
    EXPECT_EQ(DistinctLabels(r.labels), k);
    EXPECT_EQ(ConnectedParts(p.graph, r.labels), k) << "k = " << k;
    EXPECT_TRUE(r.partsShortfall.empty()) << r.partsShortfall;
  }
}

TEST(PartHierarchy, DumbbellKeepsItsNeckCutsWithMoreParts)
{
  // k = 3 and 4 on a dumbbell: the two sphere bodies stay apart (the neck creases are cut
  // first) whatever else is cut.
  const Prepared p = Prepare(MakeDumbbell(32, 0.1));
  for (int k : { 3, 4 })
  {
    const SpectralSegmentationResult r = Segment(p, k);
    ASSERT_EQ(r.numberOfParts, k);
    std::set<int> low, high;
    for (int f = 0; f < p.mesh.NumberOfFaces(); ++f)
    {
      const double z = p.geometry.centroids(f, 2);
      if (z < -0.6)
        low.insert(r.labels[f]);
      if (z > 0.6)
        high.insert(r.labels[f]);
    }
    for (int l : low)
      EXPECT_EQ(high.count(l), 0u) << "k = " << k << ": a part spans both spheres";
  }
}

TEST(PartHierarchy, SmoothCapsuleIsCutAcrossNotAlong)
{
  // No crease at all: the cuts of an elongated smooth body go across it (rings), never along
  // it (strips): every part reaches all the way round the axis.
  const Prepared p = Prepare(MakeCapsule(4.0));
  for (int k : { 2, 3, 4 })
  {
    const SpectralSegmentationResult r = Segment(p, k);
    ASSERT_EQ(r.numberOfParts, k);
    std::map<int, std::set<int>> sectors; // azimuth octants each part touches
    for (int f = 0; f < p.mesh.NumberOfFaces(); ++f)
    {
      const double a = std::atan2(p.geometry.centroids(f, 1), p.geometry.centroids(f, 0));
      sectors[r.labels[f]].insert(std::min(7, static_cast<int>((a + M_PI) / (2 * M_PI) * 8)));
    }
    for (const auto& [label, octants] : sectors)
      EXPECT_EQ(octants.size(), 8u) << "k = " << k << ": part " << label << " is a strip";
  }
}

TEST(PartHierarchy, KInTheHundredsOnASmallMesh)
{
  // 2304 faces: k up to 256 gives exactly k parts (more parts than landmarks and than
  // eigenvectors: the extra parts come from splits).
  const Prepared p = Prepare(MakeDumbbell(24, 0.12));
  for (int k : { 150, 201, 256 })
  {
    const SpectralSegmentationResult r = Segment(p, k, 120);
    EXPECT_EQ(r.numberOfParts, k);
    EXPECT_EQ(ConnectedParts(p.graph, r.labels), k);
  }
  // Every face its own part.
  EXPECT_EQ(Segment(p, p.mesh.NumberOfFaces(), 120).numberOfParts, p.mesh.NumberOfFaces());
}

TEST(PartHierarchy, ZeroAreaFacesStillCountAsParts)
{
  // An icosahedron with a collapsed face on one of its edges: 21 faces, one of zero area; any k
  // up to 21 gives k parts (a split always leaves two non-empty sides, also of zero area).
  TriangleMesh m = test::MakeIcosphere(0);
  m.faces.conservativeResize(m.faces.rows() + 1, 3);
  m.faces.row(m.faces.rows() - 1) << m.faces(0, 0), m.faces(0, 1), m.faces(0, 1);
  const Prepared p = Prepare(m);
  for (int k : { 2, 10, 20, 21 })
  {
    const SpectralSegmentationResult r = Segment(p, k, 10);
    EXPECT_EQ(r.numberOfParts, k);
    EXPECT_EQ(DistinctLabels(r.labels), k) << "k = " << k;
    EXPECT_EQ(ConnectedParts(p.graph, r.labels), k) << "k = " << k;
  }
}

TEST(PartHierarchy, ImpossibleCountsAreExplained)
{
  // Two separate spheres cannot form one connected part: two parts and the reason.
  const Prepared p = Prepare(test::TwoSpheres());
  SpectralSegmentationParameters params;
  params.numberOfParts = 1;
  params.numberOfLandmarks = 100;
  const SpectralSegmentationResult r = SpectralSegmentation(p.graph, p.geometry, p.weights, params);
  EXPECT_EQ(r.numberOfParts, 2);
  EXPECT_NE(r.partsShortfall.find("2 connected components"), std::string::npos) << r.partsShortfall;
  // Three parts are possible: no shortfall.
  params.numberOfParts = 3;
  const SpectralSegmentationResult three =
    SpectralSegmentation(p.graph, p.geometry, p.weights, params);
  EXPECT_EQ(three.numberOfParts, 3);
  EXPECT_TRUE(three.partsShortfall.empty());
}

TEST(PartHierarchy, AutomaticKOnSimpleShapes)
{
  // k from the boundary scores: two separate spheres are two parts; a smooth capsule has no
  // part wall, so it gets the smallest automatic k, 2; the dumbbell its two spheres (and
  // possibly the neck between the creases).
  {
    EXPECT_EQ(Segment(Prepare(test::TwoSpheres()), 0, 100).numberOfParts, 2);
  }
  {
    EXPECT_EQ(Segment(Prepare(MakeCapsule(4.0)), 0).numberOfParts, 2);
  }
  {
    const Prepared p = Prepare(MakeDumbbell(32, 0.1));
    const SpectralSegmentationResult r = Segment(p, 0);
    EXPECT_GE(r.numberOfParts, 2);
    EXPECT_LE(r.numberOfParts, 3);
    test::ExpectSplitAtNeck(p, r.labels, 0.0);
  }
}

TEST(PartHierarchy, AutomaticKStopsAtTheFirstCountWhoseWorstBoundaryPassesTheThreshold)
{
  // The recorded merge scores (count, worst boundary score) run from the over-segmentation down
  // to 2 parts, one merge at a time, and the count of the scores is the first count within
  // maxParts whose worst boundary scores at most the threshold (2 when none does); recording
  // changes nothing. No part wall is strong enough here, so that count is the k.
  const Prepared p = Prepare(MakeDumbbell(32, 0.1));
  SpectralSegmentationTuning tuning;
  tuning.autoWallStrength = std::numeric_limits<double>::infinity();
  const int maxParts = 6;
  const SpectralEmbedding embedding =
    ComputeSpectralEmbedding(ComputeLandmarkDistances(p.graph, p.weights, 120), tuning.sigmaScale,
      PartHierarchyEmbeddingDimension(0, maxParts, tuning));
  // thresholds at and just below every recorded score within maxParts, where the choice flips
  tuning.recordMergeScores = true;
  std::vector<double> thresholds = { 0.0, 1e3 };
  for (const auto& [count, worst] :
    SegmentSpectralEmbedding(p.graph, p.geometry, p.weights, embedding, 0, maxParts, tuning)
      .mergeScores)
  {
    if (count > 2 && count <= maxParts)
    {
      thresholds.push_back(worst);
      thresholds.push_back(std::nextafter(worst, 0.0));
    }
  }
  ASSERT_GE(thresholds.size(), 6u);
  std::set<int> chosen;
  for (const double threshold : thresholds)
  {
    tuning.autoThreshold = threshold;
    tuning.recordMergeScores = false;
    const PartHierarchyResult plain =
      SegmentSpectralEmbedding(p.graph, p.geometry, p.weights, embedding, 0, maxParts, tuning);
    EXPECT_TRUE(plain.mergeScores.empty());
    tuning.recordMergeScores = true;
    const PartHierarchyResult r =
      SegmentSpectralEmbedding(p.graph, p.geometry, p.weights, embedding, 0, maxParts, tuning);
    EXPECT_EQ(r.labels, plain.labels);
    ASSERT_GE(r.mergeScores.size(), 2u) << threshold;
    for (size_t i = 1; i < r.mergeScores.size(); ++i)
      EXPECT_EQ(r.mergeScores[i].first, r.mergeScores[i - 1].first - 1);
    EXPECT_EQ(r.mergeScores.back().first, 2);
    int expected = 2;
    for (const auto& [count, worst] : r.mergeScores)
    {
      if (count > 2 && count <= maxParts && worst <= threshold)
      {
        expected = count;
        break;
      }
    }
    EXPECT_EQ(r.targetParts, expected) << "threshold " << threshold;
    EXPECT_EQ(r.numberOfParts, expected);
    chosen.insert(r.targetParts);
  }
  EXPECT_GE(chosen.size(), 3u); // the thresholds reach several k
}

TEST(PartHierarchy, AutomaticKIsTheLargerOfTheScoreCountAndTheWallCount)
{
  // The wall count is the last c before the first segmentation into c = 3, 4, ... parts whose
  // weakest wall is below the threshold; the k is the larger of it and the count of the
  // scores; and the parts are those of the segmentation into k parts. Thresholds at and just
  // above every recorded wall strength, where the wall count flips.
  const Prepared p = Prepare(MakeDumbbell(32, 0.1));
  Eigen::VectorXd diameters(p.graph.numberOfFaces);
  for (int f = 0; f < p.graph.numberOfFaces; ++f)
    diameters(f) = std::abs(p.geometry.centroids(f, 2)) < 0.5 ? 0.6 : 2.0; // neck, spheres
  SpectralSegmentationTuning tuning;
  const int maxParts = 6;
  const SpectralEmbedding embedding =
    ComputeSpectralEmbedding(ComputeLandmarkDistances(p.graph, p.weights, 120), tuning.sigmaScale,
      PartHierarchyEmbeddingDimension(0, maxParts, tuning));
  const auto run = [&](int k) {
    return SegmentSpectralEmbedding(
      p.graph, p.geometry, p.weights, embedding, k, maxParts, tuning, 0, diameters);
  };
  tuning.autoWallStrength = -std::numeric_limits<double>::infinity();
  tuning.recordMergeScores = true; // every count is tried
  const std::vector<std::pair<int, double>> walls = run(0).wallStrengths;
  ASSERT_EQ(walls.size(), static_cast<size_t>(maxParts - 2)); // every count passes
  std::vector<double> thresholds = { -std::numeric_limits<double>::infinity(),
    std::numeric_limits<double>::infinity() };
  for (size_t i = 0; i < walls.size(); ++i)
  {
    EXPECT_EQ(walls[i].first, static_cast<int>(i) + 3);
    EXPECT_DOUBLE_EQ(walls[i].second,
      WeakestPartWall(p.graph, p.geometry, diameters, run(walls[i].first).labels));
    thresholds.push_back(walls[i].second);
    thresholds.push_back(std::nextafter(walls[i].second, 1e300));
  }
  std::set<int> chosen;
  for (const double scoreThreshold : { 0.0, 1e3 })
  {
    tuning.autoThreshold = scoreThreshold; // 0: the scores merge down to 2; 1e3: none merges
    tuning.autoWallStrength = std::numeric_limits<double>::infinity();
    tuning.recordMergeScores = false;
    const int counted = run(0).targetParts;
    for (const double wall : thresholds)
    {
      tuning.autoWallStrength = wall;
      int walled = 2;
      for (const auto& [c, strength] : walls)
      {
        if (strength < wall)
          break;
        walled = c;
      }
      // without recording, the counts are tried from the scores' count + 1 first: the same k
      tuning.recordMergeScores = false;
      const PartHierarchyResult r = run(0);
      EXPECT_EQ(r.targetParts, std::max(counted, walled)) << scoreThreshold << " " << wall;
      EXPECT_EQ(r.numberOfParts, r.targetParts);
      EXPECT_EQ(r.labels, run(r.targetParts).labels) << scoreThreshold << " " << wall;
      EXPECT_LE(r.wallStrengths.size(), walls.size());
      for (const auto& tried : r.wallStrengths)
        EXPECT_EQ(tried, walls.at(tried.first - 3));
      tuning.recordMergeScores = true;
      EXPECT_EQ(run(0).labels, r.labels) << scoreThreshold << " " << wall;
      chosen.insert(r.targetParts);
    }
  }
  EXPECT_EQ(*chosen.begin(), 2);
  EXPECT_EQ(*chosen.rbegin(), maxParts);
  EXPECT_GE(chosen.size(), 3u);
}

TEST(PartHierarchy, LargerPartCountIsTheDefinitionWithFewerCalls)
{
  // Every pattern of counts that hold, for last up to 9 and every scores' count: the result is
  // max(scores, the last c before the first c >= 3 that fails), each count is asked at most
  // once, and when the wall count is at most the scores' count (or the scores' count is at the
  // bound) the counts up to the first failure are not all asked.
  for (int last = 2; last <= 9; ++last)
    for (int pattern = 0; pattern < (1 << std::max(0, last - 2)); ++pattern)
      for (int scores = 2; scores <= last; ++scores)
      {
        const auto passes = [&](int c) { return (pattern >> (c - 3) & 1) != 0; };
        int walled = 2;
        for (int c = 3; c <= last && passes(c); ++c)
          walled = c;
        std::map<int, int> asked;
        const int k = LargerPartCount(scores, last, [&](int c) {
          EXPECT_GE(c, 3);
          EXPECT_LE(c, last);
          ++asked[c];
          return passes(c);
        });
        SCOPED_TRACE("last " + std::to_string(last) + " pattern " + std::to_string(pattern) +
          " scores " + std::to_string(scores));
        EXPECT_EQ(k, std::max(scores, walled));
        for (const auto& [c, n] : asked)
          EXPECT_EQ(n, 1) << c;
        if (scores == last || !passes(scores + 1))
          EXPECT_LE(asked.size(), 1u);
      }
}

TEST(PartHierarchy, WeakestPartWallIsTheThicknessChangePlusTheBend)
{
  // A flat grid cut at x = 0.5 with diameters 1 and e^1.5 on the two sides: 1.5, whatever the
  // diameters' scale, with faces of no diameter left out; without diameters 0.
  {
    const Prepared p = Prepare(test::MakeGrid(8));
    std::vector<int> labels(p.graph.numberOfFaces);
    Eigen::VectorXd d(p.graph.numberOfFaces);
    for (int f = 0; f < p.graph.numberOfFaces; ++f)
    {
      labels[f] = p.geometry.centroids(f, 0) < 0.5 ? 0 : 1;
      d(f) = labels[f] == 0 ? 1.0 : std::exp(1.5);
    }
    EXPECT_NEAR(WeakestPartWall(p.graph, p.geometry, d, labels), 1.5, 1e-12);
    EXPECT_NEAR(WeakestPartWall(p.graph, p.geometry, 1e3 * d, labels), 1.5, 1e-12);
    EXPECT_NEAR(WeakestPartWall(p.graph, p.geometry, Eigen::VectorXd(), labels), 0.0, 1e-12);
    d(0) = 0.0;
    d(1) = std::numeric_limits<double>::quiet_NaN();
    EXPECT_NEAR(WeakestPartWall(p.graph, p.geometry, d, labels), 1.5, 1e-12);
    std::vector<int> one(p.graph.numberOfFaces, 0);
    EXPECT_EQ(WeakestPartWall(p.graph, p.geometry, d, one), std::numeric_limits<double>::infinity());
  }
  // The L fold (a concave right angle seen from the normals): π/2 without diameters; turned
  // inside out (a convex edge) −π/2; a third part cut across flat strip A makes the weakest 0.
  {
    TriangleMesh m = test::MakeLFold(6);
    const Prepared p = Prepare(m);
    std::vector<int> labels(p.graph.numberOfFaces), three(p.graph.numberOfFaces);
    for (int f = 0; f < p.graph.numberOfFaces; ++f)
    {
      labels[f] = p.geometry.centroids(f, 2) < 1e-9 ? 0 : 1;
      three[f] = labels[f] == 0 && p.geometry.centroids(f, 0) > 0.5 ? 2 : labels[f];
    }
    EXPECT_NEAR(WeakestPartWall(p.graph, p.geometry, Eigen::VectorXd(), labels), M_PI / 2, 1e-9);
    EXPECT_NEAR(WeakestPartWall(p.graph, p.geometry, Eigen::VectorXd(), three), 0.0, 1e-9);
    m.faces.col(1).swap(m.faces.col(2));
    const Prepared flipped = Prepare(m);
    EXPECT_NEAR(
      WeakestPartWall(flipped.graph, flipped.geometry, Eigen::VectorXd(), labels), -M_PI / 2, 1e-9);
  }
  {
    const Prepared p = Prepare(test::MakeGrid(4));
    const std::vector<int> labels(p.graph.numberOfFaces, 0);
    EXPECT_THROW(WeakestPartWall(p.graph, p.geometry, Eigen::VectorXd::Ones(3), labels),
      std::invalid_argument);
    EXPECT_THROW(WeakestPartWall(p.graph, p.geometry, Eigen::VectorXd(), std::vector<int>(3, 0)),
      std::invalid_argument);
  }
}

TEST(PartHierarchy, DeterministicAndIndependentOfThreadCount)
{
  const Prepared p = Prepare(MakeDumbbell(24, 0.12));
  SpectralSegmentationParameters params;
  params.numberOfParts = 6;
  params.numberOfLandmarks = 120;
  params.numberOfThreads = 1;
  const SpectralSegmentationResult one = SpectralSegmentation(p.graph, p.geometry, p.weights, params);
  params.numberOfThreads = 2;
  const SpectralSegmentationResult two = SpectralSegmentation(p.graph, p.geometry, p.weights, params);
  EXPECT_EQ(one.labels, two.labels);
}

TEST(PartHierarchy, RejectsMismatchedInput)
{
  const Prepared p = Prepare(MakeDumbbell(16, 0.2));
  SpectralEmbedding e;
  e.vectors = Eigen::MatrixXd::Zero(3, 2);
  e.eigenvalues = Eigen::VectorXd::Ones(2);
  const SpectralSegmentationTuning tuning;
  EXPECT_THROW(SegmentSpectralEmbedding(p.graph, p.geometry, p.weights, e, 2, 10, tuning),
    std::invalid_argument);
}

TEST(PartHierarchy, SnapMovesACutOntoTheNearbyCrease)
{
  // The dumbbell's neck spans |z| <= 0.5 and meets the spheres in concave creases. A cut across
  // the neck at z = 0.35 moves onto the crease at z = 0.5, the nearest: the whole neck joins
  // the lower part and the upper sphere keeps nothing of it.
  const Prepared p = Prepare(MakeDumbbell(32, 0.05));
  const int nf = p.mesh.NumberOfFaces();
  std::vector<int> labels(nf);
  for (int f = 0; f < nf; ++f)
    labels[f] = p.geometry.centroids(f, 2) < 0.35 ? 0 : 1;
  const SpectralSegmentationTuning tuning;
  const int changed = SnapBoundaries(p.graph, p.geometry, 2, tuning.snapBand, tuning, labels);
  EXPECT_GT(changed, 0);
  int wrong = 0;
  for (int f = 0; f < nf; ++f)
  {
    const double z = p.geometry.centroids(f, 2);
    if (z < 0.48)
      wrong += labels[f] != 0;
    else if (z > 0.52)
      wrong += labels[f] != 1;
  }
  EXPECT_EQ(wrong, 0) << "faces on the wrong side of the crease at z = 0.5";

  // Band 0 changes nothing.
  std::vector<int> same(nf);
  for (int f = 0; f < nf; ++f)
    same[f] = p.geometry.centroids(f, 2) < 0.35 ? 0 : 1;
  const std::vector<int> before = same;
  EXPECT_EQ(SnapBoundaries(p.graph, p.geometry, 2, 0.0, tuning, same), 0);
  EXPECT_EQ(same, before);
}

TEST(PartHierarchy, SnapKeepsAPartThatWouldVanishIntoTheBand)
{
  // A thin ring around the neck (|z| < 0.06) between the two halves lies wholly inside a band
  // of 0.5 × √(its area): the minimum cut would give it to its neighbours, which leaves two
  // parts, so the snap keeps the labels as they are.
  const Prepared p = Prepare(MakeDumbbell(32, 0.05));
  const int nf = p.mesh.NumberOfFaces();
  std::vector<int> labels(nf);
  for (int f = 0; f < nf; ++f)
  {
    const double z = p.geometry.centroids(f, 2);
    labels[f] = z < -0.06 ? 0 : (z < 0.06 ? 1 : 2);
  }
  const std::vector<int> before = labels;
  const SpectralSegmentationTuning tuning;
  EXPECT_EQ(SnapBoundaries(p.graph, p.geometry, 3, 0.5, tuning, labels), 0);
  EXPECT_EQ(labels, before);

  std::vector<int> bad = before;
  bad[0] = 3;
  EXPECT_THROW(SnapBoundaries(p.graph, p.geometry, 3, tuning.snapBand, tuning, bad),
    std::invalid_argument);
}

// PSB model 1 (skipped without the data): k = 150, 201 and 256 give exactly k parts.
TEST(PartHierarchy, PsbModelOneWithHundredsOfParts)
{
  if (test::PsbDirWithModelOne().empty())
  {
    GTEST_SKIP() << "PARTAWARE_PSB_DIR not set or without off/1.off";
  }
  test::PsbModelOne model;
  ASSERT_NO_FATAL_FAILURE(test::LoadPsbModelOne(model));
  const Prepared p = Prepare(model.tri.mesh);
  for (int k : { 150, 201, 256 })
  {
    const SpectralSegmentationResult r = Segment(p, k);
    EXPECT_EQ(r.numberOfParts, k);
    EXPECT_EQ(ConnectedParts(p.graph, r.labels), k);
    EXPECT_TRUE(r.partsShortfall.empty()) << r.partsShortfall;
  }
}
