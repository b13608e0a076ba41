#include "PartHierarchy.h"

#include "Parallel.h"
#include "SegmentationInternal.h"
#include "SegmentationPostProcessing.h"
#include "ShortestPaths.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <iterator>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>

namespace partaware
{
namespace
{

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Initial k-means clusters for a target of `aim` parts.
int InitialClusters(int aim, const SpectralSegmentationTuning& tuning)
{
  return std::max(1, std::min(static_cast<int>(std::ceil(tuning.overSegmentation * aim - 1e-9)),
                       tuning.maxKMeansClusters));
}

/// Length proxy of the mesh edge under each dual edge: 0.5 (√A_i + √A_j).
Eigen::VectorXd DualEdgeLengths(const DualGraph& graph, const FaceGeometry& geometry)
{
  Eigen::VectorXd lengths(graph.NumberOfEdges());
  for (int e = 0; e < graph.NumberOfEdges(); ++e)
  {
    lengths(e) = 0.5 *
      (std::sqrt(geometry.areas(graph.edges[e][0])) + std::sqrt(geometry.areas(graph.edges[e][1])));
  }
  return lengths;
}

/// The length proxy of every dual edge (DualEdgeLengths) and its cut cost:
/// the length times the capacity 1 / (1 + metricStrength × w / median(w)). The median is the
/// weight of ordinary surface, so a smooth cut has capacity ≈ 1 / (1 + metricStrength) on any
/// mesh and metric, and the automatic k's threshold is scale-free.
void EdgeCutCosts(const DualGraph& graph, const FaceGeometry& geometry,
  const Eigen::VectorXd& weights, const SpectralSegmentationTuning& tuning, Eigen::VectorXd& lengths,
  Eigen::VectorXd& costs)
{
  const int ne = graph.NumberOfEdges();
  double median = 0.0;
  if (ne > 0)
  {
    std::vector<double> sorted(weights.data(), weights.data() + ne);
    std::nth_element(sorted.begin(), sorted.begin() + ne / 2, sorted.end());
    median = sorted[ne / 2];
  }
  lengths = DualEdgeLengths(graph, geometry);
  costs.resize(ne);
  for (int e = 0; e < ne; ++e)
  {
    const double strength = median > 0.0 ? tuning.metricStrength * weights(e) / median : 0.0;
    costs(e) = lengths(e) / (1.0 + strength);
  }
}

/// A boundary: its cut cost and its length.
struct Cut
{
  double cost = 0.0;
  double length = 0.0;
};

/// A part split into two: the faces that leave for the new part, and the split's score.
struct SplitCandidate
{
  double score = kInf;
  std::vector<int> moved;
  bool Valid() const { return !moved.empty(); }
};

/// The connected parts of a segmentation, their boundaries, and the moves on them.
class PartState
{
public:
  PartState(const DualGraph& graph, const FaceGeometry& geometry, const Eigen::VectorXd& weights,
    const Eigen::VectorXd& costs, const Eigen::VectorXd& lengths,
    const SpectralSegmentationTuning& tuning, int threads)
    : Graph(graph)
    , Areas(geometry.areas)
    , Weights(weights)
    , Costs(costs)
    , Lengths(lengths)
    , Tuning(tuning)
    , Local(graph.numberOfFaces, -1)
    , Threads(threads)
  {
    TotalArea = 0.0;
    for (int f = 0; f < graph.numberOfFaces; ++f)
    {
      TotalArea += Areas(f);
    }
    if (!(TotalArea > 0.0))
    {
      TotalArea = 1.0;
    }
  }

  int Count = 0;
  double TotalArea = 1.0;
  /// smallest piece a scored split may leave
  double MinSplitArea = 0.0;

  /// Replaces the parts by the connected pieces of `parts` (labels in [0, n)).
  void Reset(const PartLabels& parts)
  {
    Label = parts.labels;
    const int n = parts.numberOfParts;
    Members.assign(n, {});
    Area.assign(n, 0.0);
    Alive.assign(n, 1);
    Cache.assign(n, SplitCandidate());
    Cached.assign(n, 0);
    for (int f = 0; f < Graph.numberOfFaces; ++f)
    {
      Members[Label[f]].push_back(f);
      Area[Label[f]] += Areas(f);
    }
    Count = n;
  }

  /// Score of a boundary between pieces of areas a1 and a2 (PartHierarchy.h; lower: better).
  double Score(const Cut& cut, double a1, double a2) const
  {
    const double smaller = std::max(std::min(a1, a2), 1e-300);
    if (!(cut.length > 0.0))
    {
      return 0.0;
    }
    return cut.cost / cut.length * Power(cut.length / std::sqrt(smaller), Tuning.lengthExponent) /
      Power(smaller / TotalArea, Tuning.areaExponent);
  }

  /// x^e, with square roots for the default exponents 1/2 and 1/4 (a split sweep scores every
  /// level of ten seed pairs, and std::pow is most of a score's time)
  static double Power(double x, double e)
  {
    if (e == 0.5)
    {
      return std::sqrt(x);
    }
    if (e == 0.25)
    {
      return std::sqrt(std::sqrt(x));
    }
    return std::pow(x, e);
  }

