// Shape retrieval on the Princeton Segmentation Benchmark subset (paper §5.4): the shape
// distribution of every mesh under the part-aware metric (retrieval weights 0.02, 0, 0.98),
// the dual-graph geodesic metric and Euclidean D2, then leave-one-out retrieval with the
// benchmark's categories as classes (model ids 1-20 class 0, 21-40 class 1, ...): each mesh is
// the query once, the other 75 are ranked by histogram distance. Prints markdown tables of
// nearest-neighbour accuracy, first tier and mean average precision per descriptor and
// histogram distance, per-category first tier, and the costs.
//
//   BenchRetrieval PSB_DIR [--samples S] [--bins B] [--range R] [--seed N] [--threads N]
//                  [--models 1,2,...]
//
// The descriptors are computed as vtkPartAwareShapeDistribution / `partaware retrieve` compute
// them (same core functions, same defaults: reference points and VSIs with their defaults, VSI
// weighting "global").
#include "DualGraph.h"
#include "OffIO.h"
#include "PartAwareMetric.h"
#include "RayCaster.h"
#include "ReferencePoints.h"
#include "ShapeDistribution.h"
#include "ShortestPaths.h"
#include "VolumetricShapeImage.h"
#include "VsiWeights.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace partaware;

namespace
{
const char* kCategories[] = { "Human", "Cup", "Glasses", "Airplane", "Ant", "Chair", "Octopus",
  "Table", "Teddy", "Hand", "Plier", "Fish", "Bird", "(none)", "Armadillo", "Bust", "Mech",
  "Bearing", "Vase", "FourLeg" };
const char* kDescriptors[] = { "part-aware", "geodesic", "D2" };

double Now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

struct Scores
{
  double nn = 0, firstTier = 0, map = 0;
};

/// Leave-one-out scores of one query against the others: ranked by distance (ties by index).
Scores Score(int query, const std::vector<std::vector<double>>& hist, const std::vector<int>& cls,
  HistogramMetric metric, double binWidth)
{
  const int n = static_cast<int>(hist.size());
  std::vector<std::pair<double, int>> ranked;
  for (int j = 0; j < n; ++j)
    if (j != query)
      ranked.push_back({ CompareHistograms(hist[query], hist[j], metric, binWidth), j });
  std::sort(ranked.begin(), ranked.end());
  int relevant = 0;
  for (int j = 0; j < n; ++j)
    relevant += (j != query && cls[j] == cls[query]) ? 1 : 0;
  Scores s;
  if (relevant == 0)
    return s;
  s.nn = cls[ranked[0].second] == cls[query] ? 1.0 : 0.0;
  int hits = 0;
  double precisionSum = 0.0;
  for (size_t r = 0; r < ranked.size(); ++r)
  {
    if (cls[ranked[r].second] == cls[query])
    {
      ++hits;
      precisionSum += static_cast<double>(hits) / (r + 1);
      if (static_cast<int>(r) < relevant)
        s.firstTier += 1.0;
    }
  }
  s.firstTier /= relevant;
  s.map = precisionSum / relevant;
  return s;
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::fprintf(stderr,
      "usage: %s PSB_DIR [--samples S] [--bins B] [--range R] [--seed N] [--threads N] "
      "[--models 1,2,...]\n",
      argv[0]);
    return 2;
  }
  const std::string psb = argv[1];
  ShapeDistributionParameters params;
  std::vector<int> models;
  for (int i = 2; i + 1 < argc; i += 2)
  {
    const std::string a = argv[i], v = argv[i + 1];
    if (a == "--samples")
      params.numberOfSamples = std::stoi(v);
    else if (a == "--bins")
      params.numberOfBins = std::stoi(v);
    else if (a == "--range")
      params.range = std::stod(v);
    else if (a == "--seed")
      params.seed = std::stoull(v);
    else if (a == "--threads")
      params.numberOfThreads = std::stoi(v);
    else if (a == "--models")
    {
      std::stringstream ss(v);
      std::string item;
      while (std::getline(ss, item, ','))
        models.push_back(std::stoi(item));
    }
    else
    {
      std::fprintf(stderr, "unknown argument %s\n", a.c_str());
      return 2;
    }
  }
  if ((argc - 2) % 2)
  {
    std::fprintf(stderr, "every option needs a value\n");
    return 2;
  }
  if (models.empty())
  {
    for (const auto& e : fs::directory_iterator(psb + "/off"))
      if (e.path().extension() == ".off")
        models.push_back(std::stoi(e.path().stem().string()));
    std::sort(models.begin(), models.end());
  }
  const double start = Now();
  const int n = static_cast<int>(models.size());
  std::vector<int> cls(n);
  std::vector<std::vector<double>> hist[3];
  double seconds[3] = { 0, 0, 0 }, metricSeconds = 0;
  long long pairs[3] = { 0, 0, 0 }, beyond[3] = { 0, 0, 0 }, skipped[3] = { 0, 0, 0 };
  long long faces = 0;
  for (int m = 0; m < n; ++m)
  {
    cls[m] = (models[m] - 1) / 20;
    const std::string id = std::to_string(models[m]);
    const TriangleMesh mesh = TriangulatePolygons(ReadOffFile(psb + "/off/" + id + ".off")).mesh;
    faces += mesh.NumberOfFaces();
    const FaceGeometry geometry = ComputeFaceGeometry(mesh);
    const DualGraph graph = BuildDualGraph(mesh);
    EdgeWeightSet terms = SurfaceEdgeWeights(mesh, geometry, graph);
    double t0 = Now();
    {
      const auto caster = CreateRayCaster("embree", mesh);
      const ReferencePoints refs =
        ComputeReferencePoints(mesh, geometry, graph, *caster, ReferencePointParameters());
      const VolumetricShapeImages vsi = ComputeVolumetricShapeImages(
        mesh, refs.points, *caster, VolumetricShapeImageParameters());
      VsiWeightParameters vp;
      vp.fit = VsiGaussianFit::Global; // the filters' default (VsiWeighting 1)
      terms.vsi = NormalizeWeights(VsiWeights(vsi.reaches, graph, vp));
    }
    metricSeconds += Now() - t0;
    ShapeDistribution d[3];
    t0 = Now();
    {
      const ShortestPaths partAware(graph, BlendEdgeWeights(terms, MetricWeights::Preset("retrieval")));
      d[0] = ComputeShapeDistribution(geometry, partAware, params);
    }
    seconds[0] += Now() - t0;
    t0 = Now();
    {
      const ShortestPaths geodesic(graph, BlendEdgeWeights(terms, MetricWeights::Preset("geodesic")));
      d[1] = ComputeShapeDistribution(geometry, geodesic, params);
    }
    seconds[1] += Now() - t0;
    t0 = Now();
    d[2] = ComputeD2ShapeDistribution(geometry, params);
    seconds[2] += Now() - t0;
    for (int k = 0; k < 3; ++k)
    {
      hist[k].push_back(d[k].frequency);
      pairs[k] += d[k].numberOfPairs;
      beyond[k] += d[k].numberOfPairsBeyondRange;
      skipped[k] += d[k].numberOfSkippedPairs;
    }
    std::fprintf(stderr, "model %3d (%s, %d faces): done, %.0f s so far\n", models[m],
      kCategories[cls[m]], mesh.NumberOfFaces(), Now() - start);
  }

