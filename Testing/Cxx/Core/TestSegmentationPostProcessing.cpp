// Island merging and minimum-cut boundary refinement: analytic cases on small meshes and a
// brute-force comparison of the cut on random graphs.
#include "DualGraph.h"
#include "SegmentationPostProcessing.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <random>
#include <set>

using namespace partaware;

namespace
{

/// Number of edge-connected components of every label (index = label).
std::vector<int> ComponentsPerLabel(const DualGraph& g, const std::vector<int>& labels, int n)
{
  std::vector<int> count(n, 0);
  std::vector<int> seen(labels.size(), 0);
  for (size_t s = 0; s < labels.size(); ++s)
  {
    if (seen[s])
      continue;
    ++count[labels[s]];
    std::vector<int> stack = { static_cast<int>(s) };
    seen[s] = 1;
    while (!stack.empty())
    {
      const int u = stack.back();
      stack.pop_back();
      for (int k = g.offsets[u]; k < g.offsets[u + 1]; ++k)
      {
        const int v = g.Opposite(g.adjacentEdges[k], u);
        if (!seen[v] && labels[v] == labels[u])
        {
          seen[v] = 1;
          stack.push_back(v);
        }
      }
    }
  }
  return count;
}

/// Cell (i, j) of a MakeGrid(n) mesh holds faces 2 (j n + i) and 2 (j n + i) + 1.
int CellOfFace(int f, int n, int* i)
{
  const int c = f / 2;
  *i = c % n;
  return c / n;
}

/// Labels of the faces of a MakeGrid(n) mesh: `label(i, j)` for both faces of cell (i, j).
template <typename Label>
std::vector<int> GridLabels(int n, Label label)
{
  std::vector<int> labels(2 * n * n);
  for (int f = 0; f < 2 * n * n; ++f)
  {
    int i;
    const int j = CellOfFace(f, n, &i);
    labels[f] = label(i, j);
  }
  return labels;
}

/// Cost of a labelling: sum of the capacities of the dual edges between different labels.
double CutCost(const DualGraph& g, const Eigen::VectorXd& cap, const std::vector<int>& labels)
{
  double cost = 0.0;
  for (int e = 0; e < g.NumberOfEdges(); ++e)
    if (labels[g.edges[e][0]] != labels[g.edges[e][1]])
      cost += cap(e);
  return cost;
}

DualGraph RandomGraph(int n, int extra, std::mt19937& rng)
{
  DualGraph g;
  g.numberOfFaces = n;
  std::uniform_int_distribution<int> pick(0, n - 1);
  std::set<std::pair<int, int>> seen;
  for (int i = 0; i + 1 < n; ++i)
    seen.insert({ i, i + 1 });
  for (int k = 0; k < extra; ++k)
  {
    const int a = pick(rng), b = pick(rng);
    if (a != b)
      seen.insert({ std::min(a, b), std::max(a, b) });
  }
  for (const auto& e : seen)
    g.edges.push_back({ e.first, e.second });
  g.sharedEdges.assign(g.edges.size(), { 0, 0 });
  BuildAdjacency(g);
  return g;
}

} // namespace

TEST(MergeSmallIslands, IslandsJoinTheSurroundingPart)
{
  const int n = 20;
  const TriangleMesh mesh = test::MakeGrid(n);
  const DualGraph g = BuildDualGraph(mesh);
  const FaceGeometry geo = ComputeFaceGeometry(mesh);
  // Left half 0, right half 1; a 2x2-cell island of 1 inside the left half, a single stray
  // face of 0 inside the right half.
  std::vector<int> labels = GridLabels(
    n, [&](int i, int j) { return (i >= 3 && i < 5 && j >= 8 && j < 10) || i >= n / 2 ? 1 : 0; });
  const int stray = 2 * (10 * n + 15);
  labels[stray] = 0;
  ASSERT_EQ(ComponentsPerLabel(g, labels, 2), (std::vector<int>{ 2, 2 }));

  const PartLabels parts = MergeSmallIslands(g, geo.areas, labels, 0.02);
  ASSERT_EQ(parts.numberOfParts, 2);
  EXPECT_EQ(parts.sourceLabel, (std::vector<int>{ 0, 1 }));
  EXPECT_EQ(ComponentsPerLabel(g, parts.labels, 2), (std::vector<int>{ 1, 1 }));
  // islands absorbed
  EXPECT_EQ(parts.labels, GridLabels(n, [&](int i, int) { return i < n / 2 ? 0 : 1; }));
}

