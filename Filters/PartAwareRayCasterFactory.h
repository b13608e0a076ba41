// Private glue (not wrapped): the ray caster a filter uses, by backend id.
#pragma once

#include "RayCaster.h"

#include <memory>
#include <string>

class vtkAlgorithm;
class vtkPolyData;

namespace partaware
{
namespace vtk
{

/// Builds the caster for `mesh` (the triangle mesh; `polyData` is the same mesh as VTK data);
/// `backend` is a vtkPartAwareAlgorithm::RayCastingBackends value.
/// `note` receives a warning when the request could not be honoured (Embree missing).
std::unique_ptr<RayCaster> MakeRayCaster(
  int backend, const TriangleMesh& mesh, vtkPolyData* polyData, std::string& note);

/// The same for a filter's RequestData: the note becomes a warning of `algorithm`.
std::unique_ptr<RayCaster> MakeRayCaster(
  vtkAlgorithm* algorithm, int backend, const TriangleMesh& mesh, vtkPolyData* polyData);

const char* BackendName(int backend);

} // namespace vtk
} // namespace partaware