  const double binWidth = params.range / params.numberOfBins;
  std::printf("Leave-one-out retrieval over %d meshes (%zu categories as classes), %d samples, "
              "%d bins on [0, %g] means, seed %llu.\n\n",
    n, std::set<int>(cls.begin(), cls.end()).size(), params.numberOfSamples, params.numberOfBins,
    params.range, static_cast<unsigned long long>(params.seed));
  std::printf("NN: the nearest other mesh is in the query's class; first tier: the fraction of\n"
              "the query's class found among the first |class| - 1 results; MAP: mean average\n"
              "precision over the ranking of all other meshes.\n\n");
  std::printf("| descriptor | histogram distance | NN | first tier | MAP |\n|---|---|---|---|---|\n");
  const HistogramMetric metrics[] = { HistogramMetric::EMD, HistogramMetric::L1,
    HistogramMetric::ChiSquare };
  std::map<std::pair<int, int>, std::vector<Scores>> perQuery;
  for (HistogramMetric metric : metrics)
    for (int k = 0; k < 3; ++k)
    {
      Scores mean;
      auto& all = perQuery[{ k, static_cast<int>(metric) }];
      for (int q = 0; q < n; ++q)
      {
        const Scores s = Score(q, hist[k], cls, metric, binWidth);
        all.push_back(s);
        mean.nn += s.nn / n;
        mean.firstTier += s.firstTier / n;
        mean.map += s.map / n;
      }
      std::printf("| %s | %s | %.3f | %.3f | %.3f |\n", kDescriptors[k],
        HistogramMetricName(metric).c_str(), mean.nn, mean.firstTier, mean.map);
    }
  std::printf("\nChance level (random ranking, 4 meshes a class, 75 ranked): NN 0.04, first "
              "tier 0.04, MAP 0.090 (simulated).\n");

  std::printf("\n### First tier per category (EMD)\n\n| category | part-aware | geodesic | D2 |\n"
              "|---|---|---|---|\n");
  std::vector<int> classes(cls.begin(), cls.end());
  std::sort(classes.begin(), classes.end());
  classes.erase(std::unique(classes.begin(), classes.end()), classes.end());
  for (int c : classes)
  {
    std::printf("| %s |", kCategories[c]);
    for (int k = 0; k < 3; ++k)
    {
      const auto& all = perQuery[{ k, static_cast<int>(HistogramMetric::EMD) }];
      double sum = 0;
      int count = 0;
      for (int q = 0; q < n; ++q)
        if (cls[q] == c)
        {
          sum += all[q].firstTier;
          ++count;
        }
      std::printf(" %.2f |", sum / count);
    }
    std::printf("\n");
  }

  std::printf("\n### Costs and histogram range\n\n| descriptor | s/mesh | pairs beyond R | "
              "pairs skipped (components) |\n|---|---|---|---|\n");
  for (int k = 0; k < 3; ++k)
    std::printf("| %s | %.2f%s | %.3f%% | %.3f%% |\n", kDescriptors[k], seconds[k] / n,
      k == 0 ? " (+ ray casting)" : "", 100.0 * beyond[k] / pairs[k],
      100.0 * skipped[k] / (pairs[k] + skipped[k]));
  std::printf("\nReference points + VSIs (part-aware only): %.2f s/mesh. %lld faces in all. "
              "Total run time %.0f s.\n",
    metricSeconds / n, faces, Now() - start);
  return 0;
}
