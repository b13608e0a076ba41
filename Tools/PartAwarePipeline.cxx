#include "PartAwarePipeline.h"

#include "vtkPartAwareMetricFilter.h"

#include "vtkPartAwareReferencePoints.h"
#include "vtkPartAwareVolumetricShapeImage.h"

#include <vtkAlgorithmOutput.h>
#include <vtkCellArray.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTriangleFilter.h>
#include <vtkTrivialProducer.h>

#include <cstdio>
#include <sstream>

namespace partaware
{
namespace tool
{

std::string MetricOptionsHelp(const std::string& defaultMetric)
{
  return R"(Metric (paper §4.4):
  --metric NAME       a preset (default )" +
    defaultMetric + R"():
                        part-aware / segmentation  alpha 0.01  beta 0.195 gamma 0.795 (§5.1)
                        registration               alpha 0.1   beta 0     gamma 0.9   (§5.2)
                        sampling                   alpha 0.01  beta 0     gamma 0.99  (§5.3)
                        retrieval                  alpha 0.02  beta 0     gamma 0.98  (§5.4)
                        geodesic                   alpha 1
                        geodesic-angular           alpha 0.2   beta 0.8
                        sdf                        delta 1 (SDF distance, Fig. 7)
  --alpha A --beta B --gamma C --delta D
                      explicit weights in [0,1] summing to 1, instead of --metric (the ones
                      not given are 0)
)" + RayCastingOptionsHelp();
}

std::string RayCastingOptionsHelp(const std::string& defaultVsiWeighting)
{
  const auto mark = [&](const char* name) {
    return defaultVsiWeighting == name ? std::string(" (default)") : std::string();
  };
  return R"(  --threads N         OpenMP threads (default 0 = all cores; results do not depend on it)
  --backend B         ray casting: embree (default) or vtk (vtkStaticCellLocator)
  --rays N            reference-point rays per face (default 31)
  --smoothing N       reference-point smoothing passes (default 20)
  --directions M      VSI ray directions, even (default 100)
  --vsi-weighting W   outlier weighting of the VSI difference (§4.3), default )" +
    defaultVsiWeighting + R"(:
                      clipped)" + mark("clipped") + R"(: a Gaussian fitted to the squared reach
                        differences of all edges, values above mean + 2 sd clipped to it,
                        then averaged;
                      global)" + mark("global") + R"(: the same fit, values above dropped;
                      per-edge: one Gaussian per edge, values above dropped (the paper's
                        most literal reading);
                      none: plain mean (its T-shape contours bunch on the flat boundary,
                        Fig. 1d)
  --vsi-median N      passes of the per-pair median filter of the reaches over each face and
                      its neighbours before differencing, 0-5 (default 0): removes single-face
                      spikes (a ray pair through a gap), keeps part boundaries in place
  --vsi-clip-slope S  clipped only: a squared difference d above the limit L counts as
                      L + S (d - L), S in [0, 1] (default 0 = hard clip, 1 = no clip)
  --vsi-subset S      ray-cast VSIs for one reference point per grid cell of size S (fraction of
                      the bounding-box diagonal) and interpolate the rest (default 0 = all)
)";
}

void AddMetricOptions(std::set<std::string>& valued)
{
  for (const char* o : { "metric", "alpha", "beta", "gamma", "delta" })
    valued.insert(o);
  AddRayCastingOptions(valued);
}

void AddRayCastingOptions(std::set<std::string>& valued)
{
  for (const char* o :
    { "threads", "backend", "rays", "smoothing", "directions", "vsi-subset", "vsi-weighting",
      "vsi-median", "vsi-clip-slope" })
    valued.insert(o);
}

int ParseBackend(const std::string& name)
{
  if (name == "embree")
    return 0;
  if (name == "vtk")
    return 1;
  throw UsageError("--backend must be embree or vtk, not '" + name + "'");
}