  /// Adjacent pairs (a < b) and their cuts, in increasing (a, b) order.
  std::map<std::pair<int, int>, Cut> Boundaries() const
  {
    std::map<std::pair<int, int>, Cut> out;
    for (int e = 0; e < Graph.NumberOfEdges(); ++e)
    {
      const int a = Label[Graph.edges[e][0]], b = Label[Graph.edges[e][1]];
      if (a != b)
      {
        Cut& c = out[{ std::min(a, b), std::max(a, b) }];
        c.cost += Costs(e);
        c.length += Lengths(e);
      }
    }
    return out;
  }

  /// The adjacent pair with the highest score (ties: the lowest pair); false when none.
  bool WorstBoundary(int& a, int& b, double& score) const
  {
    score = -kInf;
    bool found = false;
    for (const auto& [pair, cut] : Boundaries())
    {
      const double s = Score(cut, Area[pair.first], Area[pair.second]);
      if (s > score)
      {
        score = s;
        a = pair.first;
        b = pair.second;
        found = true;
      }
    }
    return found;
  }

  void Merge(int a, int b)
  {
    for (int f : Members[b])
    {
      Label[f] = a;
    }
    Members[a] = Union(a, b);
    Area[a] += Area[b];
    Members[b].clear();
    Area[b] = 0.0;
    Alive[b] = 0;
    Cached[a] = 0;
    --Count;
  }

  /// Moves candidate.moved of part r into a new part (a copy: the cache grows here).
  void Split(int r, const SplitCandidate candidate)
  {
    const int id = static_cast<int>(Members.size());
    Members.emplace_back();
    Area.push_back(0.0);
    Alive.push_back(1);
    Cache.emplace_back();
    Cached.push_back(0);
    for (int f : candidate.moved)
    {
      Label[f] = id;
      Members[id].push_back(f);
      Area[id] += Areas(f);
    }
    std::vector<int> kept;
    for (int f : Members[r])
    {
      if (Label[f] == r)
      {
        kept.push_back(f);
      }
    }
    Members[r] = std::move(kept);
    Area[r] -= Area[id];
    Cached[r] = 0;
    ++Count;
  }

  /// The alive part whose split candidate scores lowest; -1 if none.
  int BestCandidate()
  {
    FillCandidates();
    int best = -1;
    for (int r = 0; r < static_cast<int>(Members.size()); ++r)
    {
      if (Alive[r] && Candidate(r).Valid() &&
        (best < 0 || Cache[r].score < Cache[best].score))
      {
        best = r;
      }
    }
    return best;
  }

  /// Splits the part whose candidate scores lowest; when none has one, the largest part with
  /// two faces at its best level whatever the piece sizes. False when no part has two faces.
  bool SplitBest()
  {
    int best = BestCandidate();
    if (best >= 0)
    {
      Split(best, Cache[best]);
      return true;
    }
    for (int r = 0; r < static_cast<int>(Members.size()); ++r)
    {
      if (Alive[r] && Members[r].size() >= 2 && (best < 0 || Area[r] > Area[best]))
      {
        best = r;
      }
    }
    if (best < 0)
    {
      return false;
    }
    SplitCandidate c = CandidateOf(Members[best], Local, /*anySize=*/true);
    if (!c.Valid())
    {
      c.moved = { LastInBreadthFirstOrder(Members[best]) }; // a leaf: the rest stays connected
    }
    Split(best, c);
    return true;
  }

  /// Brings the count to k by merges and splits; false when k cannot be reached.
  bool Honour(int k, int& merges, int& splits)
  {
    while (Count != k)
    {
      if (Count > k)
      {
        int a, b;
        double s;
        if (!WorstBoundary(a, b, s))
        {
          return false; // only separate components left
        }
        Merge(a, b);
        ++merges;
      }
      else
      {
        if (!SplitBest())
        {
          return false;
        }
        ++splits;
      }
    }
    return true;
  }

  /// Swap moves (PartHierarchy.h, step 4); returns how many were made.
  int Swap(int maxSwaps)
  {
    int swaps = 0;
    for (; swaps < maxSwaps; ++swaps)
    {
      int a = -1, b = -1;
      double worst;
      if (!WorstBoundary(a, b, worst))
      {
        break;
      }
      // The best split once a and b are merged: of another part, or of the merged pair.
      SplitCandidate merged;
      const std::vector<int> both = Union(a, b);
      FillCandidates(&both, &merged);
      int best = -1;
      double bestScore = kInf;
      for (int r = 0; r < static_cast<int>(Members.size()); ++r)
      {
        if (!Alive[r] || r == b)
        {
          continue;
        }
        const SplitCandidate& c = r == a ? merged : Candidate(r);
        if (c.Valid() && c.score < bestScore)
        {
          best = r;
          bestScore = c.score;
        }
      }
      if (best < 0 || !(bestScore < (1.0 - Tuning.swapMargin) * worst))
      {
        break;
      }
      Merge(a, b);
      Split(best, best == a ? merged : Cache[best]);
    }
    return swaps;
  }

