// partaware segment and partaware evaluate.
#include "PartAwareCommands.h"
#include "PartAwareIO.h"
#include "PartAwarePipeline.h"
#include "PartAwareRender.h"

#include "PartAwareMeshAdapter.h"
#include "SegIO.h"
#include "SegmentationEvaluation.h"

#include "vtkPartAwareSegmentation.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>

#include <vtkNew.h>
#include <vtkPolyData.h>

#include <cmath>
#include <iomanip>
#include <iostream>

namespace partaware
{
namespace tool
{

int CommandSegment(int argc, char** argv)
{
  std::string help = R"(Usage: partaware segment MESH --seg OUT.seg [options]

Cuts MESH into parts (paper §5.1) and writes one part id per line, in the mesh's face order (the
Princeton Segmentation Benchmark's .seg format).

Options:
  --parts K           number of parts (default 0 = automatic, within [2, --max-parts])
  --max-parts K       upper bound of the automatic choice (default 10)
  --method M          spectral (default: Liu & Zhang 2004, Nyström, k-means, minimum-cut
                      refinement of the boundaries) or fuzzy (Katz & Tal 2003: fuzzy
                      memberships, minimum cut inside the fuzzy region)
  --landmarks S       landmark faces for Nyström / fuzzy representatives (default 200)
  --sigma X           spectral affinity width as a multiple of the mean distance (default 0.3)
  --no-refine         spectral: skip the minimum-cut boundary refinement
  --epsilon E         fuzzy: fuzzy-region width (default 0.05)
  --out FILE          the mesh with the cell array PartId (and PartMembership, FuzzyRegion for
                      the fuzzy method)
  --png FILE          picture of the parts in distinct colours with their boundaries
  --size WxH, --view V, --up A   picture size and camera (see partaware render --help)
  --quiet             no progress line
)";
  help += MetricOptionsHelp("part-aware");
  help += R"(
Exit status: 0 success, 1 failure (unreadable mesh, K larger than the number of faces, missing
output folder...), 2 usage error.
)";
  std::set<std::string> valued = { "seg", "out", "png", "size", "view", "up", "parts",
    "max-parts", "method", "landmarks", "sigma", "epsilon" };
  AddMetricOptions(valued);
  Arguments args(argc, argv, 2, valued, { "help", "quiet", "no-refine" });
  if (args.Has("help"))
  {
    std::cout << help;
    return 0;
  }
  if (args.Positional().size() != 1)
    throw UsageError("segment takes exactly one MESH");
  if (!args.Has("seg") && !args.Has("out") && !args.Has("png"))
    throw UsageError("give at least one of --seg, --out, --png");
  const std::string meshPath = args.Positional()[0];
  const MetricSettings metric = ParseMetricOptions(args, "part-aware");
  const RenderOptions render = ParseRenderOptions(args);
  const std::string method = args.Get("method", "spectral");
  if (method != "spectral" && method != "fuzzy")
    throw UsageError("--method must be spectral or fuzzy");
  for (const char* o : { "seg", "out", "png" })
    if (args.Has(o))
      CheckOutputPath(args.Get(o), meshPath);
  if (args.Has("png"))
    RequireXDisplay();

  vtkSmartPointer<vtkPolyData> input = ReadMesh(meshPath);
  PipelineMonitor monitor(args.Has("quiet"));
  MetricPipeline pipeline(input, metric, monitor);
  vtkNew<vtkPartAwareSegmentation> seg;
  seg->SetInputConnection(pipeline.Output());
  seg->SetWeights(
    metric.weights.geodesic, metric.weights.angular, metric.weights.vsi, metric.weights.sdf);
  seg->SetMethod(method == "spectral" ? vtkPartAwareSegmentation::SPECTRAL
                                      : vtkPartAwareSegmentation::FUZZY);
  seg->SetNumberOfParts(args.GetInt("parts", 0, 0, 256));
  seg->SetMaxParts(args.GetInt("max-parts", 10, 2, 256));
  seg->SetNumberOfLandmarks(args.GetInt("landmarks", 200, 1, 100000));
  seg->SetSigmaScale(args.GetDouble("sigma", 0.3, 0.001, 100.0));
  seg->SetRefineBoundaries(!args.Has("no-refine"));
  seg->SetFuzzyEpsilon(args.GetDouble("epsilon", 0.05, 0.0, 0.5));
  seg->SetNumberOfThreads(metric.threads);
  ApplyVsiWeighting(seg, metric);
  monitor.Watch(seg, "segmentation");
  seg->Update();
  monitor.EndLine();
  monitor.ThrowIfFailed();
  vtkPolyData* out = seg->GetOutput();
  vtkDataArray* ids = out->GetCellData()->GetArray("PartId");
  if (!ids)
    throw std::runtime_error("the segmentation produced no PartId array");
  if (args.Has("seg") && ids->GetNumberOfTuples() != input->GetNumberOfCells())
    throw std::runtime_error(
      "the segmentation refers to a triangulation of the mesh, not to its faces; .seg output "
      "needs a triangle mesh (use --out for the triangulated mesh with its PartId array)");
  std::vector<int> labels(ids->GetNumberOfTuples());
  for (vtkIdType i = 0; i < ids->GetNumberOfTuples(); ++i)
    labels[i] = static_cast<int>(ids->GetTuple1(i));
  std::cout << "faces: " << labels.size() << "\nparts: " << seg->GetNumberOfPartsFound()
            << "\nmethod: " << method << "\nmetric: " << metric.name << " (alpha "
            << metric.weights.geodesic << " beta " << metric.weights.angular << " gamma "
            << metric.weights.vsi << " delta " << metric.weights.sdf << ")\n";
  if (method == "fuzzy")
    std::cout << "fuzzy region: " << seg->GetNumberOfFuzzyFaces() << " faces, "
              << 100.0 * seg->GetFuzzyAreaFraction() << "% of the area\n";
  if (args.Has("seg"))
  {
    WriteSegFile(args.Get("seg"), labels);
    std::cout << "wrote: " << args.Get("seg") << "\n";
  }
  if (args.Has("out"))
  {
    WriteMesh(out, args.Get("out"), meshPath);
    std::cout << "wrote: " << args.Get("out") << "\n";
  }
  if (args.Has("png"))
  {
    RenderPanel panel;
    panel.mesh = out;
    panel.mode = RenderPanel::Mode::Labels;
    panel.arrayName = "PartId";
    RenderToPng({ panel }, render, args.Get("png"));
    std::cout << "wrote: " << args.Get("png") << "\n";
  }
  return 0;
}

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