TEST(MergeSmallIslands, LargePiecesOfOneLabelBecomeSeparateParts)
{
  const int n = 12;
  const TriangleMesh mesh = test::MakeGrid(n);
  const DualGraph g = BuildDualGraph(mesh);
  const FaceGeometry geo = ComputeFaceGeometry(mesh);
  // Three vertical bands 0 | 1 | 0 of 3, 4 and 5 cell columns: label 0 has two large pieces.
  const std::vector<int> labels =
    GridLabels(n, [](int i, int) { return (i < 3 || i >= 7) ? 0 : 1; });
  const PartLabels parts = MergeSmallIslands(g, geo.areas, labels, 0.05);
  ASSERT_EQ(parts.numberOfParts, 3);
  // numbering: (source label, larger area first) -> right band 0, left band 1, middle 2
  EXPECT_EQ(parts.sourceLabel, (std::vector<int>{ 0, 0, 1 }));
  EXPECT_EQ(parts.labels, GridLabels(n, [](int i, int) { return i >= 7 ? 0 : (i < 3 ? 1 : 2); }));
  EXPECT_EQ(ComponentsPerLabel(g, parts.labels, 3), (std::vector<int>{ 1, 1, 1 }));
}

TEST(MergeSmallIslands, SmallPartsAndUnassignedFacesAreMergedLabelsStayContiguous)
{
  const int n = 10;
  const TriangleMesh mesh = test::MakeGrid(n);
  const DualGraph g = BuildDualGraph(mesh);
  const FaceGeometry geo = ComputeFaceGeometry(mesh);
  // Labels 0 (left), 5 (right), a tiny part 3 of one cell at the border, unassigned faces.
  const std::vector<int> labels = GridLabels(n, [](int i, int j) {
    if (i == 2 && j == 7)
      return -1;
    if (i == 9 && j == 0)
      return 3;
    return i < 5 ? 0 : 5;
  });
  const PartLabels parts = MergeSmallIslands(g, geo.areas, labels, 0.05);
  ASSERT_EQ(parts.numberOfParts, 2);
  EXPECT_EQ(parts.sourceLabel, (std::vector<int>{ 0, 5 }));
  const std::vector<int> clean = GridLabels(n, [](int i, int) { return i < 5 ? 0 : 1; });
  EXPECT_EQ(parts.labels, clean);
  // Nothing to do: labels kept as they are.
  EXPECT_EQ(MergeSmallIslands(g, geo.areas, clean, 0.05).labels, clean);
}

TEST(MergeSmallIslands, DisjointComponentsStaySeparate)
{
  // Two spheres with the same label everywhere: two parts (a label must be connected), and a
  // tiny sphere is not merged away (it has no neighbour).
  TriangleMesh a = test::MakeIcosphere(2), b = test::MakeIcosphere(0, 0.1);
  TriangleMesh mesh;
  mesh.vertices.resize(a.NumberOfVertices() + b.NumberOfVertices(), 3);
  mesh.vertices << a.vertices, (b.vertices.rowwise() + Eigen::RowVector3d(5, 0, 0));
  mesh.faces.resize(a.NumberOfFaces() + b.NumberOfFaces(), 3);
  mesh.faces << a.faces, (b.faces.array() + a.NumberOfVertices()).matrix();
  const DualGraph g = BuildDualGraph(mesh);
  const FaceGeometry geo = ComputeFaceGeometry(mesh);
  const std::vector<int> labels(mesh.NumberOfFaces(), 7);
  const PartLabels parts = MergeSmallIslands(g, geo.areas, labels, 0.2);
  ASSERT_EQ(parts.numberOfParts, 2);
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
    EXPECT_EQ(parts.labels[f], f < a.NumberOfFaces() ? 0 : 1);
}

TEST(MergeSmallIslands, RandomLabelsGiveConnectedPartsDeterministically)
{
  const int n = 16;
  const TriangleMesh mesh = test::MakeGrid(n);
  const DualGraph g = BuildDualGraph(mesh);
  const FaceGeometry geo = ComputeFaceGeometry(mesh);
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> pick(0, 3);
  std::vector<int> labels(mesh.NumberOfFaces());
  for (auto& l : labels)
    l = pick(rng);
  const PartLabels parts = MergeSmallIslands(g, geo.areas, labels, 0.1);
  ASSERT_GE(parts.numberOfParts, 1);
  ASSERT_LE(parts.numberOfParts, 10); // every part covers >= 10% of the area
  const std::vector<int> comps = ComponentsPerLabel(g, parts.labels, parts.numberOfParts);
  for (int c : comps)
    EXPECT_EQ(c, 1);
  std::vector<double> area(parts.numberOfParts, 0.0);
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
    area[parts.labels[f]] += geo.areas(f);
  for (double a : area)
    EXPECT_GE(a, 0.1 * geo.areas.sum() - 1e-12);
  EXPECT_EQ(MergeSmallIslands(g, geo.areas, labels, 0.1).labels, parts.labels);
}

