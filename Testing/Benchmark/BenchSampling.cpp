// Part-aware against geodesic max-min sampling (paper §5.3): do the samples concentrate near part
// boundaries, even flat ones? Prints a Markdown table (docs/results-sampling.md).
//
// For each mesh: the reference segmentation (the T shape: post below z = 2, bar above; a PSB
// mesh: its first human segmentation seg/N/N_0.seg), its cuts (dual edges between faces of
// different labels), and the band of faces within a dual-graph geodesic distance of w times the
// bounding-box diagonal of a cut (w = 2 %, 3 %, 5 %). Score of a sampling: the fraction of the
// samples in the band divided by the band's area fraction ("concentration": 1 = spread by area).
// Both samplings take the same count (the rate times #faces).
//
// Usage: BenchSampling T_SHAPE.off PSB_DIR [--models 1,61,...] [--rate R]
//        [--vsi-fit clipped|global|per-edge|none]
#include "DualGraph.h"
#include "FarthestPointSampling.h"
#include "OffIO.h"
#include "PartAwareMetric.h"
#include "RayCaster.h"
#include "ReferencePoints.h"
#include "SampleTessellation.h"
#include "SamplingEvaluation.h"
#include "SegIO.h"
#include "ShortestPaths.h"
#include "VolumetricShapeImage.h"
#include "VsiWeightsInternal.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

using namespace partaware;

namespace
{
double Now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
    .count();
}

/// Max-min sampling by full recomputation: a multi-source Dijkstra from all samples per step
/// (the reference the incremental algorithm is timed against; same samples, see the tests).
std::vector<int> NaiveSampling(const DualGraph& graph, const Eigen::VectorXd& w, int first, int count)
{
  const ShortestPaths paths(graph, w);
  std::vector<int> samples = { first };
  std::vector<char> taken(graph.numberOfFaces, 0);
  taken[first] = 1;
  while (static_cast<int>(samples.size()) < count)
  {
    const std::vector<double> d = paths.Distances(samples);
    int best = -1;
    for (int f = 0; f < graph.numberOfFaces; ++f)
      if (!taken[f] && (best < 0 || d[f] > d[best]))
        best = f;
    taken[best] = 1;
    samples.push_back(best);
  }
  return samples;
}

struct Totals
{
  double partAware = 0.0, geodesic = 0.0;
  int n = 0, wins = 0;
};
} // namespace

