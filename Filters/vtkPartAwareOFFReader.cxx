#include "vtkPartAwareOFFReader.h"

#include "OffIO.h"

#include <vtkCellArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <exception>

vtkStandardNewMacro(vtkPartAwareOFFReader);

vtkPartAwareOFFReader::vtkPartAwareOFFReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkPartAwareOFFReader::~vtkPartAwareOFFReader()
{
  this->SetFileName(nullptr);
}

int vtkPartAwareOFFReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("No FileName was set.");
    return 0;
  }
  partaware::OffMesh off;
  try
  {
    off = partaware::ReadOffFile(this->FileName);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("Cannot read OFF file: " << e.what());
    output->Initialize();
    return 0;
  }
  for (const std::string& w : off.warnings)
  {
    vtkWarningMacro(<< w); // the core names the file and the line
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(off.vertices.rows());
  for (Eigen::Index v = 0; v < off.vertices.rows(); ++v)
  {
    points->SetPoint(v, off.vertices(v, 0), off.vertices(v, 1), off.vertices(v, 2));
  }
  vtkNew<vtkCellArray> polys;
  polys->AllocateEstimate(static_cast<vtkIdType>(off.polygons.size()), 3);
  std::vector<vtkIdType> ids;
  for (const std::vector<int>& poly : off.polygons)
  {
    ids.assign(poly.begin(), poly.end());
    polys->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  }
  output->SetPoints(points);
  output->SetPolys(polys);
  return 1;
}

void vtkPartAwareOFFReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
