#include "PartAwareIO.h"

#include "vtkPartAwareOFFReader.h"

#include "Mesh.h"
#include "OffIO.h"

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkDataSetReader.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkPLYReader.h>
#include <vtkPLYWriter.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkPolyDataWriter.h>
#include <vtkSTLReader.h>
#include <vtkSTLWriter.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace fs = std::filesystem;

namespace partaware
{
namespace tool
{

namespace
{
/// Collects the error messages of an algorithm instead of letting VTK print them.
struct ErrorCollector
{
  std::string messages;
  static void Callback(vtkObject*, unsigned long, void* clientData, void* callData)
  {
    auto* self = static_cast<ErrorCollector*>(clientData);
    if (!self->messages.empty())
      self->messages += "; ";
    self->messages += VtkMessageText(static_cast<const char*>(callData));
  }
};

vtkSmartPointer<vtkPolyData> RunReader(vtkAlgorithm* reader, const std::string& path)
{
  ErrorCollector errors;
  vtkNew<vtkCallbackCommand> cb;
  cb->SetCallback(&ErrorCollector::Callback);
  cb->SetClientData(&errors);
  reader->AddObserver(vtkCommand::ErrorEvent, cb);
  reader->Update();
  if (!errors.messages.empty())
  {
    throw std::runtime_error(errors.messages);
  }
  auto* out = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  if (!out || out->GetNumberOfCells() == 0)
  {
    throw std::runtime_error(path + ": the file holds no mesh cells (empty or not a mesh)");
  }
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->ShallowCopy(out);
  return copy;
}
} // namespace

std::string VtkMessageText(const char* message)
{
  std::string text = message ? message : "";
  const size_t p = text.find("): ");
  if (p != std::string::npos)
    text = text.substr(p + 3);
  while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
    text.pop_back();
  return text;
}

std::string Extension(const std::string& path)
{
  std::string ext = fs::path(path).extension().string();
  if (!ext.empty())
    ext.erase(0, 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

vtkSmartPointer<vtkPolyData> ReadMesh(const std::string& path)
{
  std::error_code ec;
  if (!fs::exists(path, ec))
  {
    throw std::runtime_error(path + ": no such file");
  }
  if (fs::is_directory(path, ec))
  {
    throw std::runtime_error(path + ": is a folder, not a mesh file");
  }
  const std::string ext = Extension(path);
  if (ext == "off")
  {
    vtkNew<vtkPartAwareOFFReader> r;
    r->SetFileName(path.c_str());
    return RunReader(r, path);
  }
  if (ext == "ply")
  {
    vtkNew<vtkPLYReader> r;
    r->SetFileName(path.c_str());
    return RunReader(r, path);
  }
  if (ext == "obj")
  {
    vtkNew<vtkOBJReader> r;
    r->SetFileName(path.c_str());
    return RunReader(r, path);
  }
  if (ext == "stl")
  {
    vtkNew<vtkSTLReader> r;
    r->SetFileName(path.c_str());
    r->MergingOn(); // STL repeats vertices per triangle: merge them, or no face has a neighbour
    return RunReader(r, path);
  }
  if (ext == "vtp")
  {
    vtkNew<vtkXMLPolyDataReader> r;
    r->SetFileName(path.c_str());
    return RunReader(r, path);
  }
  if (ext == "vtk")
  {
    vtkNew<vtkPolyDataReader> r;
    r->SetFileName(path.c_str());
    if (!r->IsFilePolyData())
    {
      throw std::runtime_error(path + ": not a legacy VTK polydata file");
    }
    return RunReader(r, path);
  }
  throw std::runtime_error(path + ": unknown mesh format '." + ext +
    "' (known: .off .ply .obj .stl .vtp .vtk)");
}

void CheckOutputPath(const std::string& path, const std::string& protectedPath)
{
  if (path.empty())
  {
    throw std::runtime_error("empty output path");
  }
  const fs::path p(path);
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
  {
    throw std::runtime_error(path + ": cannot write, the folder '" + dir.string() +
      "' does not exist");
  }
  if (!protectedPath.empty() && fs::exists(p, ec) && fs::equivalent(p, protectedPath, ec))
  {
    throw std::runtime_error(path + ": refusing to overwrite the input file");
  }
}

void WriteMesh(vtkPolyData* mesh, const std::string& path, const std::string& protectedPath)
{
  CheckOutputPath(path, protectedPath);
  const std::string ext = Extension(path);
  const std::string tmp = path + ".partaware-tmp";
  int ok = 0;
  if (ext == "vtp")
  {
    vtkNew<vtkXMLPolyDataWriter> w;
    w->SetInputData(mesh);
    w->SetFileName(tmp.c_str());
    // Inline binary, not VTK's default appended mode: with Debian 12's current expat,
    // ParaView 5.11 cannot read appended files (docs/results-paraview.md).
    w->SetDataModeToBinary();
    ok = w->Write();
  }
  else if (ext == "vtk")
  {
    vtkNew<vtkPolyDataWriter> w;
    w->SetInputData(mesh);
    w->SetFileName(tmp.c_str());
    w->SetFileTypeToBinary();
    ok = w->Write();
  }
  else if (ext == "ply")
  {
    vtkNew<vtkPLYWriter> w;
    w->SetInputData(mesh);
    w->SetFileName(tmp.c_str());
    ok = w->Write();
  }
  else if (ext == "stl")
  {
    vtkNew<vtkSTLWriter> w;
    w->SetInputData(mesh);
    w->SetFileName(tmp.c_str());
    ok = w->Write();
  }
  else if (ext == "off")
  {
    TriangleMesh m;
    m.vertices.resize(mesh->GetNumberOfPoints(), 3);
    for (vtkIdType v = 0; v < mesh->GetNumberOfPoints(); ++v)
    {
      double p[3];
      mesh->GetPoint(v, p);
      m.vertices.row(v) << p[0], p[1], p[2];
    }
    m.faces.resize(mesh->GetNumberOfPolys(), 3);
    vtkIdType npts;
    const vtkIdType* pts;
    int f = 0;
    vtkCellArray* polys = mesh->GetPolys();
    for (polys->InitTraversal(); polys->GetNextCell(npts, pts); ++f)
    {
      if (npts != 3)
        throw std::runtime_error(path + ": OFF output needs a triangle mesh");
      m.faces.row(f) << int(pts[0]), int(pts[1]), int(pts[2]);
    }
    WriteOffFile(path, m); // writes its own temporary file and renames it
    return;
  }
  else
  {
    throw std::runtime_error(path + ": unknown output format '." + ext +
      "' (known: .vtp .vtk .ply .stl .off)");
  }
  std::error_code ec;
  if (!ok)
  {
    fs::remove(tmp, ec);
    throw std::runtime_error(path + ": writing failed");
  }
  fs::rename(tmp, path, ec);
  if (ec)
  {
    fs::remove(tmp, ec);
    throw std::runtime_error(path + ": cannot rename the temporary file (" + ec.message() + ")");
  }
}

} // namespace tool
} // namespace partaware
