// Shape diameter function: PartAware (Embree, reference points incl. smoothing, and the raw SDF
// rays alone) against CGAL's sdf_values (CGAL 5.5, Surface_mesh_segmentation, its defaults: 25
// rays in a 120° cone, single-threaded) on the same meshes in the same run. Prints a markdown
// table with the ratio, and the correlation of the two SDF fields.
//
// With --tool, it compares whole runs instead: `partaware distance MESH --source 0 --metric
// segmentation --out D.vtp` (read, reference points, VSIs, dual graph, Dijkstra, write; the
// tool's default threads) against CGAL's segmentation_via_sdf_values (SDF, its smoothing and the
// graph-cut segmentation, defaults: 5 clusters, lambda 0.26, one thread), interleaved, best of
// --repeat R wall times each.
//
// With --psb, it scores CGAL's SDF segmentation on the Princeton Segmentation Benchmark subset
// as a baseline: for every model (default: every off/N.off of PSB_DIR), CGAL::sdf_values once
// (its defaults: 25 rays, 120° cone, post-processing), then CGAL::segmentation_from_sdf_values
// on those values for every (number_of_clusters, smoothing_lambda) of the grid, its segment ids
// scored against the model's human segmentations by EvaluateAgainstReferences, as
// BenchSegmentationCuts scores its own. One row per configuration and model is appended to
// RESULTS in BenchSegmentationCuts' format (ResultsCsv.h: rows already there are skipped, so a
// run resumes; `BenchSegmentationCuts report RESULTS --family cgal='^cgal-sdf/' --grid` reads
// it). Configuration names: cgal-sdf/cC/lL for C clusters and lambda L; cgal-sdf-k/lL (the
// cluster count "k" in --clusters) for the benchmark's k clusters. CGAL's clusters are SDF
// levels and its segments their connected pieces, so the parts column (the segment count CGAL
// returns) may differ from k either way. seconds and cpu are the shared SDF's wall and CPU time
// plus those of the configuration's segmentation. When CGAL cannot run on a model (the mesh
// does not convert to a CGAL::Surface_mesh face for face, or CGAL throws), the model still gets
// its rows: the whole mesh as one segment is scored, with parts 0 to mark the failure, and
// stderr says why; the exit status is then 1. Progress goes to stderr, one line per model and
// per configuration.
//
//   BenchShapeDiameter MESH.off [MESH.off ...]
//   BenchShapeDiameter --tool build/bin/partaware [--repeat R] MESH.off [MESH.off ...]
//   BenchShapeDiameter --psb PSB_DIR --csv RESULTS [--models 1,2,...]
//       [--clusters 2,3,5,7,k]    (number_of_clusters; k: the benchmark's; default this list)
//       [--lambdas 0.1,0.26,0.5]  (smoothing_lambda; default this list)
#include "DualGraph.h"
#include "OffIO.h"
#include "PsbSubset.h"
#include "RayCaster.h"
#include "ReferencePoints.h"
#include "ResultsCsv.h"
#include "SegmentationEvaluation.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/mesh_segmentation.h>

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <unistd.h>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
using FaceIndex = SurfaceMesh::Face_index;

static double Now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