MetricSettings ParseMetricOptions(const Arguments& args, const std::string& defaultMetric)
{
  MetricSettings s;
  s.name = args.Get("metric", defaultMetric);
  try
  {
    s.weights = MetricWeights::Preset(s.name);
  }
  catch (const std::invalid_argument& e)
  {
    throw UsageError(e.what());
  }
  const bool explicitWeights =
    args.Has("alpha") || args.Has("beta") || args.Has("gamma") || args.Has("delta");
  if (explicitWeights)
  {
    if (args.Has("metric"))
      throw UsageError("give either --metric or explicit --alpha/--beta/--gamma/--delta");
    s.name = "custom";
    s.weights.geodesic = args.GetDouble("alpha", 0.0, -1e300, 1e300);
    s.weights.angular = args.GetDouble("beta", 0.0, -1e300, 1e300);
    s.weights.vsi = args.GetDouble("gamma", 0.0, -1e300, 1e300);
    s.weights.sdf = args.GetDouble("delta", 0.0, -1e300, 1e300);
    const std::string invalid = s.weights.Validate();
    if (!invalid.empty())
      throw UsageError(invalid);
  }
  ParseRayCastingOptions(args, s);
  return s;
}

void ParseRayCastingOptions(const Arguments& args, MetricSettings& s, const char* defaultVsiWeighting)
{
  s.threads = args.GetInt("threads", 0, 0, 1024);
  s.backend = ParseBackend(args.Get("backend", "embree"));
  s.rays = args.GetInt("rays", 31, 1, 1000);
  s.smoothing = args.GetInt("smoothing", 20, 0, 1000);
  s.directions = args.GetInt("directions", 100, 2, 2000);
  if (s.directions % 2)
    throw UsageError("--directions must be even (antipodal pairs)");
  s.subset = args.GetDouble("vsi-subset", 0.0, 0.0, 1.0);
  const std::string vw = args.Get("vsi-weighting", defaultVsiWeighting);
  if (vw == "per-edge")
    s.vsiWeighting = 0;
  else if (vw == "global")
    s.vsiWeighting = 1;
  else if (vw == "none")
    s.vsiWeighting = 2;
  else if (vw == "clipped")
    s.vsiWeighting = 3;
  else
    throw UsageError("--vsi-weighting must be clipped, global, per-edge or none");
  s.vsiMedian = args.GetInt("vsi-median", VsiWeightParameters().medianRings, 0, 5);
  s.vsiClipSlope = args.GetDouble("vsi-clip-slope", VsiWeightParameters().clipSlope, 0.0, 1.0);
}

void ApplyVsiWeighting(vtkPartAwareMetricFilter* filter, const MetricSettings& settings)
{
  filter->SetVsiWeighting(settings.vsiWeighting);
  filter->SetVsiMedianPasses(settings.vsiMedian);
  filter->SetVsiClipSlope(settings.vsiClipSlope);
}

