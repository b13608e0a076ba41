// partaware segment and partaware evaluate.
#include "PartAwareCommands.h"
#include "PartAwareIO.h"
#include "PartAwarePipeline.h"
#include "PartAwareRender.h"

#include "PartAwareMeshAdapter.h"
#include "SegIO.h"
#include "SegmentationEvaluation.h"

#include <vtkPolyData.h>

#include <cmath>
#include <iomanip>
#include <iostream>

namespace partaware
{
namespace tool
{

int CommandEvaluate(int argc, char** argv)
{
  const char* help = R"(Usage: partaware evaluate MESH CANDIDATE.seg REFERENCE.seg [REFERENCE.seg...] [options]

Scores a segmentation of MESH against one or more reference (human) segmentations with the
metrics of the Princeton Segmentation Benchmark (Chen, Golovinskiy, Funkhouser 2009), computed as
its reference tool segEval does, and prints their mean over the references:
  rand index error     1 - Rand Index over face pairs (face counts)
  cut discrepancy      mean geodesic distance (Dijkstra along mesh edges) from each cut vertex to
                       the nearest cut vertex of the other segmentation, both directions pooled,
                       divided by the area-weighted mean distance of face centroids from their
                       area-weighted centroid; pairs where either side has no cut are left out
  hamming distance     (Rm + Rf) / 2, by face area; Rm (missing) and Rf (false alarm) rates
  GCE, LCE             global and local consistency errors (face counts; 0 when either side has
                       one segment or one segment per face)
The candidate is first split into edge-connected segments, as the benchmark does.
.seg files: one integer label per line, line i for face i of MESH (0-based face order).

Options:
  --per-reference     also print the scores against each reference
  --threads N         OpenMP threads (default 0 = all cores)
Exit status: 0 success, 1 unreadable files or a .seg whose line count is not the face count,
2 usage error.
)";
  Arguments args(argc, argv, 2, { "threads" }, { "help", "per-reference" });
  if (args.Has("help"))
  {
    std::cout << help;
    return 0;
  }
  if (args.Positional().size() < 3)
    throw UsageError("evaluate needs MESH, CANDIDATE.seg and at least one REFERENCE.seg");
  vtkSmartPointer<vtkPolyData> pd = ReadMesh(args.Positional()[0]);
  vtk::TriangulatedInput mesh;
  std::string error;
  if (!vtk::ToTriangleMesh(pd, mesh, error))
    throw std::runtime_error(args.Positional()[0] + ": " + error);
  if (!mesh.warning.empty())
    throw std::runtime_error(args.Positional()[0] +
      ": not a triangle mesh; .seg labels refer to the faces of a triangle mesh");
  const int nf = mesh.mesh.NumberOfFaces();
  const std::vector<int> candidate = ReadSegFile(args.Positional()[1], nf);
  std::vector<std::vector<int>> references;
  for (size_t i = 2; i < args.Positional().size(); ++i)
    references.push_back(ReadSegFile(args.Positional()[i], nf));
  SegmentationEvaluationParameters params;
  params.numberOfThreads = args.GetInt("threads", 0, 0, 1024);
  std::vector<SegmentationScores> each;
  const SegmentationScores mean =
    EvaluateAgainstReferences(mesh.mesh, candidate, references, params, &each);
  auto print = [](const SegmentationScores& s, const std::string& indent) {
    std::cout << std::fixed << std::setprecision(6);
    std::cout << indent << "rand index error: " << s.randIndexError << "\n";
    std::cout << indent << "cut discrepancy: ";
    if (s.hasCutDiscrepancy)
      std::cout << s.cutDiscrepancy << "\n";
    else
      std::cout << "n/a (no cut on one side)\n";
    std::cout << indent << "hamming distance: " << s.hammingDistance << "\n"
              << indent << "hamming rm: " << s.hammingRm << "\n"
              << indent << "hamming rf: " << s.hammingRf << "\n"
              << indent << "global consistency error: " << s.globalConsistencyError << "\n"
              << indent << "local consistency error: " << s.localConsistencyError << "\n";
  };
  std::cout << "mesh: " << args.Positional()[0] << " (" << nf << " faces)\n"
            << "candidate: " << args.Positional()[1] << "\n"
            << "references: " << references.size() << "\n";
  print(mean, "");
  if (args.Has("per-reference"))
  {
    for (size_t i = 0; i < each.size(); ++i)
    {
      std::cout << "reference " << args.Positional()[i + 2] << ":\n";
      print(each[i], "  ");
    }
  }
  return 0;
}

} // namespace tool
} // namespace partaware

namespace partaware
{
namespace tool
{
int CommandSegment(int, char**)
{
  throw std::runtime_error("segment: under construction");
}
}
}