int main(int argc, char* argv[])
{
  if (argc < 3)
  {
    std::fprintf(stderr, "usage: %s T_SHAPE.off PSB_DIR [--models 1,61] [--rate R]\n", argv[0]);
    return 2;
  }
  const std::string tShape = argv[1], psb = argv[2];
  std::vector<int> models = { 1, 61, 81, 101, 141, 181 };
  double rate = 0.1;
  VsiWeightTuning vsiParameters; // --vsi-fit clipped (default) | global | per-edge | none
  for (int i = 3; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--models" && i + 1 < argc)
    {
      models.clear();
      std::stringstream ss(argv[++i]);
      std::string item;
      while (std::getline(ss, item, ','))
        models.push_back(std::stoi(item));
    }
    else if (a == "--rate" && i + 1 < argc)
      rate = std::atof(argv[++i]);
    else if (a == "--vsi-fit" && i + 1 < argc)
    {
      const std::string f = argv[++i];
      if (f == "none")
        vsiParameters.fit = VsiGaussianFit::None;
      else if (f == "per-edge")
        vsiParameters.fit = VsiGaussianFit::PerEdge;
      else if (f == "global")
        vsiParameters.fit = VsiGaussianFit::Global;
      else if (f == "clipped")
        vsiParameters.fit = VsiGaussianFit::Clipped;
      else
      {
        std::fprintf(stderr, "unknown --vsi-fit %s\n", f.c_str());
        return 2;
      }
    }
    else
    {
      std::fprintf(stderr, "unknown argument %s\n", a.c_str());
      return 2;
    }
  }
  std::vector<std::string> names = { "T shape" };
  for (int m : models)
    names.push_back("PSB " + std::to_string(m));
  const double bands[] = { 0.02, 0.03, 0.05 };
  Totals totals[3];
  struct Timing
  {
    std::string name;
    int faces, samples;
    double incremental, naive;
    bool same;
  };
  std::vector<Timing> timing;
  struct Control
  {
    std::string name;
    double partAware, geodesic;
  };
  std::vector<Control> controls;

  std::printf("Sampling rate %.3g (same count for both metrics); concentration = (samples in the "
              "band / samples) / (band area / area).\n\n",
    rate);
  std::printf("| mesh | faces | samples | band | band area | part-aware in band | part-aware "
              "conc. | geodesic in band | geodesic conc. | PA / geo | PA s | tess. triangles "
              "(skipped vertices) |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (size_t i = 0; i < names.size(); ++i)
  {
    const bool isT = i == 0;
    const std::string path = isT ? tShape : psb + "/off/" + std::to_string(models[i - 1]) + ".off";
    TriangleMesh mesh;
    try
    {
      mesh = TriangulatePolygons(ReadOffFile(path)).mesh;
    }
    catch (const std::exception& e)
    {
      std::fprintf(stderr, "skipping %s: %s\n", names[i].c_str(), e.what());
      continue;
    }
    const FaceGeometry geometry = ComputeFaceGeometry(mesh);
    const DualGraph graph = BuildDualGraph(mesh);
    std::vector<int> labels(mesh.NumberOfFaces());
    if (isT)
      for (int f = 0; f < mesh.NumberOfFaces(); ++f)
        labels[f] = geometry.centroids(f, 2) < 2.0 ? 0 : 1;
    else
    {
      const std::string id = std::to_string(models[i - 1]);
      labels = ReadSegFile(psb + "/seg/" + id + "/" + id + "_0.seg", mesh.NumberOfFaces());
    }
    EdgeWeightSet terms = SurfaceEdgeWeights(mesh, geometry, graph);
    const auto caster = CreateRayCaster("embree", mesh);
    if (!caster)
    {
      std::fprintf(stderr, "built without Embree\n");
      return 1;
    }
    const ReferencePoints refs =
      ComputeReferencePoints(mesh, geometry, graph, *caster, ReferencePointParameters());
    const VolumetricShapeImages vsi = ComputeVolumetricShapeImages(
      mesh, refs.points, *caster, VolumetricShapeImageParameters());
    terms.vsi = NormalizeWeights(VsiWeights(vsi.reaches, graph, vsiParameters));
    FarthestPointSamplingParameters p;
    p.samplingRate = rate;
    const double t0 = Now();
    const FarthestPointSamplingResult pa =
      FarthestPointSampling(graph, BlendEdgeWeights(terms, MetricWeights::Preset("sampling")), p);
    const double seconds = Now() - t0;
    const FarthestPointSamplingResult geo =
      FarthestPointSampling(graph, BlendEdgeWeights(terms, MetricWeights::Preset("geodesic")), p);
    const SampleTessellation tess = TessellateSamples(mesh, geometry, pa.samples, pa.region);
    if (i < 2) // timing against full recomputation on the first two meshes
    {
      const double n0 = Now();
      const std::vector<int> naive = NaiveSampling(graph,
        BlendEdgeWeights(terms, MetricWeights::Preset("sampling")), pa.samples[0],
        static_cast<int>(pa.samples.size()));
      timing.push_back({ names[i], mesh.NumberOfFaces(), static_cast<int>(pa.samples.size()),
        seconds, Now() - n0, naive == pa.samples });
    }
    const double diagonal = BoundingBoxDiagonal(mesh);
    for (int b = 0; b < 3; ++b)
    {
      const std::vector<char> band =
        BoundaryBand(mesh, geometry, graph, labels, bands[b] * diagonal);
      const BoundaryBandScore a = ScoreBoundaryBand(geometry, band, pa.samples);
      const BoundaryBandScore g = ScoreBoundaryBand(geometry, band, geo.samples);
      auto row = [&](const std::string& name, const BoundaryBandScore& x,
                   const BoundaryBandScore& y) {
        std::printf("| %s | %d | %zu | %.0f %% | %.3f | %d | %.2f | %d | %.2f | %.2f | %.2f | "
                    "%lld (%d) |\n",
          name.c_str(), mesh.NumberOfFaces(), pa.samples.size(), 100 * bands[b], x.areaFraction,
          x.samplesInBand, x.concentration, y.samplesInBand, y.concentration,
          x.concentration / y.concentration, seconds,
          static_cast<long long>(tess.triangles.rows()), tess.skippedVertices);
      };
      row(names[i], a, g);
      if (isT)
      {
        // the flat part of the band: front and back faces (normal +-y), no crease at all
        std::vector<char> flat = band;
        for (int f = 0; f < mesh.NumberOfFaces(); ++f)
          flat[f] = band[f] && std::abs(geometry.normals(f, 1)) > 0.99;
        row("T shape, flat front/back only", ScoreBoundaryBand(geometry, flat, pa.samples),
          ScoreBoundaryBand(geometry, flat, geo.samples));
      }
      if (!isT)
      {
        totals[b].partAware += a.concentration;
        totals[b].geodesic += g.concentration;
        totals[b].wins += a.concentration > g.concentration ? 1 : 0;
        ++totals[b].n;
      }
    }
    // control: "cuts" that are not part boundaries, three planes through the area-weighted
    // centre (normal x, y, z), 3 % band
    {
      Eigen::RowVector3d centre = Eigen::RowVector3d::Zero();
      for (int f = 0; f < mesh.NumberOfFaces(); ++f)
        centre += geometry.areas(f) * geometry.centroids.row(f);
      centre /= geometry.areas.sum();
      Control c{ names[i], 0.0, 0.0 };
      for (int axis = 0; axis < 3; ++axis)
      {
        std::vector<int> halves(mesh.NumberOfFaces());
        for (int f = 0; f < mesh.NumberOfFaces(); ++f)
          halves[f] = geometry.centroids(f, axis) < centre(axis) ? 0 : 1;
        const std::vector<char> band =
          BoundaryBand(mesh, geometry, graph, halves, 0.03 * diagonal);
        c.partAware += ScoreBoundaryBand(geometry, band, pa.samples).concentration / 3;
        c.geodesic += ScoreBoundaryBand(geometry, band, geo.samples).concentration / 3;
      }
      controls.push_back(c);
    }
    std::fflush(stdout);
  }
  std::printf("\n| band | PSB meshes | mean part-aware conc. | mean geodesic conc. | part-aware "
              "higher |\n|---|---|---|---|---|\n");
  for (int b = 0; b < 3; ++b)
    if (totals[b].n > 0)
      std::printf("| %.0f %% | %d | %.2f | %.2f | %d of %d |\n", 100 * bands[b], totals[b].n,
        totals[b].partAware / totals[b].n, totals[b].geodesic / totals[b].n, totals[b].wins,
        totals[b].n);
  std::printf("\nControl: the same score for three planes through the area-weighted centre "
              "(normals x, y, z) instead of the part boundaries, 3 %% band, mean of the three:\n\n"
              "| mesh | part-aware conc. | geodesic conc. |\n|---|---|---|\n");
  for (const Control& c : controls)
    std::printf("| %s | %.2f | %.2f |\n", c.name.c_str(), c.partAware, c.geodesic);
  std::printf("\nIncremental max-min sampling against full recomputation (one multi-source "
              "Dijkstra per sample), part-aware metric, one thread:\n\n| mesh | faces | samples "
              "| incremental s | full recomputation s | speed-up | same samples |\n"
              "|---|---|---|---|---|---|---|\n");
  for (const Timing& t : timing)
    std::printf("| %s | %d | %d | %.3f | %.2f | %.0f | %s |\n", t.name.c_str(), t.faces,
      t.samples, t.incremental, t.naive, t.naive / t.incremental, t.same ? "yes" : "no");
  return 0;
}