  /// Compact labels (parts in order of their lowest face).
  std::vector<int> Labels() const
  {
    std::vector<int> id(Members.size(), -1);
    std::vector<int> out(Label.size());
    int next = 0;
    for (size_t f = 0; f < Label.size(); ++f)
    {
      if (id[Label[f]] < 0)
      {
        id[Label[f]] = next++;
      }
      out[f] = id[Label[f]];
    }
    return out;
  }

private:
  /// The faces of parts a and b, sorted.
  std::vector<int> Union(int a, int b) const
  {
    std::vector<int> faces;
    faces.reserve(Members[a].size() + Members[b].size());
    std::merge(Members[a].begin(), Members[a].end(), Members[b].begin(), Members[b].end(),
      std::back_inserter(faces));
    return faces;
  }

  /// The best split of part r (cached until r changes; FillCandidates() computes it).
  const SplitCandidate& Candidate(int r)
  {
    if (!Cached[r])
    {
      FillCandidates();
    }
    return Cache[r];
  }

  /// The face a breadth-first search over a connected set of faces reaches last.
  int LastInBreadthFirstOrder(const std::vector<int>& faces)
  {
    for (size_t i = 0; i < faces.size(); ++i)
    {
      Local[faces[i]] = 0;
    }
    std::vector<int> queue = { faces[0] };
    Local[faces[0]] = 1;
    for (size_t head = 0; head < queue.size(); ++head)
    {
      const int u = queue[head];
      for (int k = Graph.offsets[u]; k < Graph.offsets[u + 1]; ++k)
      {
        const int v = Graph.Opposite(Graph.adjacentEdges[k], u);
        if (Local[v] == 0)
        {
          Local[v] = 1;
          queue.push_back(v);
        }
      }
    }
    for (int f : faces)
    {
      Local[f] = -1;
    }
    return queue.back();
  }

  /// A set of faces as a graph of its own (local ids in the order given, internal edges).
  struct SubGraph
  {
    DualGraph graph;
    Eigen::VectorXd weights;
    Eigen::VectorXd costs;
    Eigen::VectorXd lengths;
    Eigen::VectorXd areas;
  };

  /// `local`: #F entries of -1 (scratch; left as it was found).
  SubGraph Build(const std::vector<int>& faces, std::vector<int>& local) const
  {
    const int n = static_cast<int>(faces.size());
    for (int i = 0; i < n; ++i)
    {
      local[faces[i]] = i;
    }
    SubGraph s;
    s.graph.numberOfFaces = n;
    std::vector<int> globalEdge;
    for (int i = 0; i < n; ++i)
    {
      const int f = faces[i];
      for (int k = Graph.offsets[f]; k < Graph.offsets[f + 1]; ++k)
      {
        const int e = Graph.adjacentEdges[k];
        const int j = local[Graph.Opposite(e, f)];
        if (j > i)
        {
          s.graph.edges.push_back({ i, j });
          globalEdge.push_back(e);
        }
      }
    }
    BuildAdjacency(s.graph);
    const int ne = static_cast<int>(globalEdge.size());
    s.weights.resize(ne);
    s.costs.resize(ne);
    s.lengths.resize(ne);
    for (int e = 0; e < ne; ++e)
    {
      s.weights(e) = Weights(globalEdge[e]);
      s.costs(e) = Costs(globalEdge[e]);
      s.lengths(e) = Lengths(globalEdge[e]);
    }
    s.areas.resize(n);
    for (int i = 0; i < n; ++i)
    {
      s.areas(i) = Areas(faces[i]);
      local[faces[i]] = -1;
    }
    return s;
  }

  /// Makes both sides of a two-way split connected: every piece of a side but its largest goes
  /// to the other side (at most four passes).
  static void ConnectSides(const SubGraph& s, std::vector<char>& side)
  {
    const int n = s.graph.numberOfFaces;
    std::vector<int> comp(n);
    std::vector<int> stack;
    for (int pass = 0; pass < 4; ++pass)
    {
      std::fill(comp.begin(), comp.end(), -1);
      std::vector<double> compArea;
      std::vector<char> compSide;
      for (int start = 0; start < n; ++start)
      {
        if (comp[start] >= 0)
        {
          continue;
        }
        const int id = static_cast<int>(compArea.size());
        compArea.push_back(0.0);
        compSide.push_back(side[start]);
        comp[start] = id;
        stack.push_back(start);
        while (!stack.empty())
        {
          const int u = stack.back();
          stack.pop_back();
          compArea[id] += s.areas(u);
          for (int k = s.graph.offsets[u]; k < s.graph.offsets[u + 1]; ++k)
          {
            const int v = s.graph.Opposite(s.graph.adjacentEdges[k], u);
            if (comp[v] < 0 && side[v] == side[u])
            {
              comp[v] = id;
              stack.push_back(v);
            }
          }
        }
      }
      int largest[2] = { -1, -1 };
      for (int c = 0; c < static_cast<int>(compArea.size()); ++c)
      {
        int& l = largest[static_cast<int>(compSide[c])];
        if (l < 0 || compArea[c] > compArea[l])
        {
          l = c;
        }
      }
      bool changed = false;
      for (int i = 0; i < n; ++i)
      {
        if (comp[i] != largest[static_cast<int>(side[i])] && largest[1 - side[i]] >= 0)
        {
          side[i] = static_cast<char>(1 - side[i]);
          changed = true;
        }
      }
      if (!changed)
      {
        return;
      }
    }
  }

