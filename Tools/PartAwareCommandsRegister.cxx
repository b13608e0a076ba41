// partaware register: vertex correspondence between two meshes (paper §5.2).
#include "PartAwareCommands.h"
#include "PartAwareIO.h"
#include "PartAwarePipeline.h"
#include "PartAwareRender.h"

#include "vtkPartAwareRegistration.h"

#include <vtkAlgorithm.h>
#include <vtkAlgorithmOutput.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <iostream>

namespace partaware
{
namespace tool
{

namespace
{

/// RGB of every vertex of `mesh` from its normalised position in the bounding box (a smooth
/// function of position: red along x, green along y, blue along z).
vtkSmartPointer<vtkUnsignedCharArray> PositionColours(vtkPolyData* mesh)
{
  double b[6];
  mesh->GetBounds(b);
  auto colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colours->SetName("CorrespondenceColour");
  colours->SetNumberOfComponents(3);
  colours->SetNumberOfTuples(mesh->GetNumberOfPoints());
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    for (int c = 0; c < 3; ++c)
    {
      const double extent = b[2 * c + 1] - b[2 * c];
      const double t = extent > 0 ? (p[c] - b[2 * c]) / extent : 0.5;
      colours->SetComponent(i, c, std::round(40 + 215 * std::clamp(t, 0.0, 1.0)));
    }
  }
  return colours;
}

} // namespace

int CommandRegister(int argc, char** argv)
{
  std::string help = R"(Usage: partaware register SOURCE TARGET [options] (--out OUT | --png OUT.png)

Finds, for every vertex of the SOURCE mesh, the corresponding vertex of the TARGET mesh by
spectral registration with the part-aware metric on vertices (paper §5.2; vtkPartAwareRegistration):
edge weights alpha * edge length + gamma * VSI difference of the two vertices (vertex VSI = the
area-weighted mean of the one-ring faces' VSIs), distances from farthest-point landmark vertices,
Gaussian affinity, the leading non-trivial eigenvectors (Nyström) scaled by the square roots of
their eigenvalues (Jain & Zhang 2007), then all sign flips (and swapped orders of eigenvectors
with near-equal eigenvalues) as starts of a trimmed orthogonal ICP of the two embeddings; each
source vertex takes the nearest target vertex of the aligned embeddings. Both meshes must be
closed triangle meshes of one connected component.

Options:
  --alpha A --gamma C  metric weights in [0,1] with A + C = 1 (default 0.1 and 0.9, the paper's
                      registration setting; --gamma 0 --alpha 1 is the geodesic-only baseline
                      and needs no ray casting). --metric NAME takes a preset instead; only
                      presets without angular and SDF terms are allowed (registration, geodesic)
  --landmarks S       landmark vertices per mesh for Nyström (default 300; a mesh with at most S
                      vertices is decomposed exactly)
  --dimension K       embedding dimension, 1..10 (default 6; the sign search tries 2^K starts)
  --sigma X           affinity width as a multiple of the mean landmark distance (default 1;
                      halved, at most 3 times, when it is too wide for the shapes: the width
                      used is printed)
  --iterations N      final ICP iterations (default 30)
  --trim F            fraction of the pairs each ICP iteration fits, 0.05..1 (default 0.9)
  --out FILE          the source mesh with point arrays CorrespondingVertex (target vertex id),
                      CorrespondenceDistance (embedding-space residual) and CorrespondenceColour
                      (the colour of the corresponding target vertex, as in the picture)
  --png FILE          the two meshes side by side, source left, target right: the target
                      coloured by normalised position in its bounding box (red along x, green
                      along y, blue along z), each source vertex in the colour of its
                      corresponding target vertex
  --size WxH, --view V, --up A   panel size and camera (see partaware render --help)
  --quiet             no progress line
  --threads N         OpenMP threads (default 0 = all cores; results do not depend on it)
  --backend B         ray casting: embree (default) or vtk (vtkStaticCellLocator)
  --rays N            reference-point rays per face (default 31)
  --smoothing N       reference-point smoothing passes (default 20)
  --directions M      VSI ray directions, even (default 100)
  --vsi-subset S      ray-cast VSIs for one reference point per grid cell of size S (fraction of
                      the bounding-box diagonal) and interpolate the rest (default 0 = all)
The VSI difference of two vertices uses the global Gaussian outlier weighting (§4.3; the
--vsi-weighting option of the other commands is not offered) and enters as its square root.
Printed: vertex counts, metric, kernel width used, candidates, ICP iterations, trimmed RMS residual, the mean
CorrespondenceDistance, and how many distinct target vertices are used.
Exit status: 0 success, 1 failure (unreadable mesh, not a triangle mesh, several connected
components, missing output folder...), 2 usage error. Nothing is written on failure.
)";
  std::set<std::string> valued = { "out", "png", "size", "view", "up", "landmarks", "dimension",
    "sigma", "iterations", "trim" };
  AddMetricOptions(valued);
  Arguments args(argc, argv, 2, valued, { "help", "quiet" });
  if (args.Has("help"))
  {
    std::cout << help;
    return 0;
  }
  if (args.Positional().size() != 2)
    throw UsageError("register takes exactly two meshes, SOURCE and TARGET");
  if (!args.Has("out") && !args.Has("png"))
    throw UsageError("give at least one of --out, --png");
  for (const char* o : { "vsi-weighting", "vsi-median", "vsi-clip-slope" })
    if (args.Has(o))
      throw UsageError(std::string("register uses the global VSI weighting; --") + o +
        " is not an option here");
  if (args.Has("beta") || args.Has("delta"))
    throw UsageError("register has no angular or SDF term: use --alpha and --gamma only");
  const MetricSettings metric = ParseMetricOptions(args, "registration");
  if (metric.weights.angular != 0.0 || metric.weights.sdf != 0.0)
    throw UsageError("the metric '" + metric.name +
      "' has an angular or SDF term, which the vertex metric does not have (use registration, "
      "geodesic, or --alpha/--gamma)");
  const RenderOptions render = ParseRenderOptions(args);
  const int landmarks = args.GetInt("landmarks", 300, 1, 100000);
  const int dimension = args.GetInt("dimension", 6, 1, 10);
  const double sigma = args.GetDouble("sigma", 1.0, 0.001, 100.0);
  const int iterations = args.GetInt("iterations", 30, 0, 1000);
  const double trim = args.GetDouble("trim", 0.9, 0.05, 1.0);
  const std::string sourcePath = args.Positional()[0], targetPath = args.Positional()[1];
  for (const char* o : { "out", "png" })
    if (args.Has(o))
    {
      CheckOutputPath(args.Get(o), sourcePath);
      CheckOutputPath(args.Get(o), targetPath);
    }
  if (args.Has("png"))
    RequireXDisplay();

  vtkSmartPointer<vtkPolyData> source = ReadMesh(sourcePath);
  vtkSmartPointer<vtkPolyData> target = ReadMesh(targetPath);
  PipelineMonitor monitor(args.Has("quiet"));
  MetricPipeline sourcePipeline(source, metric, monitor);
  MetricPipeline targetPipeline(target, metric, monitor);
  vtkNew<vtkPartAwareRegistration> reg;
  reg->SetSourceConnection(sourcePipeline.Output());
  reg->SetTargetConnection(targetPipeline.Output());
  reg->SetAlpha(metric.weights.geodesic);
  reg->SetGamma(metric.weights.vsi);
  reg->SetNumberOfLandmarks(landmarks);
  reg->SetEmbeddingDimension(dimension);
  reg->SetSigmaScale(sigma);
  reg->SetMaximumIterations(iterations);
  reg->SetTrimFraction(trim);
  reg->SetNumberOfThreads(metric.threads);
  monitor.Watch(reg, "registration");
  reg->Update();
  monitor.EndLine();
  monitor.ThrowIfFailed();

  vtkPolyData* out = reg->GetOutput(0);
  vtkDataArray* corresponding = out->GetPointData()->GetArray("CorrespondingVertex");
  vtkDataArray* distance = out->GetPointData()->GetArray("CorrespondenceDistance");
  if (!corresponding || !distance)
    throw std::runtime_error("the registration produced no CorrespondingVertex array");
  vtkAlgorithmOutput* targetPort = targetPipeline.Output();
  vtkPolyData* targetMesh = vtkPolyData::SafeDownCast(
    targetPort->GetProducer()->GetOutputDataObject(targetPort->GetIndex()));
  const vtkSmartPointer<vtkUnsignedCharArray> targetColours = PositionColours(targetMesh);
  vtkNew<vtkUnsignedCharArray> sourceColours;
  sourceColours->SetName("CorrespondenceColour");
  sourceColours->SetNumberOfComponents(3);
  sourceColours->SetNumberOfTuples(out->GetNumberOfPoints());
  double meanDistance = 0.0;
  std::vector<char> used(targetMesh->GetNumberOfPoints(), 0);
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    const vtkIdType t = static_cast<vtkIdType>(corresponding->GetTuple1(i));
    for (int c = 0; c < 3; ++c)
      sourceColours->SetComponent(i, c, targetColours->GetComponent(t, c));
    meanDistance += distance->GetTuple1(i) / out->GetNumberOfPoints();
    used[t] = 1;
  }
  vtkNew<vtkPolyData> result;
  result->ShallowCopy(out);
  result->GetPointData()->AddArray(sourceColours);
  std::cout << "source vertices: " << out->GetNumberOfPoints()
            << "\ntarget vertices: " << targetMesh->GetNumberOfPoints() << "\nmetric: "
            << metric.name << " (alpha " << metric.weights.geodesic << " gamma "
            << metric.weights.vsi << ")\nkernel width: " << reg->GetSigmaScaleUsed()
            << " x mean distance\ncandidates: " << reg->GetNumberOfCandidates()
            << "\nicp iterations: " << reg->GetNumberOfIterations()
            << "\ntrimmed rms residual: " << reg->GetTrimmedResidual()
            << "\nmean correspondence distance: " << meanDistance
            << "\ntarget vertices used: " << std::count(used.begin(), used.end(), 1) << "\n";
  if (args.Has("out"))
  {
    WriteMesh(result, args.Get("out"), sourcePath);
    std::cout << "wrote: " << args.Get("out") << "\n";
  }
  if (args.Has("png"))
  {
    vtkNew<vtkPolyData> coloredTarget;
    coloredTarget->ShallowCopy(targetMesh);
    coloredTarget->GetPointData()->AddArray(targetColours);
    RenderPanel left, right;
    left.mesh = result.GetPointer();
    left.mode = right.mode = RenderPanel::Mode::PointColours;
    left.arrayName = right.arrayName = "CorrespondenceColour";
    left.title = "source";
    right.mesh = coloredTarget.GetPointer();
    right.title = "target";
    RenderToPng({ left, right }, render, args.Get("png"));
    std::cout << "wrote: " << args.Get("png") << "\n";
  }
  return 0;
}

} // namespace tool
} // namespace partaware
