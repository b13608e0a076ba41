#include "PartAwareMeshAdapter.h"

#include "MeshCheck.h"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTriangleFilter.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace partaware
{
namespace vtk
{

namespace
{
bool AllTriangles(vtkPolyData* pd)
{
  if (pd->GetNumberOfVerts() > 0 || pd->GetNumberOfLines() > 0 || pd->GetNumberOfStrips() > 0)
  {
    return false;
  }
  vtkCellArray* polys = pd->GetPolys();
  const vtkIdType n = polys->GetNumberOfCells();
  for (vtkIdType c = 0; c < n; ++c)
  {
    if (polys->GetCellSize(c) != 3)
    {
      return false;
    }
  }
  return true;
}
} // namespace

bool ConvertToTriangleMesh(vtkPolyData* input, TriangulatedInput& result, std::string& error)
{
  if (!input)
  {
    error = "no input mesh";
    return false;
  }
  vtkSmartPointer<vtkPolyData> pd = input;
  result.warning.clear();
  result.qualityWarning.clear();
  // every cell's point ids must exist before anything (vtkTriangleFilter included) reads them
  {
    const vtkIdType np = input->GetNumberOfPoints();
    vtkCellArray* arrays[4] = { input->GetVerts(), input->GetLines(), input->GetPolys(),
      input->GetStrips() };
    vtkIdType cellId = 0;
    for (vtkCellArray* cells : arrays)
    {
      if (!cells)
        continue;
      vtkIdType npts = 0;
      const vtkIdType* ids = nullptr;
      for (cells->InitTraversal(); cells->GetNextCell(npts, ids); ++cellId)
      {
        for (vtkIdType k = 0; k < npts; ++k)
        {
          if (ids[k] < 0 || ids[k] >= np)
          {
            std::ostringstream msg;
            msg << "cell " << cellId << " refers to point " << ids[k] << ", outside [0, " << np
                << ")";
            error = msg.str();
            return false;
          }
        }
      }
    }
  }
  if (!AllTriangles(input))
  {
    const vtkIdType before = input->GetNumberOfCells();
    vtkNew<vtkTriangleFilter> tri;
    tri->SetInputData(input);
    tri->PassVertsOff();
    tri->PassLinesOff();
    tri->Update();
    pd = tri->GetOutput();
    std::ostringstream msg;
    msg << "the input has " << before << " cells that are not all triangles (polygons, strips, "
        << "vertices or lines); working on its triangulation (" << pd->GetNumberOfPolys()
        << " triangles, vertices and lines dropped): output cell ids refer to the triangulation";
    result.warning = msg.str();
  }
  const vtkIdType nf = pd->GetNumberOfPolys();
  if (nf == 0)
  {
    error = "the input mesh has no triangles";
    return false;
  }
  const vtkIdType nv = pd->GetNumberOfPoints();
  result.mesh.vertices.resize(nv, 3);
  for (vtkIdType v = 0; v < nv; ++v)
  {
    double p[3];
    pd->GetPoint(v, p);
    result.mesh.vertices.row(v) << p[0], p[1], p[2];
  }
  result.mesh.faces.resize(nf, 3);
  vtkCellArray* polys = pd->GetPolys();
  vtkIdType npts = 0;
  const vtkIdType* pts = nullptr;
  vtkIdType f = 0;
  for (polys->InitTraversal(); polys->GetNextCell(npts, pts); ++f)
  {
    result.mesh.faces.row(f) << static_cast<int>(pts[0]), static_cast<int>(pts[1]),
      static_cast<int>(pts[2]);
  }
  result.polyData = pd;
  return true;
}

bool ToTriangleMesh(vtkPolyData* input, TriangulatedInput& result, std::string& error)
{
  if (!ConvertToTriangleMesh(input, result, error))
  {
    return false;
  }
  for (Eigen::Index v = 0; v < result.mesh.vertices.rows(); ++v)
  {
    if (!result.mesh.vertices.row(v).allFinite())
    {
      std::ostringstream msg;
      msg << "point " << v << " has a non-finite coordinate (NaN or infinity)";
      error = msg.str();
      return false;
    }
  }
  error = ValidateMesh(result.mesh);
  if (!error.empty())
  {
    return false;
  }
  const MeshReport report = CheckMesh(result.mesh);
  std::ostringstream q;
  auto add = [&q](const std::string& text) { q << (q.tellp() > 0 ? "; " : "") << text; };
  if (report.boundaryEdges > 0)
    add("the mesh is open (" + std::to_string(report.boundaryEdges) +
      " boundary edges): rays that leave through the holes are ignored");
  if (report.nonManifoldEdges > 0)
    add(std::to_string(report.nonManifoldEdges) +
      " non-manifold edges (shared by more than two faces): all their faces are joined");
  if (report.degenerateFaces > 0)
    add(std::to_string(report.degenerateFaces) + " degenerate (zero-area or collapsed) faces");
  if (report.duplicateFaces > 0)
    add(std::to_string(report.duplicateFaces) + " duplicate faces");
  if (report.inconsistentEdges > 0)
    add(std::to_string(report.inconsistentEdges) +
      " inconsistently oriented edges (normals must point outwards consistently)");
  result.qualityWarning = q.str();
  return true;
}

vtkSmartPointer<vtkPolyData> ToPolyData(const TriangleMesh& mesh)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(mesh.NumberOfVertices());
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
  {
    points->SetPoint(v, mesh.vertices(v, 0), mesh.vertices(v, 1), mesh.vertices(v, 2));
  }
  vtkNew<vtkCellArray> polys;
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    const vtkIdType ids[3] = { mesh.faces(f, 0), mesh.faces(f, 1), mesh.faces(f, 2) };
    polys->InsertNextCell(3, ids);
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetPolys(polys);
  return pd;
}

void ToVertices(const Eigen::MatrixXd& positions, vtkPolyData* out)
{
  const vtkIdType n = positions.rows();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  vtkNew<vtkCellArray> vertices;
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3] = { 0, 0, 0 };
    for (Eigen::Index c = 0; c < std::min<Eigen::Index>(3, positions.cols()); ++c)
      p[c] = positions(i, c);
    points->SetPoint(i, p);
    vertices->InsertNextCell(1, &i);
  }
  out->SetPoints(points);
  out->SetVerts(vertices);
}

