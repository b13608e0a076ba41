#include "vtkPartAwareReferencePoints.h"

#include "PartAwareMeshAdapter.h"
#include "PartAwareRayCasterFactory.h"
#include "ReferencePoints.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

vtkStandardNewMacro(vtkPartAwareReferencePoints);

vtkPartAwareReferencePoints::vtkPartAwareReferencePoints()
{
  this->SetNumberOfOutputPorts(2);
  this->SetShapeDiameterArrayName("ShapeDiameter");
  this->SetReferencePointArrayName("ReferencePoint");
}

vtkPartAwareReferencePoints::~vtkPartAwareReferencePoints()
{
  this->SetShapeDiameterArrayName(nullptr);
  this->SetReferencePointArrayName(nullptr);
}

int vtkPartAwareReferencePoints::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* pointsOutput = vtkPolyData::GetData(outputVector, 1);
  this->NumberOfFacesWithoutHit = 0;
  if (!input || input->GetNumberOfCells() == 0)
  {
    vtkErrorMacro("The input mesh is empty.");
    return 0;
  }
  partaware::vtk::TriangulatedInput mesh;
  std::string error;
  if (!partaware::vtk::ToTriangleMesh(input, mesh, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  if (!mesh.warning.empty())
  {
    vtkWarningMacro(<< mesh.warning);
  }
  if (!mesh.qualityWarning.empty())
  {
    vtkWarningMacro(<< mesh.qualityWarning);
  }
  partaware::ReferencePoints result;
  if (!partaware::vtk::RunCore(this, [&] {
        const partaware::FaceGeometry geometry = partaware::ComputeFaceGeometry(mesh.mesh);
        const partaware::DualGraph graph = partaware::BuildDualGraph(mesh.mesh);
        auto caster = partaware::vtk::MakeRayCaster(
          this, this->RayCastingBackend, mesh.mesh, mesh.polyData);
        this->UpdateProgress(0.05);
        partaware::ReferencePointParameters p;
        p.numberOfRays = this->NumberOfRays;
        p.smoothingIterations = this->SmoothingIterations;
        p.numberOfThreads = this->NumberOfThreads;
        result = partaware::ComputeReferencePoints(mesh.mesh, geometry, graph, *caster, p,
          partaware::vtk::MakeProgressCallback(this, 0.05, 0.95));
      }))
  {
    return 0;
  }
  const int nf = mesh.mesh.NumberOfFaces();
  for (int f = 0; f < nf; ++f)
  {
    this->NumberOfFacesWithoutHit += result.allRaysMissed[f] ? 1 : 0;
  }
  if (this->NumberOfFacesWithoutHit > 0)
  {
    vtkWarningMacro(<< this->NumberOfFacesWithoutHit << " of " << nf
                    << " faces got no valid ray hit (open mesh or inverted normals?); they are "
                       "flagged in the AllRaysMissed array.");
  }

  output->ShallowCopy(mesh.polyData);
  vtkCellData* cd = output->GetCellData();
  auto sdf = partaware::vtk::ToDataArray(
    Eigen::MatrixXd(result.diameters), this->ShapeDiameterArrayName);
  cd->AddArray(sdf);
  cd->AddArray(partaware::vtk::ToDataArray(
    Eigen::MatrixXd(result.points), this->ReferencePointArrayName));
  cd->AddArray(partaware::vtk::ToDataArray(Eigen::MatrixXd(result.rawPoints), "RawReferencePoint"));
  vtkNew<vtkUnsignedCharArray> missed;
  missed->SetName("AllRaysMissed");
  missed->SetNumberOfTuples(nf);
  vtkNew<vtkIntArray> missedRays;
  missedRays->SetName("MissedRays");
  missedRays->SetNumberOfTuples(nf);
  for (int f = 0; f < nf; ++f)
  {
    missed->SetValue(f, result.allRaysMissed[f]);
    missedRays->SetValue(f, result.missedRays(f));
  }
  cd->AddArray(missed);
  cd->AddArray(missedRays);
  cd->SetActiveScalars(this->ShapeDiameterArrayName);

  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(nf);
  vtkNew<vtkCellArray> verts;
  vtkNew<vtkIntArray> faceId;
  faceId->SetName("FaceId");
  faceId->SetNumberOfTuples(nf);
  for (int f = 0; f < nf; ++f)
  {
    pts->SetPoint(f, result.points(f, 0), result.points(f, 1), result.points(f, 2));
    const vtkIdType id = f;
    verts->InsertNextCell(1, &id);
    faceId->SetValue(f, f);
  }
  pointsOutput->SetPoints(pts);
  pointsOutput->SetVerts(verts);
  pointsOutput->GetPointData()->AddArray(faceId);
  pointsOutput->GetPointData()->AddArray(sdf);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkPartAwareReferencePoints::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ConeOpeningAngle: " << this->ConeOpeningAngle << "\n"
     << indent << "NumberOfRays: " << this->NumberOfRays << "\n"
     << indent << "SmoothingIterations: " << this->SmoothingIterations << "\n"
     << indent << "SmoothingWeight: " << this->SmoothingWeight << "\n"
     << indent << "EuclideanNeighbours: " << this->EuclideanNeighbours << "\n"
     << indent << "EuclideanRadius: " << this->EuclideanRadius << "\n"
     << indent << "KeepVisible: " << this->KeepVisible << "\n"
     << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n"
     << indent << "RayCastingBackend: " << partaware::vtk::BackendName(this->RayCastingBackend)
     << "\n"
     << indent << "ShapeDiameterArrayName: " << this->ShapeDiameterArrayName << "\n"
     << indent << "ReferencePointArrayName: " << this->ReferencePointArrayName << "\n";
}