  /// Score of a two-way split of a sub-graph; +inf when a side is empty or, unless anySize,
  /// not larger than MinSplitArea.
  double SplitScore(const SubGraph& s, const std::vector<char>& side, bool anySize) const
  {
    Cut cut;
    double area1 = 0.0, area0 = 0.0;
    for (int e = 0; e < s.graph.NumberOfEdges(); ++e)
    {
      if (side[s.graph.edges[e][0]] != side[s.graph.edges[e][1]])
      {
        cut.cost += s.costs(e);
        cut.length += s.lengths(e);
      }
    }
    for (int i = 0; i < s.graph.numberOfFaces; ++i)
    {
      (side[i] ? area1 : area0) += s.areas(i);
    }
    if (anySize)
    {
      // any two non-empty sides (zero-area faces included)
      const int ones = static_cast<int>(std::count(side.begin(), side.end(), 1));
      if (ones == 0 || ones == s.graph.numberOfFaces)
      {
        return kInf;
      }
      const double floor = 1e-12 * TotalArea;
      return Score(cut, std::max(area0, floor), std::max(area1, floor));
    }
    if (!(area0 > MinSplitArea && area1 > MinSplitArea) || area0 <= 0.0 || area1 <= 0.0)
    {
      return kInf;
    }
    return Score(cut, area0, area1);
  }

  /// A part prepared for its split sweeps: its sub-graph, the distances from its seeds and the
  /// seed pairs.
  struct Prepared
  {
    SubGraph s;
    std::vector<std::vector<double>> seedDistances;
    std::vector<std::pair<int, int>> pairs;
    double total = 0.0;
  };

  /// The best level of one seed pair's sweep: its score and the step (-1: none).
  struct Sweep
  {
    double score = kInf;
    int step = -1;
  };

  /// Step 1 of CandidateOf(): the sub-graph of `faces` (n >= 2) and its seeds (the face farthest
  /// from the first face, then farthest-point sampling in the metric).
  Prepared Prepare(const std::vector<int>& faces, std::vector<int>& local) const
  {
    Prepared p;
    p.s = Build(faces, local);
    const int n = static_cast<int>(faces.size());
    const ShortestPaths paths(p.s.graph, p.s.weights);
    const auto argmax = [](const std::vector<double>& d) {
      int arg = 0;
      for (int i = 1; i < static_cast<int>(d.size()); ++i)
      {
        if (std::isfinite(d[i]) && (!std::isfinite(d[arg]) || d[i] > d[arg]))
        {
          arg = i;
        }
      }
      return arg;
    };
    p.seedDistances.push_back(paths.Distances({ argmax(paths.Distances({ 0 })) }));
    std::vector<double> nearest = p.seedDistances[0];
    while (static_cast<int>(p.seedDistances.size()) < std::max(2, Tuning.splitSeeds))
    {
      p.seedDistances.push_back(paths.Distances({ argmax(nearest) }));
      for (int i = 0; i < n; ++i)
      {
        nearest[i] = std::min(nearest[i], p.seedDistances.back()[i]);
      }
    }
    const int seeds = static_cast<int>(p.seedDistances.size());
    for (int x = 0; x < seeds; ++x)
    {
      for (int y = x + 1; y < seeds; ++y)
      {
        p.pairs.emplace_back(x, y);
      }
    }
    for (int i = 0; i < n; ++i)
    {
      p.total += p.s.areas(i);
    }
    return p;
  }

  /// The faces of a prepared part in increasing d_x / (d_x + d_y) for seed pair `pair`; u gets
  /// the levels.
  static void LevelOrder(
    const Prepared& p, int pair, std::vector<double>& u, std::vector<int>& order)
  {
    const std::vector<double>& dx = p.seedDistances[p.pairs[pair].first];
    const std::vector<double>& dy = p.seedDistances[p.pairs[pair].second];
    const int n = static_cast<int>(dx.size());
    u.resize(n);
    order.resize(n);
    for (int i = 0; i < n; ++i)
    {
      const double sum = dx[i] + dy[i];
      u[i] = std::isfinite(sum) && sum > 0.0 ? dx[i] / sum : 0.5;
      order[i] = i;
    }
    std::sort(order.begin(), order.end(),
      [&](int a, int b) { return u[a] < u[b] || (u[a] == u[b] && a < b); });
  }

  /// Step 2: the level sets of one seed pair swept in order; the first level with the lowest
  /// score (pieces above MinSplitArea unless anySize).
  Sweep SweepPair(const Prepared& p, int pair, bool anySize) const
  {
    const SubGraph& s = p.s;
    const int n = s.graph.numberOfFaces;
    std::vector<double> u;
    std::vector<int> order;
    LevelOrder(p, pair, u, order);
    const double minArea = anySize ? 0.0 : MinSplitArea;
    // Cut and area of the first `step + 1` faces of the order, updated face by face.
    std::vector<char> inFirst(n, 0);
    Cut cut;
    double area = 0.0;
    Sweep best;
    for (int step = 0; step + 1 < n; ++step)
    {
      const int f = order[step];
      inFirst[f] = 1;
      area += s.areas(f);
      for (int k = s.graph.offsets[f]; k < s.graph.offsets[f + 1]; ++k)
      {
        const int e = s.graph.adjacentEdges[k];
        const double sign = inFirst[s.graph.Opposite(e, f)] ? -1.0 : 1.0;
        cut.cost += sign * s.costs(e);
        cut.length += sign * s.lengths(e);
      }
      if (u[order[step + 1]] == u[f])
      {
        continue; // split only between distinct levels
      }
      if (anySize || (area > minArea && p.total - area > minArea))
      {
        Cut clamped;
        clamped.cost = std::max(cut.cost, 0.0);
        clamped.length = std::max(cut.length, 0.0);
        const double floor = 1e-12 * TotalArea;
        const double score = Score(clamped, std::max(area, floor), std::max(p.total - area, floor));
        if (score < best.score)
        {
          best.score = score;
          best.step = step;
        }
      }
    }
    return best;
  }

