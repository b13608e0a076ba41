// partaware render: pictures of meshes, fields and segmentations.
#include "PartAwareCommands.h"
#include "PartAwareIO.h"
#include "PartAwarePipeline.h"
#include "PartAwareRender.h"

#include "SegIO.h"

#include <vtkCellData.h>
#include <vtkType.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <cmath>
#include <iostream>

namespace partaware
{
namespace tool
{

namespace
{
/// True for arrays of whole numbers (segment ids, labels): drawn as labels, not as a field.
bool IsLabelArray(vtkDataArray* array)
{
  switch (array->GetDataType())
  {
    case VTK_CHAR:
    case VTK_SIGNED_CHAR:
    case VTK_UNSIGNED_CHAR:
    case VTK_SHORT:
    case VTK_UNSIGNED_SHORT:
    case VTK_INT:
    case VTK_UNSIGNED_INT:
    case VTK_LONG:
    case VTK_UNSIGNED_LONG:
    case VTK_LONG_LONG:
    case VTK_UNSIGNED_LONG_LONG:
    case VTK_ID_TYPE:
      return array->GetNumberOfComponents() == 1;
    default:
      return false;
  }
}
/// A shallow copy of `mesh` with a cell (or point) array `name` holding the Euclidean length
/// of each tuple of `field`.
vtkSmartPointer<vtkPolyData> WithMagnitude(
  vtkPolyData* mesh, vtkDataArray* field, bool cellData, const std::string& name)
{
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->ShallowCopy(mesh);
  vtkNew<vtkDoubleArray> magnitude;
  magnitude->SetName(name.c_str());
  magnitude->SetNumberOfTuples(field->GetNumberOfTuples());
  const int k = field->GetNumberOfComponents();
  for (vtkIdType t = 0; t < field->GetNumberOfTuples(); ++t)
  {
    double sum = 0.0;
    for (int c = 0; c < k; ++c)
      sum += field->GetComponent(t, c) * field->GetComponent(t, c);
    magnitude->SetValue(t, std::sqrt(sum));
  }
  if (cellData)
    copy->GetCellData()->AddArray(magnitude);
  else
    copy->GetPointData()->AddArray(magnitude);
  return copy;
}
} // namespace

int CommandRender(int argc, char** argv)
{
  Options options("partaware render MESH [MESH...] --out OUT.png [options]",
    R"(Draws each MESH in its own panel, side by side, with one fixed camera framing them all (see
--view): the camera looks at the centre of each mesh's bounding box, framed on its bounding
sphere, 30 degree view angle. Colouring, per panel (default: plain grey surface): an array of
whole numbers (segment ids) in distinct colours with black boundaries; another array as a linear
hue ramp (blue = small, red = large, paper §3) with 10 iso-contours.
Rendering is off-screen but needs an X display: run under `xvfb-run -a` where there is none.
Without DISPLAY, or when no X server accepts connections there, the command fails (exit 1)
before any work and writes nothing; the same holds for --png of the other commands.)");
  options.Add(Flag("out", "the picture (.png)"), "Output")
    .Add(NoMergePointsOption())
    .Add(Flag("array",
           "colour by this cell or point array (of vectors: by their length)"),
      "Colouring")
    .Add(Flag("seg", "colour by segment ids from .seg files, one per MESH, in order"));
  AddPictureOptions(options, false);
  options.Epilogue("Exit status: 0 success, 1 failure (unreadable mesh, unknown array, no X "
                   "display...), 2 usage error.\n");
  if (!options.Parse(argc, argv, 1, SIZE_MAX, "render needs at least one MESH"))
    return 0;
  options.Text("out"); // required
  std::vector<std::string> segs;
  if (options.Has("seg"))
  {
    segs = options.PathList("seg");
    if (segs.size() != options.Positional().size())
      throw UsageError("--seg needs one .seg file per MESH");
  }
  const RenderOptions render = ParseRenderOptions(options);
  std::vector<std::string> inputs = options.Positional();
  inputs.insert(inputs.end(), segs.begin(), segs.end());
  CommandOutputs outputs(options, inputs, { { "out", OutputType::Picture } });
  std::vector<RenderPanel> panels;
  for (size_t i = 0; i < options.Positional().size(); ++i)
  {
    RenderPanel p;
    p.mesh = ReadInputMesh(options, options.Positional()[i]);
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
    else if (options.Has("array"))
    {
      p.arrayName = options.Text("array");
      vtkDataArray* cells = p.mesh->GetCellData()->GetArray(p.arrayName.c_str());
      vtkDataArray* points = p.mesh->GetPointData()->GetArray(p.arrayName.c_str());
      if (!cells && !points)
        throw std::runtime_error(options.Positional()[i] + ": no array '" + p.arrayName + "'");
      vtkDataArray* field = cells ? cells : points;
      if (field->GetNumberOfComponents() > 1)
      {
        // a vector field: drawn by the length of each tuple, with the same ramp and contours
        std::cerr << "partaware render: note: " << p.arrayName << " has "
                  << field->GetNumberOfComponents()
                  << " components: colouring by the magnitude of each tuple\n";
        p.mesh = WithMagnitude(p.mesh, field, cells != nullptr, p.arrayName + " magnitude");
        p.arrayName += " magnitude";
        p.mode = RenderPanel::Mode::ScalarField;
      }
      else
        p.mode = cells && IsLabelArray(cells) ? RenderPanel::Mode::Labels
                                              : RenderPanel::Mode::ScalarField;
    }
    panels.push_back(p);
  }
  outputs.SetPicture("out", panels, render);
  outputs.Commit();
  return 0;
}

} // namespace tool
} // namespace partaware
