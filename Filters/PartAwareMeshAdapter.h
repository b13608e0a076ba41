// Private glue (not wrapped): vtkPolyData <-> partaware core types.
#pragma once

#include "Mesh.h"

#include <vtkSmartPointer.h>

#include <functional>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkDataArray;
class vtkPolyData;

namespace partaware
{
namespace vtk
{

/// The triangle mesh a filter works on. When the input holds only triangles in its polys this is
/// the input itself; otherwise (quads, polygons, strips, or verts/lines beside the polys) it is a
/// vtkTriangleFilter copy with verts and lines dropped, and `warning` says so. Output cell i is
/// then face i of `mesh`.
struct TriangulatedInput
{
  vtkSmartPointer<vtkPolyData> polyData;
  TriangleMesh mesh;
  std::string warning;        ///< set when the input had to be triangulated
  std::string qualityWarning; ///< open, non-manifold, degenerate, duplicate or mis-oriented faces
};

/// Converts the input and checks it (partaware::CheckMesh): `qualityWarning` lists what the
/// algorithms tolerate but the user should know (boundary edges: rays through the holes are
/// ignored; non-manifold edges; zero-area, collapsed or duplicate faces; inconsistent
/// orientation; several components are reported by the metric filters). Returns false and sets `error` when the input has no triangles or has
/// NaN/inf coordinates.
bool ToTriangleMesh(vtkPolyData* input, TriangulatedInput& result, std::string& error);

/// The inverse of ToTriangleMesh: a vtkPolyData with the mesh's vertices (double precision) as
/// points and its faces, in order, as triangle polys.
vtkSmartPointer<vtkPolyData> ToPolyData(const TriangleMesh& mesh);

/// Core progress callback that forwards to algorithm->UpdateProgress(base + span * fraction) and
/// asks the core to stop when the algorithm is to abort: its AbortExecute flag (VTK 9.1), or
/// vtkAlgorithm::CheckAbort() where VTK has it (which also sees upstream aborts).
std::function<bool(double)> MakeProgressCallback(vtkAlgorithm* algorithm, double base = 0.0,
  double span = 1.0);

/// Runs `work` (a call into the core) and reports what it throws on `algorithm`, as a filter's
/// RequestData must: partaware::Aborted as the warning "Aborted.", any other exception as an
/// error with its text. Returns false when it threw (the filter then returns 0).
bool RunCore(vtkAlgorithm* algorithm, const std::function<void()>& work);

/// Copies a #F x k matrix into a new vtkDoubleArray named `name` (k components).
vtkSmartPointer<vtkDataArray> ToDataArray(const Eigen::MatrixXd& values, const char* name);
vtkSmartPointer<vtkDataArray> ToDataArray(const std::vector<double>& values, const char* name);
vtkSmartPointer<vtkDataArray> ToDataArray(const std::vector<int>& values, const char* name);

/// Reads a cell array as a #rows x #components matrix; false when absent or the wrong size.
bool FromDataArray(vtkDataArray* array, Eigen::Index rows, Eigen::MatrixXd& values);

/// Point values interpolated from cell values: the area-weighted mean of the finite values of
/// the faces around each vertex (NaN where no incident face has a finite value).
std::vector<double> CellToPointValues(const TriangleMesh& mesh, const Eigen::VectorXd& areas,
  const std::vector<double>& cellValues);

} // namespace vtk
} // namespace partaware