static double CpuNow()
{
  return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

static SurfaceMesh ToSurfaceMesh(const partaware::TriangleMesh& mesh)
{
  SurfaceMesh sm;
  std::vector<SurfaceMesh::Vertex_index> vi;
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
    vi.push_back(sm.add_vertex(
      Kernel::Point_3(mesh.vertices(v, 0), mesh.vertices(v, 1), mesh.vertices(v, 2))));
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
    sm.add_face(vi[mesh.faces(f, 0)], vi[mesh.faces(f, 1)], vi[mesh.faces(f, 2)]);
  return sm;
}

// Whole `partaware distance` runs against CGAL's whole SDF segmentation, one row per mesh.
static int CompareWithSegmentation(
  const std::string& tool, int repeat, const std::vector<std::string>& meshes)
{
  const std::filesystem::path out =
    std::filesystem::temp_directory_path() / ("BenchShapeDiameter-" + std::to_string(getpid()));
  std::filesystem::create_directories(out);
  std::printf("| mesh | faces | `partaware distance`, wall s (best of %d) | CGAL "
              "segmentation_via_sdf_values, 1 thread, wall s (best of %d) | partaware / CGAL | "
              "CGAL segments |\n|---|---|---|---|---|---|\n",
    repeat, repeat);
  int status = 0;
  for (const std::string& path : meshes)
  {
    const partaware::TriangleMesh mesh =
      partaware::TriangulatePolygons(partaware::ReadOffFile(path)).mesh;
    SurfaceMesh sm = ToSurfaceMesh(mesh);
    auto ids = sm.add_property_map<FaceIndex, std::size_t>("f:sid").first;
    const std::string command = "'" + tool + "' distance '" + path +
      "' --source 0 --metric segmentation --quiet --out '" + (out / "D.vtp").string() +
      "' >/dev/null 2>&1";
    double ours = std::numeric_limits<double>::infinity();
    double cgal = ours;
    std::size_t segments = 0;
    for (int r = 0; r < repeat; ++r)
    {
      double t0 = Now();
      if (std::system(command.c_str()) != 0)
      {
        std::fprintf(stderr, "BenchShapeDiameter: failed: %s\n", command.c_str());
        status = 1;
      }
      ours = std::min(ours, Now() - t0);
      t0 = Now();
      segments = CGAL::segmentation_via_sdf_values(sm, ids);
      cgal = std::min(cgal, Now() - t0);
    }
    std::printf("| %s | %d | %.3f | %.3f | %.3f | %zu |\n",
      std::filesystem::path(path).filename().c_str(), mesh.NumberOfFaces(), ours, cgal,
      ours / cgal, segments);
    std::fflush(stdout);
  }
  std::filesystem::remove_all(out);
  return status;
}

// One configuration of the --psb grid.
struct SdfSegmentationConfig
{
  int clusters = 0; // number_of_clusters; 0: the benchmark's k of the model
  double lambda = 0.26;
  std::string Name() const
  {
    char l[32];
    std::snprintf(l, sizeof l, "%g", lambda);
    return (clusters > 0 ? "cgal-sdf/c" + std::to_string(clusters) : std::string("cgal-sdf-k")) +
      "/l" + l;
  }
};

// CGAL's SDF segmentation of every model over the grid, scored and appended to resultsPath.
// Returns 1 when CGAL failed on a model (its rows score the whole mesh as one segment), else 0.
static int ScoreOnPsb(const std::string& psb, const std::string& resultsPath,
  std::vector<int> models, const std::vector<SdfSegmentationConfig>& configs)
{
  using namespace partaware;
  const std::vector<int> nseg = bench::ReadBenchmarkParts(psb);
  if (models.empty())
    models = bench::ListModels(psb);
  const std::set<std::pair<std::string, int>> done = bench::DoneResults(resultsPath);
  std::ofstream csv = bench::AppendResults(resultsPath);
  int failedRows = 0;
  for (int model : models)
  {
    std::vector<SdfSegmentationConfig> todo;
    for (const SdfSegmentationConfig& c : configs)
      if (!done.count({ c.Name(), model }))
        todo.push_back(c);
    if (todo.empty())
      continue;
    const std::string id = std::to_string(model);
    const int k = nseg.at(model - 1);
    const TriangleMesh mesh = TriangulatePolygons(ReadOffFile(psb + "/off/" + id + ".off")).mesh;
    const std::vector<std::vector<int>> references =
      bench::ReadHumanSegmentations(psb, model, mesh.NumberOfFaces());

    // The SDF, shared by every configuration; `failure` says why CGAL cannot run on the model.
    std::string failure;
    SurfaceMesh sm = ToSurfaceMesh(mesh);
    auto sdf = sm.add_property_map<FaceIndex, double>("f:sdf").first;
    auto ids = sm.add_property_map<FaceIndex, std::size_t>("f:sid").first;
    double t0 = Now(), c0 = CpuNow();
    if (static_cast<int>(sm.number_of_faces()) != mesh.NumberOfFaces())
      failure = "Surface_mesh took " + std::to_string(sm.number_of_faces()) + " of " +
        std::to_string(mesh.NumberOfFaces()) + " faces";
    else
      try
      {
        CGAL::sdf_values(sm, sdf);
      }
      catch (const std::exception& e)
      {
        failure = std::string("sdf_values: ") + e.what();
      }
    const double sdfSeconds = Now() - t0, sdfCpu = CpuNow() - c0;
    std::fprintf(stderr, "model %3d (%s) %d faces, k %d, %zu humans: SDF %.3f s%s%s\n", model,
      bench::PsbCategory(model), mesh.NumberOfFaces(), k, references.size(), sdfSeconds,
      failure.empty() ? "" : ", FAILED: ", failure.c_str());

    for (const SdfSegmentationConfig& c : todo)
    {
      std::vector<int> labels(mesh.NumberOfFaces(), 0);
      int parts = 0;
      std::string why = failure;
      t0 = Now();
      c0 = CpuNow();
      if (why.empty())
        try
        {
          parts = static_cast<int>(CGAL::segmentation_from_sdf_values(
            sm, sdf, ids, static_cast<std::size_t>(c.clusters > 0 ? c.clusters : k), c.lambda));
          for (FaceIndex f : sm.faces())
            labels[f.idx()] = static_cast<int>(ids[f]);
        }
        catch (const std::exception& e)
        {
          why = std::string("segmentation_from_sdf_values: ") + e.what();
          parts = 0;
          std::fill(labels.begin(), labels.end(), 0);
        }
      const double seconds = sdfSeconds + (Now() - t0), cpu = sdfCpu + (CpuNow() - c0);
      const SegmentationScores s = EvaluateAgainstReferences(mesh, labels, references);
      bench::WriteResultRow(csv, c.Name(), model, k, parts, s, seconds, cpu);
      std::fprintf(stderr, "  %-20s model %3d k %2d parts %3d RI %.4f %.3f s (CPU %.3f s)%s%s\n",
        c.Name().c_str(), model, k, parts, s.randIndexError, seconds, cpu,
        why.empty() ? "" : ", FAILED, scored as one segment: ", why.c_str());
      failedRows += why.empty() ? 0 : 1;
    }
  }
  if (failedRows > 0)
    std::fprintf(stderr, "BenchShapeDiameter: %d rows scored as one segment (CGAL failed)\n",
      failedRows);
  return failedRows > 0 ? 1 : 0;
}

int main(int argc, char* argv[])
{
  std::string tool;
  int repeat = 1;
  std::vector<std::string> meshes;
  std::string psb, resultsPath;
  std::vector<int> models;
  std::vector<std::string> clusters = { "2", "3", "5", "7", "k" };
  std::vector<double> lambdas = { 0.1, 0.26, 0.5 };
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--tool" && i + 1 < argc)
      tool = argv[++i];
    else if (a == "--repeat" && i + 1 < argc)
      repeat = std::max(1, std::atoi(argv[++i]));
    else if (a == "--psb" && i + 1 < argc)
      psb = argv[++i];
    else if (a == "--csv" && i + 1 < argc)
      resultsPath = argv[++i];
    else if (a == "--models" && i + 1 < argc)
      for (const std::string& m : partaware::bench::Split(argv[++i], ','))
        models.push_back(std::stoi(m));
    else if (a == "--clusters" && i + 1 < argc)
      clusters = partaware::bench::Split(argv[++i], ',');
    else if (a == "--lambdas" && i + 1 < argc)
    {
      lambdas.clear();
      for (const std::string& l : partaware::bench::Split(argv[++i], ','))
        lambdas.push_back(std::stod(l));
    }
    else if (a.rfind("-", 0) == 0)
    {
      psb.clear(); // an unknown option: the usage below
      meshes.clear();
      break;
    }
    else
      meshes.push_back(a);
  }
  if (!psb.empty())
  {
    if (resultsPath.empty() || !meshes.empty())
    {
      std::fprintf(stderr, "%s: --psb takes --csv RESULTS and no mesh files\n", argv[0]);
      return 2;
    }
    std::vector<SdfSegmentationConfig> configs;
    for (const std::string& c : clusters)
      for (double lambda : lambdas)
      {
        SdfSegmentationConfig config;
        config.clusters = c == "k" ? 0 : std::stoi(c);
        config.lambda = lambda;
        if (config.clusters <= 0 && c != "k")
        {
          std::fprintf(stderr, "%s: --clusters takes positive counts or k\n", argv[0]);
          return 2;
        }
        configs.push_back(config);
      }
    try
    {
      return ScoreOnPsb(psb, resultsPath, models, configs);
    }
    catch (const std::exception& e)
    {
      std::fprintf(stderr, "%s: %s\n", argv[0], e.what());
      return 1;
    }
  }
  for (const std::string& path : meshes)
  {
    if (!std::filesystem::is_regular_file(path))
    {
      std::fprintf(stderr, "%s: no mesh file %s\n", argv[0], path.c_str());
      return 2;
    }
  }
  if (meshes.empty())
  {
    std::fprintf(stderr,
      "usage: %s [--tool PARTAWARE [--repeat R]] MESH.off [...]\n"
      "       %s --psb PSB_DIR --csv RESULTS [--models 1,2,...] [--clusters 2,3,5,7,k]"
      " [--lambdas 0.1,0.26,0.5]\n",
      argv[0], argv[0]);
    return 2;
  }
  if (!tool.empty())
    return CompareWithSegmentation(tool, repeat, meshes);
  std::printf("| mesh | faces | PartAware SDF rays, %d threads (s) | PartAware reference points, "
              "%d threads (s) | CGAL sdf_values, 1 thread (s) | CGAL / PartAware SDF | "
              "correlation of the SDF fields |\n|---|---|---|---|---|---|---|\n",
    omp_get_max_threads(), omp_get_max_threads());
  for (const std::string& path : meshes)
  {
    using namespace partaware;
    const TriangleMesh mesh = TriangulatePolygons(ReadOffFile(path)).mesh;
    const FaceGeometry geometry = ComputeFaceGeometry(mesh);
    const DualGraph graph = BuildDualGraph(mesh);
    const auto caster = CreateRayCaster("embree", mesh);

    // SDF alone: no smoothing, hence no visibility pass (what CGAL's sdf_values computes,
    // without its own smoothing and normalisation)
    ReferencePointParameters raw;
    raw.smoothingIterations = 0;
    double t0 = Now();
    const ReferencePoints sdfOnly = ComputeReferencePoints(mesh, geometry, graph, *caster, raw);
    const double ourSdf = Now() - t0;
    t0 = Now();
    ComputeReferencePoints(mesh, geometry, graph, *caster, ReferencePointParameters());
    const double ourRefs = Now() - t0;

    SurfaceMesh sm = ToSurfaceMesh(mesh);
    auto sdf = sm.add_property_map<FaceIndex, double>("f:sdf").first;
    t0 = Now();
    CGAL::sdf_values(sm, sdf, 2.0 / 3.0 * CGAL_PI, 25, false); // raw values, no post-processing
    const double cgal = Now() - t0;

    // Pearson correlation of the two per-face fields
    double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
    int n = 0;
    int f = 0;
    for (FaceIndex fi : sm.faces())
    {
      const double a = sdfOnly.diameters(f++), b = sdf[fi];
      if (!std::isfinite(a) || !std::isfinite(b))
        continue;
      sa += a;
      sb += b;
      saa += a * a;
      sbb += b * b;
      sab += a * b;
      ++n;
    }
    const double corr = (n * sab - sa * sb) / std::sqrt((n * saa - sa * sa) * (n * sbb - sb * sb));
    std::printf("| %s | %d | %.3f | %.3f | %.3f | %.0f× | %.3f |\n",
      std::filesystem::path(path).filename().c_str(), mesh.NumberOfFaces(), ourSdf, ourRefs,
      cgal, cgal / ourSdf, corr);
    std::fflush(stdout);
  }
  return 0;
}
