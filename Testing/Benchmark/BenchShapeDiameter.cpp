// Shape diameter function: PartAware (Embree, reference points incl. smoothing, and the raw SDF
// rays alone) against CGAL's sdf_values (CGAL 5.5, Surface_mesh_segmentation, its defaults: 25
// rays in a 120° cone, single-threaded) on the same meshes in the same run. Prints a markdown
// table with the ratio, and the correlation of the two SDF fields.
//
//   BenchShapeDiameter MESH.off [MESH.off ...]
#include "DualGraph.h"
#include "OffIO.h"
#include "RayCaster.h"
#include "ReferencePoints.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/mesh_segmentation.h>

#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
using FaceIndex = SurfaceMesh::Face_index;

static double Now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::fprintf(stderr, "usage: %s MESH.off [...]\n", argv[0]);
    return 2;
  }
  std::printf("| mesh | faces | PartAware SDF rays, %d threads (s) | PartAware reference points, "
              "%d threads (s) | CGAL sdf_values, 1 thread (s) | CGAL / PartAware SDF | "
              "correlation of the SDF fields |\n|---|---|---|---|---|---|---|\n",
    omp_get_max_threads(), omp_get_max_threads());
  for (int i = 1; i < argc; ++i)
  {
    using namespace partaware;
    const TriangleMesh mesh = TriangulatePolygons(ReadOffFile(argv[i])).mesh;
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

    SurfaceMesh sm;
    std::vector<SurfaceMesh::Vertex_index> vi;
    for (int v = 0; v < mesh.NumberOfVertices(); ++v)
      vi.push_back(sm.add_vertex(
        Kernel::Point_3(mesh.vertices(v, 0), mesh.vertices(v, 1), mesh.vertices(v, 2))));
    for (int f = 0; f < mesh.NumberOfFaces(); ++f)
      sm.add_face(vi[mesh.faces(f, 0)], vi[mesh.faces(f, 1)], vi[mesh.faces(f, 2)]);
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
      std::filesystem::path(argv[i]).filename().c_str(), mesh.NumberOfFaces(), ourSdf, ourRefs,
      cgal, cgal / ourSdf, corr);
    std::fflush(stdout);
  }
  return 0;
}