TEST(MergeSmallIslands, RejectsBadInput)
{
  const TriangleMesh mesh = test::MakeGrid(2);
  const DualGraph g = BuildDualGraph(mesh);
  const FaceGeometry geo = ComputeFaceGeometry(mesh);
  const std::vector<int> labels(mesh.NumberOfFaces(), 0);
  EXPECT_THROW(MergeSmallIslands(g, geo.areas, std::vector<int>(3, 0), 0.1), std::invalid_argument);
  EXPECT_THROW(MergeSmallIslands(g, geo.areas, labels, 1.0), std::invalid_argument);
  EXPECT_THROW(MergeSmallIslands(g, -geo.areas, labels, 0.1), std::invalid_argument);
}

TEST(BoundaryCutCapacities, ConcaveCreaseIsCheapFlatIsOne)
{
  const TriangleMesh mesh = test::MakeLFold(6);
  const DualGraph g = BuildDualGraph(mesh);
  const FaceGeometry geo = ComputeFaceGeometry(mesh);
  const Eigen::VectorXd cap = BoundaryCutCapacities(geo, g);
  // Only the crease edges bend: AngDist = 1 - cos 90° = 1 there (concave, η = 1), 0 elsewhere.
  int crease = 0;
  for (int e = 0; e < g.NumberOfEdges(); ++e)
    if (std::abs(geo.normals.row(g.edges[e][0]).dot(geo.normals.row(g.edges[e][1]))) < 0.5)
      ++crease;
  ASSERT_EQ(crease, 6);
  const double mean = static_cast<double>(crease) / g.NumberOfEdges();
  for (int e = 0; e < g.NumberOfEdges(); ++e)
  {
    const bool bent = std::abs(geo.normals.row(g.edges[e][0]).dot(geo.normals.row(g.edges[e][1]))) < 0.5;
    EXPECT_NEAR(cap(e), bent ? 1.0 / (1.0 + 1.0 / mean) : 1.0, 1e-12);
  }
  // Flipping the orientation makes the crease convex: η = 0.2 applies.
  TriangleMesh flipped = mesh;
  flipped.faces.col(1).swap(flipped.faces.col(2));
  const Eigen::VectorXd capFlipped = BoundaryCutCapacities(ComputeFaceGeometry(flipped), g);
  for (int e = 0; e < g.NumberOfEdges(); ++e)
  {
    const bool bent = std::abs(geo.normals.row(g.edges[e][0]).dot(geo.normals.row(g.edges[e][1]))) < 0.5;
    EXPECT_NEAR(capFlipped(e), bent ? 1.0 / (1.0 + 0.2 / (0.2 * mean)) : 1.0, 1e-12);
  }
  CutCapacityParameters bad;
  bad.convexEta = -1.0;
  EXPECT_THROW(BoundaryCutCapacities(geo, g, bad), std::invalid_argument);
}

TEST(RefineBoundariesByMinCut, BoundaryMovesToTheConcaveCrease)
{
  const int n = 8;
  const TriangleMesh mesh = test::MakeLFold(n);
  const DualGraph g = BuildDualGraph(mesh);
  const FaceGeometry geo = ComputeFaceGeometry(mesh);
  const Eigen::VectorXd cap = BoundaryCutCapacities(geo, g);
  // Arclength coordinate of a face: x on strip A (s = 1 - x), 1 + z on strip B.
  std::vector<double> s(mesh.NumberOfFaces());
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
    s[f] = geo.centroids(f, 2) > 1e-9 ? 1.0 + geo.centroids(f, 2) : 1.0 - geo.centroids(f, 0);
  // Initial boundary at s = 1.25 (on strip B), fuzzy band s in [0.6, 1.5].
  std::vector<int> labels(mesh.NumberOfFaces());
  std::vector<bool> fuzzy(mesh.NumberOfFaces());
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    labels[f] = s[f] < 1.25 ? 0 : 1;
    fuzzy[f] = s[f] > 0.6 && s[f] < 1.5;
  }
  const int changed = RefineBoundariesByMinCut(g, cap, labels, fuzzy);
  EXPECT_EQ(changed, 2 * n * 2); // the two cell columns between the crease and s = 1.25
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
    EXPECT_EQ(labels[f], s[f] < 1.0 ? 0 : 1) << "face " << f << " s " << s[f];
}

