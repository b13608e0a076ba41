// partaware sample: max-min sampling under the part-aware metric (paper §5.3).
#include "PartAwareCommands.h"
#include "PartAwareIO.h"
#include "PartAwarePipeline.h"
#include "PartAwareRender.h"

#include "vtkPartAwareSampleTessellation.h"
#include "vtkPartAwareSampling.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <iostream>

namespace partaware
{
namespace tool
{

namespace
{
/// Regions in distinct colours with black borders and the samples as dots.
RenderPanel SamplingPanel(vtkPartAwareSampling* sampling, const std::string& title)
{
  RenderPanel panel;
  panel.mesh = sampling->GetOutput(0);
  panel.mode = RenderPanel::Mode::Labels;
  panel.arrayName = "PartAwareSampleRegion";
  panel.points = sampling->GetOutput(1);
  panel.pointColor[0] = 0.0;
  panel.pointColor[1] = 0.0;
  panel.pointColor[2] = 0.0;
  panel.title = title;
  return panel;
}
} // namespace

int CommandSample(int argc, char** argv)
{
  std::string help = R"(Usage: partaware sample MESH [--count N | --rate R] --out OUT.vtp [options]

Max-min (farthest-point) sampling of the faces of MESH under the part-aware metric (paper §5.3):
each new sample is the face farthest, in the metric, from all samples so far (incremental
multi-source Dijkstra on the dual graph). With the sampling preset (alpha 0.01, gamma 0.99) the
samples gather near part boundaries, even flat ones; with --metric geodesic they spread evenly.
Deterministic: the first sample is --first F or the face farthest from face 0; ties go to the
lowest face id; every connected component gets a seed first.

Samples (one of; default --rate 0.1):
  --count N           number of samples, 1..#faces
  --rate R            fraction of the faces, in (0, 1]: round(R * #faces), at least 1 (the paper
                      samples 10 %)
Required:
  --out FILE          the mesh with cell arrays PartAwareSample (1 on samples),
                      PartAwareSampleRegion (index of the nearest sample, in sampling order: its
                      metric Voronoi region) and PartAwareSampleDistance (metric distance to it)
Options:
  --first F           the first sample's face id (default: automatic, see above)
  --samples FILE      the samples as points at their face centroids (.vtp), with point arrays
                      FaceId, SampleOrder and SelectionDistance (covering radius when chosen)
  --tessellation FILE a triangle mesh over the samples: the dual of their regions (one triangle
                      where three regions meet at a mesh vertex, ear-clipped polygons where 4+ meet,
                      oriented like the surface, duplicates removed; holes where a region
                      appears twice around a vertex)
  --png FILE          picture: the regions in distinct colours with black borders, samples as
                      black dots
  --compare-geodesic  the picture gets a second panel: geodesic max-min sampling, same count
  --size WxH, --view V, --up A   picture size and camera (see partaware render --help)
  --quiet             no progress line
Prints the number of faces, samples and connected components, the first sample, the covering
radius (the largest metric distance of a face to its nearest sample) and the metric; with
--tessellation its vertex and triangle counts (triple points, polygons, skipped vertices,
duplicates).

)";
  help += MetricOptionsHelp("sampling");
  help += R"(
Exit status: 0 success, 1 failure (unreadable mesh, more samples than faces, fewer samples than
connected components, missing output folder...), 2 usage error. Nothing is written when the mesh
cannot be read or the sampling fails.
)";
  std::set<std::string> valued = { "count", "rate", "first", "out", "samples", "tessellation",
    "png", "size", "view", "up" };
  AddMetricOptions(valued);
  Arguments args(argc, argv, 2, valued, { "help", "quiet", "compare-geodesic" });
  if (args.Has("help"))
  {
    std::cout << help;
    return 0;
  }
  if (args.Positional().size() != 1)
    throw UsageError("sample takes exactly one MESH");
  if (!args.Has("out"))
    throw UsageError("--out is required");
  if (args.Has("count") && args.Has("rate"))
    throw UsageError("give either --count or --rate");
  if (args.Has("compare-geodesic") && !args.Has("png"))
    throw UsageError("--compare-geodesic needs --png");
  const std::string meshPath = args.Positional()[0];
  const int count = args.GetInt("count", 0, 1, 1 << 30);
  const double rate = args.GetDouble("rate", 0.1, 1e-9, 1.0);
  const int first = args.GetInt("first", -1, 0, 1 << 30);
  const MetricSettings metric = ParseMetricOptions(args, "sampling");
  const RenderOptions render = ParseRenderOptions(args);
  if (args.Has("png") && Extension(args.Get("png")) != "png")
    throw UsageError("--png must name a .png file");
  for (const char* o : { "out", "samples", "tessellation", "png" })
    if (args.Has(o))
      CheckOutputPath(args.Get(o), meshPath);
  if (args.Has("png"))
    RequireXDisplay();

