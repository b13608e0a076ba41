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
//   BenchShapeDiameter MESH.off [MESH.off ...]
//   BenchShapeDiameter --tool build/bin/partaware [--repeat R] MESH.off [MESH.off ...]
#include "DualGraph.h"
#include "OffIO.h"
#include "RayCaster.h"
#include "ReferencePoints.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/mesh_segmentation.h>

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include <unistd.h>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
using FaceIndex = SurfaceMesh::Face_index;

static double Now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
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

int main(int argc, char* argv[])
{
  std::string tool;
  int repeat = 1;
  std::vector<std::string> meshes;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--tool" && i + 1 < argc)
      tool = argv[++i];
    else if (a == "--repeat" && i + 1 < argc)
      repeat = std::max(1, std::atoi(argv[++i]));
    else if (a.rfind("-", 0) == 0)
    {
      meshes.clear(); // an unknown option: the usage below
      break;
    }
    else
      meshes.push_back(a);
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
    std::fprintf(stderr, "usage: %s [--tool PARTAWARE [--repeat R]] MESH.off [...]\n", argv[0]);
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
