#include "PartAwareCommands.h"

#include "PartAwareIO.h"
#include "PartAwareRender.h"
#include "PartAwarePipeline.h"

#include "vtkPartAwareDistance.h"
#include "vtkPartAwareReferencePoints.h"
#include "vtkPartAwareVolumetricShapeImage.h"

#include "DualGraph.h"
#include "Mesh.h"
#include "MeshCheck.h"
#include "PartAwareMetric.h"

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkLogger.h>
#include <vtkOutputWindow.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTrivialProducer.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace partaware
{
namespace tool
{

// ---------------------------------------------------------------------------------------------
// Arguments
// ---------------------------------------------------------------------------------------------

Arguments::Arguments(int argc, char** argv, int first, const std::set<std::string>& valued,
  const std::set<std::string>& flags)
{
  for (int i = first; i < argc; ++i)
  {
    std::string a = argv[i];
    if (a.size() > 2 && a.compare(0, 2, "--") == 0)
    {
      std::string name = a.substr(2), value;
      const size_t eq = name.find('=');
      const bool inlineValue = eq != std::string::npos;
      if (inlineValue)
      {
        value = name.substr(eq + 1);
        name = name.substr(0, eq);
      }
      if (valued.count(name))
      {
        if (!inlineValue)
        {
          if (i + 1 >= argc)
            throw UsageError("option --" + name + " needs a value");
          value = argv[++i];
        }
        this->Values[name] = value;
      }
      else if (flags.count(name) && !inlineValue)
      {
        this->Flags.insert(name);
      }
      else
      {
        throw UsageError("unknown option --" + name);
      }
    }
    else if (a.size() > 1 && a[0] == '-' && !(std::isdigit(static_cast<unsigned char>(a[1])) || a[1] == '.'))
    {
      if (a == "-h" && flags.count("help"))
        this->Flags.insert("help");
      else
        throw UsageError("unknown option " + a);
    }
    else
    {
      this->Free.push_back(a);
    }
  }
}

bool Arguments::Has(const std::string& name) const
{
  return this->Values.count(name) || this->Flags.count(name);
}

std::string Arguments::Get(const std::string& name, const std::string& fallback) const
{
  auto it = this->Values.find(name);
  return it == this->Values.end() ? fallback : it->second;
}

double Arguments::GetDouble(const std::string& name, double fallback, double lo, double hi) const
{
  auto it = this->Values.find(name);
  if (it == this->Values.end())
    return fallback;
  char* end = nullptr;
  const double v = std::strtod(it->second.c_str(), &end);
  if (it->second.empty() || *end != '\0' || !std::isfinite(v))
    throw UsageError("--" + name + " needs a number, not '" + it->second + "'");
  if (v < lo || v > hi)
  {
    std::ostringstream msg;
    msg << "--" << name << " = " << v << " is outside [" << lo << ", " << hi << "]";
    throw UsageError(msg.str());
  }
  return v;
}

int Arguments::GetInt(const std::string& name, int fallback, int lo, int hi) const
{
  auto it = this->Values.find(name);
  if (it == this->Values.end())
    return fallback;
  char* end = nullptr;
  const long v = std::strtol(it->second.c_str(), &end, 10);
  if (it->second.empty() || *end != '\0')
    throw UsageError("--" + name + " needs a whole number, not '" + it->second + "'");
  if (v < lo || v > hi)
  {
    std::ostringstream msg;
    msg << "--" << name << " = " << v << " is outside [" << lo << ", " << hi << "]";
    throw UsageError(msg.str());
  }
  return static_cast<int>(v);
}

std::vector<int> Arguments::GetIntList(const std::string& name) const
{
  std::vector<int> out;
  auto it = this->Values.find(name);
  if (it == this->Values.end())
    return out;
  std::stringstream ss(it->second);
  std::string item;
  while (std::getline(ss, item, ','))
  {
    char* end = nullptr;
    const long v = std::strtol(item.c_str(), &end, 10);
    if (item.empty() || *end != '\0')
      throw UsageError("--" + name + " needs whole numbers separated by commas, not '" +
        it->second + "'");
    out.push_back(static_cast<int>(v));
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// PipelineMonitor
// ---------------------------------------------------------------------------------------------

struct PipelineMonitor::State
{
  bool quiet = false;
  bool tty = false;
  std::string errors;
  int lastPercent = -1;
  std::string lastStage;
  bool lineOpen = false;
  std::vector<vtkSmartPointer<vtkCallbackCommand>> commands;
  std::vector<std::string> stages;
};

namespace
{
struct WatchData
{
  PipelineMonitor::State* state;
  std::string stage;
};

void OnEvent(vtkObject*, unsigned long event, void* clientData, void* callData)
{
  auto* w = static_cast<WatchData*>(clientData);
  PipelineMonitor::State* s = w->state;
  if (event == vtkCommand::ErrorEvent)
  {
    if (!s->errors.empty())
      s->errors += "\n";
    s->errors += w->stage + ": " + VtkMessageText(static_cast<const char*>(callData));
  }
  else if (event == vtkCommand::WarningEvent)
  {
    const std::string text = VtkMessageText(static_cast<const char*>(callData));
    if (s->lineOpen)
    {
      std::cerr << "\n";
      s->lineOpen = false;
    }
    std::cerr << "partaware: warning: " << w->stage << ": " << text << "\n";
  }
  else if (event == vtkCommand::ProgressEvent && !s->quiet)
  {
    const double fraction = *static_cast<double*>(callData);
    const int percent = static_cast<int>(fraction * 100.0 + 0.5);
    const int step = s->tty ? 1 : 25;
    if (w->stage != s->lastStage)
    {
      if (s->lineOpen)
        std::cerr << "\n";
      s->lastStage = w->stage;
      s->lastPercent = -100;
      s->lineOpen = false;
    }
    if (percent >= s->lastPercent + step || (percent == 100 && s->lastPercent != 100))
    {
      s->lastPercent = percent;
      if (s->tty)
      {
        std::cerr << "\rpartaware: " << w->stage << " " << std::setw(3) << percent << "%"
                  << std::flush;
        s->lineOpen = true;
        if (percent == 100)
        {
          std::cerr << "\n";
          s->lineOpen = false;
        }
      }
      else
      {
        std::cerr << "partaware: " << w->stage << " " << percent << "%\n";
      }
    }
  }
}
} // namespace

PipelineMonitor::PipelineMonitor(bool quiet)
  : S(new State)
{
  this->S->quiet = quiet;
  this->S->tty = isatty(2) != 0;
}

PipelineMonitor::~PipelineMonitor()
{
  for (auto& c : this->S->commands)
    delete static_cast<WatchData*>(c->GetClientData());
  delete this->S;
}

void PipelineMonitor::Watch(vtkAlgorithm* algorithm, const std::string& stage)
{
  auto cb = vtkSmartPointer<vtkCallbackCommand>::New();
  cb->SetCallback(&OnEvent);
  cb->SetClientData(new WatchData{ this->S, stage });
  algorithm->AddObserver(vtkCommand::ProgressEvent, cb);
  algorithm->AddObserver(vtkCommand::ErrorEvent, cb);
  algorithm->AddObserver(vtkCommand::WarningEvent, cb);
  this->S->commands.push_back(cb);
}

void PipelineMonitor::ThrowIfFailed() const
{
  if (!this->S->errors.empty())
    throw std::runtime_error(this->S->errors);
}

void PipelineMonitor::EndLine()
{
  if (this->S->lineOpen)
  {
    std::cerr << "\n";
    this->S->lineOpen = false;
  }
}

// ---------------------------------------------------------------------------------------------
// Main
// ---------------------------------------------------------------------------------------------

namespace
{
const char* kMainHelp =
  R"(partaware - the part-aware surface metric (Liu, Zhang, Shamir, Cohen-Or, EG 2009) and its uses

Usage: partaware COMMAND [ARGUMENTS] [OPTIONS]

Commands:
  info MESH                     mesh statistics and checks (triangles, boundary and non-manifold
                                edges, degenerate faces, connected components)
  reference-points MESH         shape diameter and inner reference points of every face (§4.2)
  distance MESH --source F      distance field from face(s) F under the part-aware metric or a
                                surface metric (§3, §4.4)
  segment MESH                  segmentation into parts (spectral, Liu & Zhang 2004; or fuzzy
                                clustering with minimum cuts, Katz & Tal 2003) (§5.1)
  sample MESH --out OUT.vtp     max-min sampling of the faces under the part-aware metric, and
                                a triangle mesh over the samples (§5.3)
  evaluate MESH CAND.seg REF.seg...
                                Princeton Segmentation Benchmark scores of a segmentation
  render MESH                   picture of a mesh, a distance field or a segmentation
  retrieve QUERY --database DIR the meshes of DIR ranked by shape-distribution distance to
                                QUERY (part-aware, geodesic or Euclidean D2 histograms) (§5.4)
  register SOURCE TARGET        vertex correspondence by spectral registration with the
                                part-aware metric on vertices (§5.2)

Run `partaware COMMAND --help` for a command's options.
Mesh files: .off .ply .obj .stl .vtp .vtk (by extension). Outputs: .vtp .vtk .ply .stl .off.
Exit status: 0 success, 1 failure (bad or unreadable input, computation error), 2 usage error.
)";
} // namespace

namespace
{
/// VTK messages of objects the tool does not observe go to stderr, prefixed; the executive's
/// generic "returned failure for request" (the filter's own error was already reported) is
/// dropped.
class ToolOutputWindow : public vtkOutputWindow
{
public:
  static ToolOutputWindow* New();
  vtkTypeMacro(ToolOutputWindow, vtkOutputWindow);
  void DisplayText(const char* text) override
  {
    const std::string t = text ? text : "";
    if (t.find("returned failure for request") != std::string::npos)
      return;
    std::cerr << "partaware: vtk: " << t << (t.empty() || t.back() != '\n' ? "\n" : "");
  }
  void DisplayErrorText(const char* text) override { this->DisplayText(text); }
  void DisplayWarningText(const char* text) override { this->DisplayText(text); }
  void DisplayGenericWarningText(const char* text) override { this->DisplayText(text); }
  void DisplayDebugText(const char*) override {}
};
vtkStandardNewMacro(ToolOutputWindow);
} // namespace

int Main(int argc, char** argv)
{
  vtkNew<ToolOutputWindow> window;
  vtkOutputWindow::SetInstance(window);
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  if (argc < 2)
  {
    std::cerr << kMainHelp;
    return 2;
  }
  const std::string command = argv[1];
  if (command == "--help" || command == "-h" || command == "help")
  {
    std::cout << kMainHelp;
    return 0;
  }
  if (command == "--version")
  {
    std::cout << "partaware " << PARTAWARE_VERSION << "\n";
    return 0;
  }
  using Command = int (*)(int, char**);
  const std::map<std::string, Command> commands = { { "info", &CommandInfo },
    { "distance", &CommandDistance }, { "reference-points", &CommandReferencePoints },
    { "segment", &CommandSegment }, { "evaluate", &CommandEvaluate },
    { "render", &CommandRender }, { "sample", &CommandSample },
    { "retrieve", &CommandRetrieve }, { "register", &CommandRegister } };
  auto it = commands.find(command);
  if (it == commands.end())
  {
    std::cerr << "partaware: unknown command '" << command << "' (see partaware --help)\n";
    return 2;
  }
  try
  {
    return it->second(argc, argv);
  }
  catch (const UsageError& e)
  {
    std::cerr << "partaware " << command << ": " << e.what() << " (see partaware " << command
              << " --help)\n";
    return 2;
  }
  catch (const std::exception& e)
  {
    std::cerr << "partaware " << command << ": error: " << e.what() << "\n";
    return 1;
  }
}

// ---------------------------------------------------------------------------------------------
// info
// ---------------------------------------------------------------------------------------------

int CommandInfo(int argc, char** argv)
{
  const char* help = R"(Usage: partaware info MESH [--quiet]

Reads MESH and prints its statistics and checks: vertices, faces, edges, boundary edges,
non-manifold edges and vertices, inconsistently oriented edges, degenerate (zero-area or
repeated-vertex) and duplicate faces, unreferenced and non-finite vertices, connected components,
Euler characteristic, bounding-box diagonal, area and signed volume. Polygons with more than three
corners are triangulated first (with a warning). The PartAware algorithms want a closed, manifold,
consistently oriented mesh with one component; the last line says whether MESH is one.

Exit status: 0 when MESH was read (whatever the checks say), 1 when it cannot be read, 2 usage.
)";
  Arguments args(argc, argv, 2, {}, { "help", "quiet" });
  if (args.Has("help"))
  {
    std::cout << help;
    return 0;
  }
  if (args.Positional().size() != 1)
    throw UsageError("info takes exactly one MESH");
  const std::string path = args.Positional()[0];
  vtkSmartPointer<vtkPolyData> pd = ReadMesh(path);
  TriangleMesh mesh;
  const int splitCells = ToTriangleMeshForInfo(pd, mesh);
  if (splitCells > 0)
  {
    std::cerr << "partaware info: warning: " << splitCells
              << " cells are not triangles and were triangulated\n";
  }
  const MeshReport report = CheckMesh(mesh);
  std::cout << "mesh: " << path << "\n" << FormatReport(report);
  return 0;
}

// ---------------------------------------------------------------------------------------------
// distance
// ---------------------------------------------------------------------------------------------

int CommandDistance(int argc, char** argv)
{
  std::string help = R"(Usage: partaware distance MESH --source F[,F...] --out OUT.vtp [options]

Distance of every face from the nearest source face along the dual graph, under the blended
metric w = alpha*geodesic + beta*angular + gamma*VSI + delta*SDF (paper eq. 3; each term
normalised to [0,1] by its maximum). With gamma > 0 the reference points and volumetric shape
images are computed first (ray casting); with delta > 0 the shape diameter.

Required (one of):
  --source F[,F...]   source face ids (0-based, in the mesh's face order)
  --source-near X,Y,Z the face whose centroid is nearest to the point (X, Y, Z)
  --out FILE          output mesh with the cell and point array "PartAwareDistance"
                      (.vtp .vtk .ply .stl .off; .vtp keeps the arrays)
Options:
  --png FILE          also write a picture: hue-coloured field (blue small), 10 iso-contours
  --size WxH          picture size in pixels (default 800x800)
  --view V            camera direction: iso (default), x, -x, y, -y, z, -z
  --up A              view-up axis x, y (default) or z
)";
  help += MetricOptionsHelp();
  help += R"(  --quiet             no progress line
Exit status: 0 success, 1 failure (unreadable mesh, bad source id, missing folder...), 2 usage.
)";
  std::set<std::string> valued = { "source", "source-near", "out", "png", "size", "view", "up" };
  AddMetricOptions(valued);
  Arguments args(argc, argv, 2, valued, { "help", "quiet" });
  if (args.Has("help"))
  {
    std::cout << help;
    return 0;
  }
  if (args.Positional().size() != 1)
    throw UsageError("distance takes exactly one MESH");
  if (args.Has("source") == args.Has("source-near"))
    throw UsageError("give one of --source and --source-near");
  if (!args.Has("out"))
    throw UsageError("--out is required");
  const std::string meshPath = args.Positional()[0];
  std::vector<int> sources = args.GetIntList("source");
  double near[3] = { 0, 0, 0 };
  if (args.Has("source-near"))
  {
    char extra = 0;
    if (std::sscanf(args.Get("source-near").c_str(), "%lf,%lf,%lf%c", &near[0], &near[1],
          &near[2], &extra) != 3)
      throw UsageError("--source-near needs X,Y,Z");
  }
  else if (sources.empty())
    throw UsageError("--source needs at least one face id");
  const MetricSettings metric = ParseMetricOptions(args);
  RenderOptions render = ParseRenderOptions(args);
  CheckOutputPath(args.Get("out"), meshPath);
  if (args.Has("png"))
  {
    CheckOutputPath(args.Get("png"), meshPath);
    RequireXDisplay();
  }

  vtkSmartPointer<vtkPolyData> input = ReadMesh(meshPath);
  if (args.Has("source-near"))
    sources = { NearestFace(input, near) };
  PipelineMonitor monitor(args.Has("quiet"));
  MetricPipeline pipeline(input, metric, monitor);
  vtkNew<vtkPartAwareDistance> distance;
  distance->SetInputConnection(pipeline.Output());
  distance->SetWeights(metric.weights.geodesic, metric.weights.angular, metric.weights.vsi,
    metric.weights.sdf);
  ApplyVsiWeighting(distance, metric);
  distance->RemoveAllSourceFaces();
  for (int s : sources)
    distance->AddSourceFace(s);
  monitor.Watch(distance, "distance");
  distance->Update();
  monitor.EndLine();
  monitor.ThrowIfFailed();
  vtkPolyData* out = distance->GetOutput();
  WriteMesh(out, args.Get("out"), meshPath);
  double range[2];
  out->GetCellData()->GetArray("PartAwareDistance")->GetRange(range);
  std::cout << "faces: " << out->GetNumberOfCells() << "\nsources:";
  for (int s : sources)
    std::cout << " " << s;
  std::cout << "\nmetric: alpha " << metric.weights.geodesic << " beta " << metric.weights.angular
            << " gamma " << metric.weights.vsi << " delta " << metric.weights.sdf
            << "\nmaximum distance: " << range[1]
            << "\nunreachable faces: " << distance->GetNumberOfUnreachableFaces()
            << "\nwrote: " << args.Get("out") << "\n";
  if (args.Has("png"))
  {
    RenderPanel panel;
    panel.mesh = out;
    panel.mode = RenderPanel::Mode::ScalarField;
    panel.arrayName = "PartAwareDistance";
    panel.points = FaceCentroids(out, sources);
    panel.pointColor[0] = 1;
    panel.pointColor[1] = 0;
    panel.pointColor[2] = 0;
    RenderToPng({ panel }, render, args.Get("png"));
    std::cout << "wrote: " << args.Get("png") << "\n";
  }
  return 0;
}

// ---------------------------------------------------------------------------------------------
// reference-points
// ---------------------------------------------------------------------------------------------

int CommandReferencePoints(int argc, char** argv)
{
  std::string help = R"(Usage: partaware reference-points MESH --out OUT.vtp [options]

Shape diameter (SDF) and reference point of every face (paper §4.2): a cone of rays into the shape
from each face centroid gives d_i = min |l_k| / cos(theta_k); r_i = c_i - d_i/2 n_i, then Laplacian
smoothing over adjacent faces and nearest reference points.

Required:
  --out FILE          mesh with cell arrays ShapeDiameter, ReferencePoint, RawReferencePoint,
                      AllRaysMissed, MissedRays
Options:
  --points FILE       the reference points as a point set (.vtp)
  --png FILE          picture of the reference points inside the translucent surface (Fig. 6)
  --size WxH, --view V, --up A  picture size and camera (see `partaware render --help`)
  --rays N            rays per face (default 31, range 1..1000)
  --cone DEG          full cone opening angle in degrees (default 80, range 1..179)
  --smoothing N       Laplacian smoothing passes (default 20, range 0..1000)
  --neighbours K      Euclidean neighbours joined for smoothing (default 0, range 0..64)
  --threads N         OpenMP threads (default 0 = all cores)
  --backend B         ray casting: embree (default) or vtk (vtkStaticCellLocator)
  --quiet             no progress line
)";
  Arguments args(argc, argv, 2,
    { "out", "points", "png", "size", "view", "up", "rays", "cone", "smoothing", "neighbours",
      "threads", "backend" },
    { "help", "quiet" });
  if (args.Has("help"))
  {
    std::cout << help;
    return 0;
  }
  if (args.Positional().size() != 1)
    throw UsageError("reference-points takes exactly one MESH");
  if (!args.Has("out"))
    throw UsageError("--out is required");
  const std::string meshPath = args.Positional()[0];
  CheckOutputPath(args.Get("out"), meshPath);
  if (args.Has("points"))
    CheckOutputPath(args.Get("points"), meshPath);
  if (args.Has("png"))
  {
    CheckOutputPath(args.Get("png"), meshPath);
    RequireXDisplay();
  }
  RenderOptions render = ParseRenderOptions(args);
  vtkSmartPointer<vtkPolyData> input = ReadMesh(meshPath);
  PipelineMonitor monitor(args.Has("quiet"));
  vtkNew<vtkPartAwareReferencePoints> refs;
  refs->SetInputData(input);
  refs->SetNumberOfRays(args.GetInt("rays", 31, 1, 1000));
  refs->SetConeOpeningAngle(args.GetDouble("cone", 80, 1, 179));
  refs->SetSmoothingIterations(args.GetInt("smoothing", 20, 0, 1000));
  refs->SetEuclideanNeighbours(args.GetInt("neighbours", 0, 0, 64));
  refs->SetNumberOfThreads(args.GetInt("threads", 0, 0, 1024));
  refs->SetRayCastingBackend(ParseBackend(args.Get("backend", "embree")));
  monitor.Watch(refs, "reference points");
  refs->Update();
  monitor.EndLine();
  monitor.ThrowIfFailed();
  WriteMesh(refs->GetOutput(0), args.Get("out"), meshPath);
  std::cout << "faces: " << refs->GetOutput(0)->GetNumberOfCells()
            << "\nfaces without a hit: " << refs->GetNumberOfFacesWithoutHit()
            << "\nwrote: " << args.Get("out") << "\n";
  if (args.Has("points"))
  {
    WriteMesh(refs->GetOutput(1), args.Get("points"), meshPath);
    std::cout << "wrote: " << args.Get("points") << "\n";
  }
  if (args.Has("png"))
  {
    RenderPanel panel;
    panel.mesh = refs->GetOutput(0);
    panel.points = refs->GetOutput(1);
    render.surfaceOpacityForPoints = true;
    RenderToPng({ panel }, render, args.Get("png"));
    std::cout << "wrote: " << args.Get("png") << "\n";
  }
  return 0;
}

} // namespace tool
} // namespace partaware