  vtkSmartPointer<vtkPolyData> input = ReadMesh(meshPath);
  PipelineMonitor monitor(args.Has("quiet"));
  MetricPipeline pipeline(input, metric, monitor);
  auto configure = [&](vtkPartAwareSampling* s) {
    s->SetInputConnection(pipeline.Output());
    s->SetNumberOfSamples(count);
    s->SetSamplingRate(rate);
    s->SetFirstSample(first);
    ApplyVsiWeighting(s, metric);
  };
  vtkNew<vtkPartAwareSampling> sampling;
  configure(sampling);
  sampling->SetWeights(
    metric.weights.geodesic, metric.weights.angular, metric.weights.vsi, metric.weights.sdf);
  monitor.Watch(sampling, "sampling");
  sampling->Update();
  monitor.EndLine();
  monitor.ThrowIfFailed();
  vtkNew<vtkPartAwareSampleTessellation> tessellation;
  if (args.Has("tessellation"))
  {
    tessellation->SetInputConnection(sampling->GetOutputPort(0));
    monitor.Watch(tessellation, "tessellation");
    tessellation->Update();
    monitor.EndLine();
    monitor.ThrowIfFailed();
  }
  vtkNew<vtkPartAwareSampling> geodesic;
  if (args.Has("compare-geodesic"))
  {
    configure(geodesic);
    geodesic->SetNumberOfSamples(sampling->GetNumberOfSamplesTaken());
    geodesic->SetWeightsToGeodesic();
    monitor.Watch(geodesic, "geodesic sampling");
    geodesic->Update();
    monitor.EndLine();
    monitor.ThrowIfFailed();
  }

  vtkPolyData* samples = sampling->GetOutput(1);
  double radius[2];
  sampling->GetOutput(0)->GetCellData()->GetArray("PartAwareSampleDistance")->GetRange(radius);
  std::cout << "faces: " << sampling->GetOutput(0)->GetNumberOfCells()
            << "\nsamples: " << sampling->GetNumberOfSamplesTaken()
            << "\ncomponents: " << sampling->GetNumberOfComponents()
            << "\nfirst sample: " << static_cast<int>(samples->GetPointData()->GetArray("FaceId")->GetTuple1(0))
            << "\ncovering radius: " << radius[1]
            << "\nmetric: " << metric.name << " (alpha " << metric.weights.geodesic << " beta "
            << metric.weights.angular << " gamma " << metric.weights.vsi << " delta "
            << metric.weights.sdf << ")\n";
  WriteMesh(sampling->GetOutput(0), args.Get("out"), meshPath);
  std::cout << "wrote: " << args.Get("out") << "\n";
  if (args.Has("samples"))
  {
    WriteMesh(samples, args.Get("samples"), meshPath);
    std::cout << "wrote: " << args.Get("samples") << "\n";
  }
  if (args.Has("tessellation"))
  {
    std::cout << "tessellation: " << tessellation->GetOutput()->GetNumberOfPoints()
              << " vertices, " << tessellation->GetOutput()->GetNumberOfCells()
              << " triangles (" << tessellation->GetNumberOfTripleVertices()
              << " triple points, " << tessellation->GetNumberOfPolygonVertices()
              << " polygons, " << tessellation->GetNumberOfSkippedVertices() << " skipped, "
              << tessellation->GetNumberOfDuplicateTriangles() << " duplicates)\n";
    WriteMesh(tessellation->GetOutput(), args.Get("tessellation"), meshPath);
    std::cout << "wrote: " << args.Get("tessellation") << "\n";
  }
  if (args.Has("png"))
  {
    std::vector<RenderPanel> panels = { SamplingPanel(sampling, "") };
    if (args.Has("compare-geodesic"))
    {
      panels[0].title = (metric.name == "sampling" ? std::string("part-aware (sampling preset)")
                                                    : metric.name) + " max-min sampling";
      panels.push_back(SamplingPanel(geodesic, "geodesic max-min sampling"));
    }
    RenderToPng(panels, render, args.Get("png"));
    std::cout << "wrote: " << args.Get("png") << "\n";
  }
  return 0;
}

} // namespace tool
} // namespace partaware
