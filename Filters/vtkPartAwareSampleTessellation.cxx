#include "vtkPartAwareSampleTessellation.h"

#include "PartAwareMeshAdapter.h"
#include "SampleTessellation.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>


vtkStandardNewMacro(vtkPartAwareSampleTessellation);

int vtkPartAwareSampleTessellation::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->NumberOfTripleVertices = this->NumberOfPolygonVertices = 0;
  this->NumberOfSkippedVertices = this->NumberOfDuplicateTriangles = 0;
  partaware::vtk::TriangulatedInput mesh;
  if (!this->InputMesh(input, mesh, "connect the output port 0 of vtkPartAwareSampling"))
  {
    return 0;
  }
  const int nf = mesh.mesh.NumberOfFaces();
  vtkDataArray* isSample = input->GetCellData()->GetArray("PartAwareSample");
  vtkDataArray* regionArray = input->GetCellData()->GetArray("PartAwareSampleRegion");
  if (!isSample || !regionArray || isSample->GetNumberOfTuples() != nf ||
    regionArray->GetNumberOfTuples() != nf)
  {
    vtkErrorMacro("The input needs the cell arrays PartAwareSample and PartAwareSampleRegion "
                  "(connect the output port 0 of vtkPartAwareSampling).");
    return 0;
  }
  int numberOfSamples = 0;
  for (int f = 0; f < nf; ++f)
  {
    numberOfSamples += isSample->GetTuple1(f) != 0 ? 1 : 0;
  }
  std::vector<int> region(nf), samples(numberOfSamples, -1);
  for (int f = 0; f < nf; ++f)
  {
    const double r = regionArray->GetTuple1(f);
    if (!(r >= 0 && r < numberOfSamples))
    {
      vtkErrorMacro("PartAwareSampleRegion of cell " << f << " is " << r << ", outside [0, "
                                                    << numberOfSamples << ").");
      return 0;
    }
    region[f] = static_cast<int>(r);
    if (isSample->GetTuple1(f) != 0)
    {
      if (samples[region[f]] >= 0)
      {
        vtkErrorMacro("Region " << region[f] << " has two sample cells (" << samples[region[f]]
                                << " and " << f << ").");
        return 0;
      }
      samples[region[f]] = f;
    }
  }
  partaware::SampleTessellation t;
  if (!this->RunCore([&] {
        t = partaware::TessellateSamples(
          mesh.mesh, partaware::ComputeFaceGeometry(mesh.mesh), samples, region);
      }))
  {
    return 0;
  }
  this->NumberOfTripleVertices = t.tripleVertices;
  this->NumberOfPolygonVertices = t.polygonVertices;
  this->NumberOfSkippedVertices = t.skippedVertices;
  this->NumberOfDuplicateTriangles = t.duplicateTriangles;
  this->UpdateProgress(0.9);

  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(numberOfSamples);
  for (vtkIdType i = 0; i < numberOfSamples; ++i)
  {
    pts->SetPoint(i, t.vertices(i, 0), t.vertices(i, 1), t.vertices(i, 2));
  }
  vtkNew<vtkCellArray> polys;
  for (Eigen::Index i = 0; i < t.triangles.rows(); ++i)
  {
    const vtkIdType ids[3] = { t.triangles(i, 0), t.triangles(i, 1), t.triangles(i, 2) };
    polys->InsertNextCell(3, ids);
  }
  output->SetPoints(pts);
  output->SetPolys(polys);
  output->GetPointData()->AddArray(partaware::vtk::ToDataArray(samples, "FaceId"));
  this->UpdateProgress(1.0);
  return 1;
}

void vtkPartAwareSampleTessellation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfTripleVertices: " << this->NumberOfTripleVertices << "\n"
     << indent << "NumberOfSkippedVertices: " << this->NumberOfSkippedVertices << "\n";
}
