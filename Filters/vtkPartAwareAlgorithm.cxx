#include "vtkPartAwareAlgorithm.h"

#include "PartAwareMeshAdapter.h"
#include "Progress.h"

#include <vtkPolyData.h>

#include <exception>

vtkPartAwareAlgorithm::vtkPartAwareAlgorithm() = default;

vtkPartAwareAlgorithm::~vtkPartAwareAlgorithm() = default;

bool vtkPartAwareAlgorithm::AbortRequested()
{
  return this->GetAbortExecute() != 0;
}

std::function<bool(double)> vtkPartAwareAlgorithm::CoreProgress(double begin, double end)
{
  return [this, begin, end](double fraction) {
    this->UpdateProgress(begin + (end - begin) * fraction);
    return !this->AbortRequested();
  };
}

bool vtkPartAwareAlgorithm::RunCore(const std::function<void()>& work)
{
  try
  {
    work();
    return true;
  }
  catch (const partaware::Aborted&)
  {
    vtkWarningMacro("Aborted.");
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
  }
  return false;
}

bool vtkPartAwareAlgorithm::InputMesh(
  vtkPolyData* input, partaware::vtk::TriangulatedInput& mesh, const char* trianglesOnly)
{
  std::string error = "The input mesh is empty.";
  if (!input || input->GetNumberOfCells() == 0 ||
    !partaware::vtk::ToTriangleMesh(input, mesh, error, this->AutoOrient))
  {
    vtkErrorMacro(<< error);
    return false;
  }
  if (trianglesOnly && !mesh.warning.empty())
  {
    vtkErrorMacro("The input is not a triangle mesh (" << trianglesOnly << ").");
    return false;
  }
  if (!trianglesOnly)
  {
    for (const std::string* note : { &mesh.warning, &mesh.qualityWarning })
    {
      if (!note->empty())
      {
        vtkWarningMacro(<< *note);
      }
    }
  }
  return true;
}

void vtkPartAwareAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "AutoOrient: " << (this->AutoOrient ? "On" : "Off") << "\n";
}
