// partaware render: pictures of meshes, fields and segmentations.
#include "PartAwareCommands.h"
#include "PartAwareIO.h"
#include "PartAwarePipeline.h"
#include "PartAwareRender.h"

#include "SegIO.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <iostream>

namespace partaware
{
namespace tool
{

int CommandRender(int argc, char** argv)
{
  const char* help = R"(Usage: partaware render MESH [MESH...] --out OUT.png [options]

Draws each MESH in its own panel, side by side, with one fixed camera framing them all
(see --view). Colouring, per panel:
  --array NAME        a scalar cell or point array: linear hue ramp (blue = small, red = large,
                      paper §3) with iso-contours
  --contours N        iso-contours from the minimum to the maximum (default 10, 0 = none)
  --labels NAME       an integer cell array of segment ids: distinct colours, black boundaries
  --seg FILE[,FILE..] segment ids from .seg files (one per MESH, in order): as --labels
  (default: plain grey surface)
Options:
  --titles T1,T2,...  a caption per panel
  --size WxH          size of each panel in pixels (default 800x800)
  --view V            camera direction: iso (default: from (1, 0.6, 1.4)), x, -x, y, -y, z, -z;
                      the camera looks at the centre of each mesh's bounding box, framed on its
                      bounding sphere, 30 degree view angle
  --up A              view-up axis: x, y (default) or z
Rendering is off-screen but needs an X display: run under `xvfb-run -a` where there is none.
Without DISPLAY, or when no X server accepts connections there, the command fails (exit 1)
before any work and writes nothing; the same holds for --png of the other commands.
)";
  Arguments args(argc, argv, 2, { "out", "array", "labels", "seg", "titles", "size", "view", "up", "contours" },
    { "help" });
  if (args.Has("help"))
  {
    std::cout << help;
    return 0;
  }
  if (args.Positional().empty())
    throw UsageError("render needs at least one MESH");
  if (!args.Has("out"))
    throw UsageError("--out is required");
  if (Extension(args.Get("out")) != "png")
    throw UsageError("--out must name a .png file");
  CheckOutputPath(args.Get("out"));
  const RenderOptions options = ParseRenderOptions(args);
  RequireXDisplay();
  const int contours = args.GetInt("contours", 10, 0, 100);
  std::vector<std::string> segs, titles;
  auto split = [](const std::string& s) {
    std::vector<std::string> out;
    size_t start = 0;
    while (start <= s.size())
    {
      const size_t comma = s.find(',', start);
      out.push_back(s.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
      if (comma == std::string::npos)
        break;
      start = comma + 1;
    }
    return out;
  };
  if (args.Has("seg"))
  {
    segs = split(args.Get("seg"));
    if (segs.size() != args.Positional().size())
      throw UsageError("--seg needs one .seg file per MESH");
  }
  if (args.Has("titles"))
    titles = split(args.Get("titles"));
  std::vector<RenderPanel> panels;
  for (size_t i = 0; i < args.Positional().size(); ++i)
  {
    RenderPanel p;
    p.mesh = ReadMesh(args.Positional()[i]);
    p.contours = contours;
    if (i < titles.size())
      p.title = titles[i];
    if (!segs.empty())
    {
      const std::vector<int> labels =
        ReadSegFile(segs[i], static_cast<int>(p.mesh->GetNumberOfCells()));
      vtkNew<vtkIntArray> a;
      a->SetName("SegmentId");
      a->SetNumberOfTuples(static_cast<vtkIdType>(labels.size()));
      std::copy(labels.begin(), labels.end(), a->GetPointer(0));
      p.mesh->GetCellData()->AddArray(a);
      p.mode = RenderPanel::Mode::Labels;
      p.arrayName = "SegmentId";
    }
    else if (args.Has("labels"))
    {
      p.mode = RenderPanel::Mode::Labels;
      p.arrayName = args.Get("labels");
    }
    else if (args.Has("array"))
    {
      p.mode = RenderPanel::Mode::ScalarField;
      p.arrayName = args.Get("array");
    }
    panels.push_back(p);
  }
  RenderToPng(panels, options, args.Get("out"));
  std::cout << "wrote: " << args.Get("out") << "\n";
  return 0;
}

} // namespace tool
} // namespace partaware