vtkSmartPointer<vtkDataArray> ToDataArray(const Eigen::MatrixXd& values, const char* name)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(static_cast<int>(values.cols()));
  a->SetNumberOfTuples(values.rows());
  double* out = a->GetPointer(0);
  for (Eigen::Index r = 0; r < values.rows(); ++r)
    for (Eigen::Index c = 0; c < values.cols(); ++c)
      out[r * values.cols() + c] = values(r, c);
  return a;
}

namespace
{
template <typename Array, typename Value>
vtkSmartPointer<vtkDataArray> VectorToArray(const std::vector<Value>& values, const char* name)
{
  auto a = vtkSmartPointer<Array>::New();
  a->SetName(name);
  a->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
  std::copy(values.begin(), values.end(), a->GetPointer(0));
  return a;
}
} // namespace

vtkSmartPointer<vtkDataArray> ToDataArray(const std::vector<double>& values, const char* name)
{
  return VectorToArray<vtkDoubleArray>(values, name);
}

vtkSmartPointer<vtkDataArray> ToDataArray(const std::vector<int>& values, const char* name)
{
  return VectorToArray<vtkIntArray>(values, name);
}

bool FromDataArray(vtkDataArray* array, Eigen::Index rows, Eigen::MatrixXd& values)
{
  if (!array || array->GetNumberOfTuples() != rows)
  {
    return false;
  }
  const int k = array->GetNumberOfComponents();
  values.resize(rows, k);
  for (Eigen::Index r = 0; r < rows; ++r)
    for (int c = 0; c < k; ++c)
      values(r, c) = array->GetComponent(r, c);
  return true;
}

std::vector<double> CellToPointValues(
  const TriangleMesh& mesh, const Eigen::VectorXd& areas, const std::vector<double>& cellValues)
{
  const int nv = mesh.NumberOfVertices();
  std::vector<double> sum(nv, 0.0), weight(nv, 0.0);
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    if (!std::isfinite(cellValues[f]))
      continue;
    const double w = areas(f) > 0 ? areas(f) : 1e-300;
    for (int k = 0; k < 3; ++k)
    {
      sum[mesh.faces(f, k)] += w * cellValues[f];
      weight[mesh.faces(f, k)] += w;
    }
  }
  std::vector<double> out(nv);
  for (int v = 0; v < nv; ++v)
    out[v] = weight[v] > 0 ? sum[v] / weight[v] : std::nan("");
  return out;
}

} // namespace vtk
} // namespace partaware