  /// Step 3: the best level over all pairs (the first pair of the lowest score), both sides
  /// made connected, as the faces that move.
  SplitCandidate Finish(const Prepared& p, const std::vector<int>& faces,
    const std::vector<Sweep>& sweeps, bool anySize) const
  {
    SplitCandidate best;
    int bestPair = -1;
    for (int pair = 0; pair < static_cast<int>(sweeps.size()); ++pair)
    {
      if (sweeps[pair].step >= 0 && (bestPair < 0 || sweeps[pair].score < sweeps[bestPair].score))
      {
        bestPair = pair;
      }
    }
    if (bestPair < 0)
    {
      return best;
    }
    const int n = static_cast<int>(faces.size());
    std::vector<double> u;
    std::vector<int> order;
    LevelOrder(p, bestPair, u, order);
    std::vector<char> side(n, 1);
    for (int step = 0; step <= sweeps[bestPair].step; ++step)
    {
      side[order[step]] = 0;
    }
    ConnectSides(p.s, side);
    best.score = SplitScore(p.s, side, anySize);
    if (best.score < kInf)
    {
      for (int i = 0; i < n; ++i)
      {
        if (side[i])
        {
          best.moved.push_back(faces[i]);
        }
      }
    }
    return best;
  }

  /// The best split of a connected set of faces: for every pair (x, y) of Tuning.splitSeeds
  /// seeds (the face farthest from the first face, then farthest-point sampling in the
  /// metric) the level sets of d_x / (d_x + d_y) are swept in order; the level with the lowest
  /// score over all pairs is taken and both sides are made connected.
  SplitCandidate CandidateOf(
    const std::vector<int>& faces, std::vector<int>& local, bool anySize = false) const
  {
    if (faces.size() < 2)
    {
      return SplitCandidate();
    }
    const Prepared p = Prepare(faces, local);
    std::vector<Sweep> sweeps;
    for (int pair = 0; pair < static_cast<int>(p.pairs.size()); ++pair)
    {
      sweeps.push_back(SweepPair(p, pair, anySize));
    }
    return Finish(p, faces, sweeps, anySize);
  }

  const DualGraph& Graph;
  const Eigen::VectorXd& Areas;
  const Eigen::VectorXd& Weights;
  const Eigen::VectorXd& Costs;
  const Eigen::VectorXd& Lengths;
  const SpectralSegmentationTuning& Tuning;
  std::vector<int> Label;
  std::vector<std::vector<int>> Members;
  std::vector<double> Area;
  std::vector<char> Alive;
  std::vector<SplitCandidate> Cache;
  std::vector<char> Cached;
  std::vector<int> Local;
  int Threads = 1;

  /// Per-thread scratch of FillCandidates(): the local ids of Build().
  struct CandidateScratch
  {
    std::vector<int> local;
  };