TEST(RefineBoundariesByMinCut, TwoLabelCutIsTheBruteForceMinimum)
{
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.05, 1.0);
  for (int trial = 0; trial < 30; ++trial)
  {
    const int n = 18;
    const DualGraph g = RandomGraph(n, 20, rng);
    Eigen::VectorXd cap(g.NumberOfEdges());
    for (int e = 0; e < cap.size(); ++e)
      cap(e) = u(rng);
    std::vector<int> labels(n);
    std::vector<bool> fuzzy(n);
    std::vector<int> movable;
    for (int f = 0; f < n; ++f)
    {
      labels[f] = u(rng) < 0.5 ? 0 : 1;
      fuzzy[f] = u(rng) < 0.6;
      if (fuzzy[f])
        movable.push_back(f);
    }
    ASSERT_LE(movable.size(), 16u);
    std::vector<int> best = labels;
    double bestCost = std::numeric_limits<double>::infinity();
    for (int mask = 0; mask < (1 << movable.size()); ++mask)
    {
      std::vector<int> trialLabels = labels;
      for (size_t i = 0; i < movable.size(); ++i)
        trialLabels[movable[i]] = (mask >> i) & 1;
      bestCost = std::min(bestCost, CutCost(g, cap, trialLabels));
    }
    std::vector<int> refined = labels;
    RefineBoundariesByMinCut(g, cap, refined, fuzzy);
    EXPECT_NEAR(CutCost(g, cap, refined), bestCost, 1e-9) << "trial " << trial;
    for (int f = 0; f < n; ++f)
      if (!fuzzy[f])
        EXPECT_EQ(refined[f], labels[f]); // fixed faces never change
  }
}

TEST(RefineBoundariesByMinCut, ThreeLabelsNeverIncreaseTheCost)
{
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.05, 1.0);
  for (int trial = 0; trial < 20; ++trial)
  {
    const int n = 60;
    const DualGraph g = RandomGraph(n, 80, rng);
    Eigen::VectorXd cap(g.NumberOfEdges());
    for (int e = 0; e < cap.size(); ++e)
      cap(e) = u(rng);
    std::vector<int> labels(n);
    std::vector<bool> fuzzy(n);
    for (int f = 0; f < n; ++f)
    {
      labels[f] = std::min(2, static_cast<int>(3 * u(rng)));
      fuzzy[f] = u(rng) < 0.5;
    }
    std::vector<int> refined = labels;
    RefineBoundariesByMinCut(g, cap, refined, fuzzy);
    EXPECT_LE(CutCost(g, cap, refined), CutCost(g, cap, labels) + 1e-12);
    std::vector<int> again = refined;
    EXPECT_EQ(RefineBoundariesByMinCut(g, cap, again, fuzzy), 0); // a fixed point
    for (int f = 0; f < n; ++f)
      EXPECT_TRUE(fuzzy[f] || refined[f] == labels[f]);
  }
}

TEST(RefineBoundariesByMinCut, UnassignedFacesNeitherMoveNorPull)
{
  // A strip of 8 cells: fixed 0 | four fuzzy cells | fixed 1, with the middle edge cheap. An
  // unassigned (-1) fuzzy face stays -1, and an unassigned fixed face next to the fuzzy cells
  // does not act as a terminal.
  const int n = 8;
  const TriangleMesh mesh = test::MakeGrid(n);
  const DualGraph g = BuildDualGraph(mesh);
  Eigen::VectorXd cap = Eigen::VectorXd::Ones(g.NumberOfEdges());
  std::vector<int> labels(mesh.NumberOfFaces());
  std::vector<bool> fuzzy(mesh.NumberOfFaces());
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    int i;
    CellOfFace(f, n, &i);
    labels[f] = i < 4 ? 0 : 1;
    fuzzy[f] = i >= 2 && i < 6;
  }
  const int unassignedFuzzy = 2 * (3 * n + 3);    // cell (3, 3)
  const int unassignedFixed = 2 * (5 * n + 1) + 1; // cell (1, 5), next to the fuzzy band
  labels[unassignedFuzzy] = -1;
  labels[unassignedFixed] = -1;
  std::vector<int> refined = labels;
  RefineBoundariesByMinCut(g, cap, refined, fuzzy);
  EXPECT_EQ(refined[unassignedFuzzy], -1);
  EXPECT_EQ(refined[unassignedFixed], -1);
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
    if (!fuzzy[f])
      EXPECT_EQ(refined[f], labels[f]);
    else if (f != unassignedFuzzy)
      EXPECT_GE(refined[f], 0);
}

TEST(RefineBoundariesByMinCut, RejectsBadInput)
{
  const TriangleMesh mesh = test::MakeGrid(2);
  const DualGraph g = BuildDualGraph(mesh);
  const Eigen::VectorXd cap = Eigen::VectorXd::Ones(g.NumberOfEdges());
  std::vector<int> labels(mesh.NumberOfFaces(), 0);
  const std::vector<bool> fuzzy(mesh.NumberOfFaces(), true);
  EXPECT_THROW(RefineBoundariesByMinCut(g, Eigen::VectorXd::Ones(2), labels, fuzzy),
    std::invalid_argument);
  EXPECT_THROW(RefineBoundariesByMinCut(g, -cap, labels, fuzzy), std::invalid_argument);
  EXPECT_THROW(RefineBoundariesByMinCut(g, cap, labels, std::vector<bool>(1, true)),
    std::invalid_argument);
}
