#include "PartAwareIO.h"

#include "vtkPartAwareOFFReader.h"

#include "AtomicFile.h"
#include "Mesh.h"
#include "OffIO.h"
#include "PartAwareMeshAdapter.h"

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
#include <functional>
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
/// Runs a reader of type Reader on `path` (after `configure`, when given).
template <typename Reader>
vtkSmartPointer<vtkPolyData> Read(
  const std::string& path, const std::function<void(Reader*)>& configure = nullptr)
{
  vtkNew<Reader> reader;
  reader->SetFileName(path.c_str());
  if (configure)
    configure(reader);
  return RunReader(reader, path);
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
    return Read<vtkPartAwareOFFReader>(path);
  if (ext == "ply")
    return Read<vtkPLYReader>(path);
  if (ext == "obj")
    return Read<vtkOBJReader>(path);
  if (ext == "stl") // STL repeats vertices per triangle: merge them, or no face has a neighbour
    return Read<vtkSTLReader>(path, [](vtkSTLReader* r) { r->MergingOn(); });
  if (ext == "vtp")
    return Read<vtkXMLPolyDataReader>(path);
  if (ext == "vtk")
    return Read<vtkPolyDataReader>(path, [&path](vtkPolyDataReader* r) {
      if (!r->IsFilePolyData())
        throw std::runtime_error(path + ": not a legacy VTK polydata file");
    });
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

namespace
{
/// Runs a VTK writer into `file`; throws when it reports a failure.
template <typename Writer>
void RunWriter(vtkPolyData* mesh, const std::string& file, const std::string& path,
  const std::function<void(Writer*)>& configure = nullptr)
{
  vtkNew<Writer> writer;
  writer->SetInputData(mesh);
  writer->SetFileName(file.c_str());
  if (configure)
    configure(writer);
  if (!writer->Write())
    throw std::runtime_error(path + ": writing failed");
}
} // namespace

void WriteMesh(vtkPolyData* mesh, const std::string& path, const std::string& protectedPath)
{
  CheckOutputPath(path, protectedPath);
  const std::string ext = Extension(path);
  if (ext == "off")
  {
    vtk::TriangulatedInput triangles;
    std::string error;
    if (!vtk::ConvertToTriangleMesh(mesh, triangles, error) || !triangles.warning.empty())
      throw std::runtime_error(path + ": OFF output needs a triangle mesh");
    WriteOffFile(path, triangles.mesh);
    return;
  }
  if (ext != "vtp" && ext != "vtk" && ext != "ply" && ext != "stl")
  {
    throw std::runtime_error(path + ": unknown output format '." + ext +
      "' (known: .vtp .vtk .ply .stl .off)");
  }
  WriteFileAtomically(path, [&](const std::string& file) {
    if (ext == "vtp")
      RunWriter<vtkXMLPolyDataWriter>(
        mesh, file, path, [](vtkXMLPolyDataWriter* w) { w->SetDataModeToBinary(); });
    else if (ext == "vtk")
      RunWriter<vtkPolyDataWriter>(
        mesh, file, path, [](vtkPolyDataWriter* w) { w->SetFileTypeToBinary(); });
    else if (ext == "ply")
      RunWriter<vtkPLYWriter>(mesh, file, path);
    else
      RunWriter<vtkSTLWriter>(mesh, file, path);
  });
}

} // namespace tool
} // namespace partaware