  /// Computes, in parallel, the split candidates of the alive parts that have none cached, and
  /// the candidate of `extra` faces into *extraOut when given: the parts are prepared side by
  /// side, then the sweeps of all their seed pairs, then each part's best level is applied.
  /// Each candidate depends only on its part's faces, so the result does not depend on the
  /// thread count.
  void FillCandidates(const std::vector<int>* extra = nullptr, SplitCandidate* extraOut = nullptr)
  {
    std::vector<const std::vector<int>*> jobFaces;
    std::vector<int> todo;
    for (int r = 0; r < static_cast<int>(Members.size()); ++r)
    {
      if (Alive[r] && !Cached[r])
      {
        todo.push_back(r);
        jobFaces.push_back(&Members[r]);
      }
    }
    if (extra)
    {
      jobFaces.push_back(extra);
    }
    const int jobs = static_cast<int>(jobFaces.size());
    if (jobs == 0)
    {
      return;
    }
    const int nf = Graph.numberOfFaces;
    std::vector<Prepared> prepared(jobs);
    internal::ParallelChunksWithScratch<CandidateScratch>(jobs, 1, std::min(Threads, jobs),
      ProgressCallback(), 0.0, 1.0, [&](int begin, int end, CandidateScratch& scratch) {
        if (scratch.local.empty())
        {
          scratch.local.assign(nf, -1);
        }
        for (int j = begin; j < end; ++j)
        {
          if (jobFaces[j]->size() >= 2)
          {
            prepared[j] = Prepare(*jobFaces[j], scratch.local);
          }
        }
      });
    std::vector<std::pair<int, int>> units; // (job, pair)
    std::vector<std::vector<Sweep>> sweeps(jobs);
    for (int j = 0; j < jobs; ++j)
    {
      sweeps[j].resize(prepared[j].pairs.size());
      for (int pair = 0; pair < static_cast<int>(prepared[j].pairs.size()); ++pair)
      {
        units.emplace_back(j, pair);
      }
    }
    internal::ParallelChunks(static_cast<int>(units.size()), 1,
      std::min(Threads, std::max(1, static_cast<int>(units.size()))), ProgressCallback(), 0.0, 1.0,
      [&](int begin, int end) {
        for (int u = begin; u < end; ++u)
        {
          const auto [j, pair] = units[u];
          sweeps[j][pair] = SweepPair(prepared[j], pair, false);
        }
      });
    std::vector<SplitCandidate> out(jobs);
    internal::ParallelChunks(jobs, 1, std::min(Threads, jobs), ProgressCallback(),
      0.0, 1.0, [&](int begin, int end) {
        for (int j = begin; j < end; ++j)
        {
          if (jobFaces[j]->size() >= 2)
          {
            out[j] = Finish(prepared[j], *jobFaces[j], sweeps[j], false);
          }
        }
      });
    for (size_t t = 0; t < todo.size(); ++t)
    {
      Cache[todo[t]] = std::move(out[t]);
      Cached[todo[t]] = 1;
    }
    if (extra)
    {
      *extraOut = std::move(out.back());
    }
  }
};

} // namespace

int PartHierarchyEmbeddingDimension(
  int numberOfParts, int maxParts, const SpectralSegmentationTuning& tuning)
{
  const int aim = numberOfParts > 0 ? numberOfParts : maxParts;
  return std::max(maxParts + 1, InitialClusters(aim, tuning));
}

int SnapBoundaries(const DualGraph& graph, const FaceGeometry& geometry, int k, double band,
  const SpectralSegmentationTuning& tuning, std::vector<int>& labels)
{
  const int nf = graph.numberOfFaces;
  if (static_cast<int>(labels.size()) != nf || geometry.areas.size() != nf || k < 1 ||
    !(band >= 0.0))
  {
    throw std::invalid_argument("SnapBoundaries: labels and face geometry must match the dual "
                                "graph, k >= 1 and band >= 0");
  }
  for (int l : labels)
  {
    if (l < 0 || l >= k)
    {
      throw std::invalid_argument("SnapBoundaries: labels must lie in [0, k)");
    }
  }
  std::vector<int> boundary;
  for (int f = 0; f < nf; ++f)
  {
    for (int e = graph.offsets[f]; e < graph.offsets[f + 1]; ++e)
    {
      if (labels[graph.Opposite(graph.adjacentEdges[e], f)] != labels[f])
      {
        boundary.push_back(f);
        break;
      }
    }
  }
  if (boundary.empty() || band == 0.0)
  {
    return 0;
  }
  std::vector<double> partArea(k, 0.0);
  for (int f = 0; f < nf; ++f)
  {
    partArea[labels[f]] += geometry.areas(f);
  }
  const Eigen::VectorXd lengths = DualEdgeLengths(graph, geometry);
  const ShortestPaths paths(graph, lengths);
  const std::vector<double> d = paths.Distances(boundary);
  std::vector<bool> fuzzy(nf, false);
  std::vector<double> reach(nf);
  for (int f = 0; f < nf; ++f)
  {
    reach[f] = band * std::sqrt(partArea[labels[f]]);
    fuzzy[f] = d[f] <= reach[f];
  }
  // Katz & Tal's capacity times the edge's length (over the mean length, so that the
  // capacities do not depend on the mesh's scale), and times 1 + (distance to the boundary /
  // the band) so that, where the surface is flat and many cuts cost the same, the cut stays
  // where it was instead of taking any of them.
  CutCapacityParameters cp;
  cp.convexEta = tuning.convexEta;
  Eigen::VectorXd capacities = BoundaryCutCapacities(geometry, graph, cp);
  const double meanLength = lengths.size() > 0 ? lengths.mean() : 1.0;
  for (int e = 0; e < graph.NumberOfEdges(); ++e)
  {
    const int i = graph.edges[e][0], j = graph.edges[e][1];
    const double away =
      std::min(d[i] > 0.0 ? d[i] / reach[i] : 0.0, d[j] > 0.0 ? d[j] / reach[j] : 0.0);
    const double length = meanLength > 0.0 ? lengths(e) / meanLength : 1.0;
    capacities(e) *= length * (1.0 + std::min(away, 1.0));
  }
  std::vector<int> moved = labels;
  RefineBoundariesByMinCut(graph, capacities, moved, fuzzy);
  const PartLabels parts = MergeSmallIslands(
    graph, geometry.areas, moved, std::min(tuning.minPartAreaFraction, 0.25 / k));
  if (parts.numberOfParts != k)
  {
    return 0; // a part would vanish or break: the cuts stay where they are
  }
  int changed = 0;
  for (int f = 0; f < nf; ++f)
  {
    changed += parts.labels[f] != labels[f] ? 1 : 0;
  }
  labels = parts.labels;
  return changed;
}

void CheckShapeDiameters(
  const std::string& caller, const Eigen::VectorXd& shapeDiameters, int numberOfFaces)
{
  if (shapeDiameters.size() != 0 && shapeDiameters.size() != numberOfFaces)
  {
    throw std::invalid_argument(caller + ": " + std::to_string(shapeDiameters.size()) +
      " shape diameters for " + std::to_string(numberOfFaces) +
      " faces (give one per face, or none)");
  }
}

double WeakestPartWall(const DualGraph& graph, const FaceGeometry& geometry,
  const Eigen::VectorXd& shapeDiameters, const std::vector<int>& labels)
{
  const int nf = graph.numberOfFaces;
  if (static_cast<int>(labels.size()) != nf || geometry.areas.size() != nf)
  {
    throw std::invalid_argument(
      "WeakestPartWall: the labels and face geometry must match the dual graph");
  }
  CheckShapeDiameters("WeakestPartWall", shapeDiameters, nf);
  int parts = 0;
  for (int l : labels)
  {
    if (l < 0)
    {
      throw std::invalid_argument("WeakestPartWall: labels must be >= 0");
    }
    parts = std::max(parts, l + 1);
  }
  // Area-weighted mean log diameter of every part, over the faces with a diameter.
  std::vector<double> logSum(parts, 0.0), area(parts, 0.0);
  if (shapeDiameters.size() == nf)
  {
    for (int f = 0; f < nf; ++f)
    {
      const double d = shapeDiameters(f);
      if (d > 0.0 && std::isfinite(d))
      {
        logSum[labels[f]] += geometry.areas(f) * std::log(d);
        area[labels[f]] += geometry.areas(f);
      }
    }
  }
  const auto meanLog = [&](int p) { return area[p] > 0.0 ? logSum[p] / area[p] : 0.0; };
  // Length-weighted mean signed bend of every boundary (concave > 0), in edge order.
  const Eigen::VectorXd lengths = DualEdgeLengths(graph, geometry);
  std::map<std::pair<int, int>, std::pair<double, double>> walls; // (a, b) -> (Σ l·bend, Σ l)
  for (int e = 0; e < graph.NumberOfEdges(); ++e)
  {
    const int a = labels[graph.edges[e][0]], b = labels[graph.edges[e][1]];
    if (a == b)
    {
      continue;
    }
    const DualEdgeBend bend = BendAtDualEdge(geometry, graph, e);
    const double angle = std::acos(bend.cosine);
    auto& w = walls[{ std::min(a, b), std::max(a, b) }];
    w.first += lengths(e) * (bend.concave ? angle : -angle);
    w.second += lengths(e);
  }
  double weakest = std::numeric_limits<double>::infinity();
  for (const auto& [pair, w] : walls)
  {
    const double crease = w.second > 0.0 ? w.first / w.second : 0.0;
    weakest = std::min(weakest, std::abs(meanLog(pair.first) - meanLog(pair.second)) + crease);
  }
  return weakest;
}

int LargerPartCount(int scores, int last, const std::function<bool(int)>& holds)
{
  if (scores >= last || !holds(scores + 1))
  {
    return scores; // the first count that fails is at most scores + 1
  }
  for (int c = 3; c <= scores; ++c)
  {
    if (!holds(c))
    {
      return scores;
    }
  }
  int k = scores + 1;
  while (k < last && holds(k + 1))
  {
    ++k;
  }
  return k;
}

namespace
{

/// SegmentSpectralEmbedding() for k > 0; for k = 0 only the count of the threshold rule
/// (targetParts and, with recordMergeScores, mergeScores).
PartHierarchyResult SegmentOrCount(const DualGraph& graph, const FaceGeometry& geometry,
  const Eigen::VectorXd& weights, const SpectralEmbedding& embedding, int k, int maxParts,
  const SpectralSegmentationTuning& tuning, int numberOfThreads)
{
  const int nf = graph.numberOfFaces;
  if (weights.size() != graph.NumberOfEdges() || geometry.areas.size() != nf ||
    embedding.vectors.rows() != nf)
  {
    throw std::invalid_argument("SegmentSpectralEmbedding: the weights, face geometry and "
                                "embedding must match the dual graph");
  }
  if (k < 0 || k > nf)
  {
    throw std::invalid_argument("SegmentSpectralEmbedding: k must lie in [0, " +
      std::to_string(nf) + "], got " + std::to_string(k));
  }
  if (maxParts < 2)
  {
    throw std::invalid_argument(
      "SegmentSpectralEmbedding: maxParts must be >= 2, got " + std::to_string(maxParts));
  }
  PartHierarchyResult result;
  const int aim = k > 0 ? k : maxParts;
  const int initial = std::max(1, std::min({ InitialClusters(aim, tuning),
                                    static_cast<int>(embedding.vectors.cols()), nf }));
  result.initialClusters = initial;

  // 1. Over-segmentation: k-means, the minimum cut of its ambiguous faces, connected pieces.
  const EmbeddingClusters clusters =
    ClusterSpectralEmbedding(embedding.vectors, initial, geometry.areas, tuning, numberOfThreads);
  std::vector<int> labels = clusters.labels;
  result.outlierFaces = clusters.outlierFaces;
  if (tuning.refineBoundaries && initial > 1)
  {
    std::vector<bool> fuzzy = clusters.ambiguous;
    for (int f = 0; f < nf; ++f)
    {
      fuzzy[f] = fuzzy[f] && labels[f] >= 0;
      result.fuzzyFaces += fuzzy[f] ? 1 : 0;
    }
    CutCapacityParameters cp;
    cp.convexEta = tuning.convexEta;
    result.refinedFaces = RefineBoundariesByMinCut(
      graph, BoundaryCutCapacities(geometry, graph, cp), labels, fuzzy);
  }
  Eigen::VectorXd lengths, costs;
  EdgeCutCosts(graph, geometry, weights, tuning, lengths, costs);
  PartState state(graph, geometry, weights, costs, lengths, tuning,
    internal::ThreadCount(numberOfThreads));
  state.Reset(MergeSmallIslands(
    graph, geometry.areas, labels, std::min(tuning.minPartAreaFraction, 0.25 / aim)));

  // 2. Automatic k, the boundary scores' count: merge while the worst boundary scores above
  //    the threshold.
  if (k == 0)
  {
    if (tuning.recordMergeScores)
    {
      PartState copy = state;
      int a = -1, b = -1;
      double worst;
      while (copy.Count >= 2 && copy.WorstBoundary(a, b, worst))
      {
        result.mergeScores.emplace_back(copy.Count, worst);
        copy.Merge(a, b);
      }
    }
    while (state.Count > 2)
    {
      int a = -1, b = -1;
      double worst;
      if (!state.WorstBoundary(a, b, worst) ||
        (state.Count <= maxParts && worst <= tuning.autoThreshold))
      {
        break;
      }
      state.Merge(a, b);
      ++result.merges;
    }
    result.targetParts = std::min(std::max(2, std::min(state.Count, maxParts)), nf);
    return result;
  }
  const int target = k;
  result.targetParts = target;
  state.MinSplitArea = std::min(tuning.minSplitAreaFraction, 0.5 / target) * state.TotalArea;

  // 3–4. Exactly k parts, then swaps of poor boundaries for better cuts.
  const bool reached = state.Honour(target, result.merges, result.splits);
  if (reached)
  {
    result.swaps = state.Swap(tuning.maxSwaps);
  }
  result.labels = state.Labels();
  result.numberOfParts = state.Count;
  if (reached && target > 1)
  {
    SnapBoundaries(graph, geometry, target, tuning.snapBand, tuning, result.labels);
  }
  if (result.numberOfParts != target)
  {
    std::vector<int> component;
    const int components = ConnectedComponents(graph, &component);
    result.shortfall = std::to_string(result.numberOfParts) + " parts instead of " +
      std::to_string(target) + ": parts are edge-connected and the mesh has " +
      std::to_string(components) + " connected components";
  }
  return result;
}

} // namespace

PartHierarchyResult SegmentSpectralEmbedding(const DualGraph& graph, const FaceGeometry& geometry,
  const Eigen::VectorXd& weights, const SpectralEmbedding& embedding, int k, int maxParts,
  const SpectralSegmentationTuning& tuning, int numberOfThreads,
  const Eigen::VectorXd& shapeDiameters)
{
  const int nf = graph.numberOfFaces;
  CheckShapeDiameters("SegmentSpectralEmbedding", shapeDiameters, nf);
  if (k != 0)
  {
    return SegmentOrCount(graph, geometry, weights, embedding, k, maxParts, tuning,
      numberOfThreads);
  }
  // Automatic k: the larger of two counts.
  // - The threshold rule on the boundary scores of the over-segmentation.
  const PartHierarchyResult counted =
    SegmentOrCount(graph, geometry, weights, embedding, 0, maxParts, tuning, numberOfThreads);
  // - The part walls of the segmentations into 3, 4, ... parts: the last count before the
  //   first one with a wall that is neither a thickness change nor a concave crease.
  std::map<int, PartHierarchyResult> atCount;
  std::map<int, bool> verdicts;
  std::vector<std::pair<int, double>> wallStrengths;
  const auto holds = [&](int c) {
    const auto known = verdicts.find(c);
    if (known != verdicts.end())
    {
      return known->second;
    }
    const PartHierarchyResult& r = atCount
                                     .emplace(c,
                                       SegmentOrCount(graph, geometry, weights, embedding, c,
                                         maxParts, tuning, numberOfThreads))
                                     .first->second;
    const double weakest = WeakestPartWall(graph, geometry, shapeDiameters, r.labels);
    wallStrengths.emplace_back(c, weakest);
    return verdicts[c] = r.numberOfParts == c && weakest >= tuning.autoWallStrength;
  };
  const int last = std::min(maxParts, nf);
  if (tuning.recordMergeScores)
  {
    // every count up to the first that fails, for the benchmark's analysis of the rule
    for (int c = 3; c <= last && holds(c); ++c)
    {
    }
  }
  const int target = LargerPartCount(counted.targetParts, last, holds);
  std::sort(wallStrengths.begin(), wallStrengths.end());
  auto found = atCount.find(target);
  PartHierarchyResult result = found != atCount.end()
    ? std::move(found->second)
    : SegmentOrCount(graph, geometry, weights, embedding, target, maxParts, tuning,
        numberOfThreads);
  result.mergeScores = counted.mergeScores;
  result.wallStrengths = std::move(wallStrengths);
  return result;
}

} // namespace partaware
