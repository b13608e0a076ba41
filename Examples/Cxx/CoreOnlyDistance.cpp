// The part-aware metric with the VTK-free core alone (no VTK): read an OFF file, compute
// reference points, volumetric shape images, the blended graph and the distances from a face.
//   CoreOnlyDistance MESH.off [SOURCE_FACE]
#include "DualGraph.h"
#include "OffIO.h"
#include "PartAwareMetric.h"
#include "RayCaster.h"
#include "ReferencePoints.h"
#include "ShortestPaths.h"
#include "VolumetricShapeImage.h"
#include "VsiWeights.h"

#include <cstdio>
#include <exception>
#include <string>

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::fprintf(stderr, "usage: %s MESH.off [SOURCE_FACE]\n", argv[0]);
    return 2;
  }
  try
  {
    using namespace partaware;
    const TriangleMesh mesh = TriangulatePolygons(ReadOffFile(argv[1])).mesh;
    const int source = argc > 2 ? std::stoi(argv[2]) : 0;
    const FaceGeometry geometry = ComputeFaceGeometry(mesh);
    const DualGraph graph = BuildDualGraph(mesh);
    const auto caster = CreateRayCaster("embree", mesh);
    if (!caster)
    {
      std::fprintf(stderr, "built without Embree: the core alone has no ray caster\n");
      return 1;
    }
    const ReferencePoints refs =
      ComputeReferencePoints(mesh, geometry, graph, *caster, ReferencePointParameters());
    const VolumetricShapeImages vsi = ComputeVolumetricShapeImages(
      mesh, refs.points, *caster, VolumetricShapeImageParameters());
    EdgeWeightSet terms = SurfaceEdgeWeights(mesh, geometry, graph);
    terms.vsi = NormalizeWeights(VsiWeights(vsi.reaches, graph));
    const ShortestPaths paths(graph, BlendEdgeWeights(terms, MetricWeights::Preset("segmentation")));
    const std::vector<double> d = paths.Distances({ source });
    double maximum = 0;
    for (double v : d)
      maximum = std::max(maximum, v);
    std::printf("faces %d, dual edges %d, max part-aware distance from face %d: %g\n",
      mesh.NumberOfFaces(), graph.NumberOfEdges(), source, maximum);
    return 0;
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