RenderOptions ParseRenderOptions(const Arguments& args)
{
  RenderOptions r;
  if (args.Has("size"))
  {
    int w = 0, h = 0;
    char x = 0, extra = 0;
    const std::string v = args.Get("size");
    if (std::sscanf(v.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X'))
      throw UsageError("--size needs WIDTHxHEIGHT, e.g. 800x800, not '" + v + "'");
    if (w < 16 || h < 16 || w > 8192 || h > 8192)
      throw UsageError("--size must be within 16..8192 pixels per side");
    r.width = w;
    r.height = h;
  }
  r.view = args.Get("view", "iso");
  r.up = args.Get("up", "y");
  if (r.up != "x" && r.up != "y" && r.up != "z")
    throw UsageError("--up must be x, y or z");
  const std::set<std::string> views = { "iso", "x", "-x", "y", "-y", "z", "-z" };
  if (!views.count(r.view))
    throw UsageError("--view must be one of iso, x, -x, y, -y, z, -z");
  return r;
}

MetricPipeline::MetricPipeline(
  vtkPolyData* input, const MetricSettings& settings, PipelineMonitor& monitor)
{
  this->Producer = vtkSmartPointer<vtkTrivialProducer>::New();
  this->Producer->SetOutput(input);
  if (settings.weights.vsi > 0 || settings.weights.sdf > 0)
  {
    this->Refs = vtkSmartPointer<vtkPartAwareReferencePoints>::New();
    this->Refs->SetInputConnection(this->Producer->GetOutputPort());
    this->Refs->SetNumberOfThreads(settings.threads);
    this->Refs->SetRayCastingBackend(settings.backend);
    this->Refs->SetNumberOfRays(settings.rays);
    this->Refs->SetSmoothingIterations(settings.smoothing);
    monitor.Watch(this->Refs, "reference points");
  }
  if (settings.weights.vsi > 0)
  {
    this->Vsi = vtkSmartPointer<vtkPartAwareVolumetricShapeImage>::New();
    this->Vsi->SetInputConnection(this->Refs->GetOutputPort(0));
    this->Vsi->SetNumberOfThreads(settings.threads);
    this->Vsi->SetRayCastingBackend(settings.backend);
    this->Vsi->SetNumberOfDirections(settings.directions);
    this->Vsi->SetSubsetCellSize(settings.subset);
    monitor.Watch(this->Vsi, "volumetric shape images");
  }
}

MetricPipeline::~MetricPipeline() = default;

vtkAlgorithmOutput* MetricPipeline::Output()
{
  if (this->Vsi)
    return this->Vsi->GetOutputPort(0);
  if (this->Refs)
    return this->Refs->GetOutputPort(0);
  return this->Producer->GetOutputPort();
}

vtkSmartPointer<vtkPolyData> FaceCentroids(vtkPolyData* mesh, const std::vector<int>& faces)
{
  auto out = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> verts;
  for (int f : faces)
  {
    if (f < 0 || f >= mesh->GetNumberOfCells())
      continue;
    vtkIdType npts;
    const vtkIdType* ids;
    mesh->GetCellPoints(f, npts, ids);
    double c[3] = { 0, 0, 0 };
    for (vtkIdType k = 0; k < npts; ++k)
    {
      double p[3];
      mesh->GetPoint(ids[k], p);
      for (int d = 0; d < 3; ++d)
        c[d] += p[d] / npts;
    }
    const vtkIdType id = pts->InsertNextPoint(c);
    verts->InsertNextCell(1, &id);
  }
  out->SetPoints(pts);
  out->SetVerts(verts);
  return out;
}

int NearestFace(vtkPolyData* mesh, const double point[3])
{
  int best = -1;
  double bestDistance = 0;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    vtkIdType npts;
    const vtkIdType* ids;
    mesh->GetCellPoints(c, npts, ids);
    if (npts == 0)
      continue;
    double centroid[3] = { 0, 0, 0 };
    for (vtkIdType k = 0; k < npts; ++k)
    {
      double p[3];
      mesh->GetPoint(ids[k], p);
      for (int d = 0; d < 3; ++d)
        centroid[d] += p[d] / npts;
    }
    const double d2 = vtkMath::Distance2BetweenPoints(centroid, point);
    if (best < 0 || d2 < bestDistance)
    {
      best = static_cast<int>(c);
      bestDistance = d2;
    }
  }
  return best;
}

int ToTriangleMeshForInfo(vtkPolyData* pd, TriangleMesh& mesh)
{
  int split = 0;
  std::vector<std::array<int, 3>> tris;
  vtkCellArray* polys = pd->GetPolys();
  vtkIdType npts;
  const vtkIdType* ids;
  for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
  {
    if (npts < 3)
      continue;
    if (npts > 3)
      ++split;
    for (vtkIdType k = 1; k + 1 < npts; ++k)
      tris.push_back({ int(ids[0]), int(ids[k]), int(ids[k + 1]) });
  }
  split += static_cast<int>(pd->GetNumberOfStrips());
  if (pd->GetNumberOfStrips() > 0)
  {
    vtkNew<vtkPolyData> strips;
    strips->SetPoints(pd->GetPoints());
    strips->SetStrips(pd->GetStrips());
    vtkNew<vtkTriangleFilter> tf;
    tf->SetInputData(strips);
    tf->Update();
    vtkCellArray* t = tf->GetOutput()->GetPolys();
    for (t->InitTraversal(); t->GetNextCell(npts, ids);)
      tris.push_back({ int(ids[0]), int(ids[1]), int(ids[2]) });
  }
  mesh.vertices.resize(pd->GetNumberOfPoints(), 3);
  for (vtkIdType v = 0; v < pd->GetNumberOfPoints(); ++v)
  {
    double p[3];
    pd->GetPoint(v, p);
    mesh.vertices.row(v) << p[0], p[1], p[2];
  }
  mesh.faces.resize(static_cast<Eigen::Index>(tris.size()), 3);
  for (size_t f = 0; f < tris.size(); ++f)
    mesh.faces.row(f) << tris[f][0], tris[f][1], tris[f][2];
  return split;
}

} // namespace tool
} // namespace partaware
