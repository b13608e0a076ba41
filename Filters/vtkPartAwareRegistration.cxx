#include "vtkPartAwareRegistration.h"

#include "PartAwareMeshAdapter.h"
#include "SpectralRegistration.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <cmath>
#include <exception>

vtkStandardNewMacro(vtkPartAwareRegistration);

namespace
{

/// One vertex per embedded mesh vertex, at the first three coordinates, with the full
/// embedding and the vertex id as point arrays.
void EmbeddingPoints(const partaware::PointMatrix& coordinates, vtkPolyData* out)
{
  const vtkIdType n = coordinates.rows();
  const int k = static_cast<int>(coordinates.cols());
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(n);
  vtkNew<vtkCellArray> verts;
  vtkNew<vtkDoubleArray> embedding;
  embedding->SetName("Embedding");
  embedding->SetNumberOfComponents(k);
  embedding->SetNumberOfTuples(n);
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName("VertexId");
  ids->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3] = { 0, 0, 0 };
    for (int c = 0; c < k; ++c)
    {
      if (c < 3)
        p[c] = coordinates(i, c);
      embedding->SetComponent(i, c, coordinates(i, c));
    }
    pts->SetPoint(i, p);
    verts->InsertNextCell(1, &i);
    ids->SetValue(i, i);
  }
  out->SetPoints(pts);
  out->SetVerts(verts);
  out->GetPointData()->AddArray(embedding);
  out->GetPointData()->AddArray(ids);
}

} // namespace

vtkPartAwareRegistration::vtkPartAwareRegistration()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(3);
  this->SetVolumetricShapeImageArrayName("VolumetricShapeImage");
}

vtkPartAwareRegistration::~vtkPartAwareRegistration()
{
  this->SetVolumetricShapeImageArrayName(nullptr);
}

int vtkPartAwareRegistration::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  (void)port;
  return 1;
}

int vtkPartAwareRegistration::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->NumberOfCandidates = this->NumberOfIterations = 0;
  this->TrimmedResidual = 0.0;
  this->SigmaScaleUsed = 0.0;
  vtkPolyData* inputs[2] = { vtkPolyData::GetData(inputVector[0], 0),
    vtkPolyData::GetData(inputVector[1], 0) };
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  const char* names[2] = { "source", "target" };
  partaware::MetricWeights weights;
  weights.geodesic = this->Alpha;
  weights.angular = 0.0;
  weights.vsi = this->Gamma;
  weights.sdf = 0.0;
  if (std::abs(this->Alpha + this->Gamma - 1.0) > 1e-6)
  {
    vtkErrorMacro("Alpha + Gamma must be 1 (Alpha = " << this->Alpha << ", Gamma = "
                                                      << this->Gamma << ").");
    return 0;
  }
  partaware::vtk::TriangulatedInput meshes[2];
  partaware::ReachMatrix reaches[2];
  for (int side = 0; side < 2; ++side)
  {
    vtkPolyData* input = inputs[side];
    if (!input || input->GetNumberOfCells() == 0 || input->GetNumberOfPoints() == 0)
    {
      vtkErrorMacro("The " << names[side] << " mesh (input port " << side << ") is empty.");
      return 0;
    }
    std::string error;
    if (!partaware::vtk::ToTriangleMesh(input, meshes[side], error))
    {
      vtkErrorMacro("The " << names[side] << " mesh: " << error);
      return 0;
    }
    if (!meshes[side].warning.empty())
    {
      vtkErrorMacro("The " << names[side]
                           << " mesh is not a triangle mesh (correspondences refer to its "
                              "vertices and faces as given; triangulate it first).");
      return 0;
    }
    const std::string problem =
      partaware::CheckRegistrationMesh(meshes[side].mesh, this->EmbeddingDimension + 2);
    if (!problem.empty())
    {
      vtkErrorMacro("The " << names[side] << " mesh: " << problem << ".");
      return 0;
    }
    if (this->Gamma > 0.0)
    {
      const char* name =
        this->VolumetricShapeImageArrayName ? this->VolumetricShapeImageArrayName : "";
      Eigen::MatrixXd values;
      if (!partaware::vtk::FromDataArray(input->GetCellData()->GetArray(name),
            meshes[side].mesh.NumberOfFaces(), values))
      {
        vtkErrorMacro("Gamma > 0, but the " << names[side] << " mesh has no cell array '" << name
                                            << "' with one tuple per face: run "
                                               "vtkPartAwareVolumetricShapeImage on it first, "
                                               "or set Gamma to 0.");
        return 0;
      }
      reaches[side] = values;
    }
  }
  if (this->Gamma > 0.0 && reaches[0].cols() != reaches[1].cols())
  {
    vtkErrorMacro("The VSIs of the two meshes do not match: "
      << 2 * reaches[0].cols() << " directions on the source, " << 2 * reaches[1].cols()
      << " on the target (use the same NumberOfDirections).");
    return 0;
  }
  this->UpdateProgress(0.02);

  partaware::SpectralRegistrationParameters p;
  p.numberOfLandmarks = this->NumberOfLandmarks;
  p.embeddingDimension = this->EmbeddingDimension;
  p.sigmaScale = this->SigmaScale;
  p.icpIterations = this->MaximumIterations;
  p.trimFraction = this->TrimFraction;
  p.numberOfThreads = this->NumberOfThreads;
  partaware::ShapeRegistration r;
  if (!partaware::vtk::RunCore(this, [&] {
        r = partaware::RegisterShapes(meshes[0].mesh, reaches[0], meshes[1].mesh, reaches[1],
          weights, p, partaware::vtk::MakeProgressCallback(this, 0.02, 0.96));
      }))
  {
    return 0;
  }
  this->NumberOfCandidates = r.registration.candidates;
  this->NumberOfIterations = r.registration.iterations;
  this->TrimmedResidual = r.registration.trimmedRms;
  this->SigmaScaleUsed = r.sigmaScale;

  const vtkIdType nv = meshes[0].mesh.NumberOfVertices();
  output->ShallowCopy(inputs[0]);
  vtkNew<vtkIdTypeArray> corresponding;
  corresponding->SetName("CorrespondingVertex");
  corresponding->SetNumberOfTuples(nv);
  vtkNew<vtkDoubleArray> distance;
  distance->SetName("CorrespondenceDistance");
  distance->SetNumberOfTuples(nv);
  for (vtkIdType v = 0; v < nv; ++v)
  {
    corresponding->SetValue(v, r.registration.correspondence[v]);
    distance->SetValue(v, r.registration.residuals(v));
  }
  output->GetPointData()->AddArray(corresponding);
  output->GetPointData()->AddArray(distance);
  output->GetPointData()->SetActiveScalars("CorrespondingVertex");

  const partaware::PointMatrix aligned = r.source.coordinates * r.registration.rotation.transpose();
  EmbeddingPoints(aligned, vtkPolyData::GetData(outputVector, 1));
  EmbeddingPoints(r.target.coordinates, vtkPolyData::GetData(outputVector, 2));
  this->UpdateProgress(1.0);
  return 1;
}

void vtkPartAwareRegistration::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Alpha: " << this->Alpha << "\n"
     << indent << "Gamma: " << this->Gamma << "\n"
     << indent << "NumberOfLandmarks: " << this->NumberOfLandmarks << "\n"
     << indent << "EmbeddingDimension: " << this->EmbeddingDimension << "\n"
     << indent << "SigmaScale: " << this->SigmaScale << "\n"
     << indent << "MaximumIterations: " << this->MaximumIterations << "\n"
     << indent << "TrimFraction: " << this->TrimFraction << "\n"
     << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n"
     << indent << "VolumetricShapeImageArrayName: "
     << (this->VolumetricShapeImageArrayName ? this->VolumetricShapeImageArrayName : "") << "\n"
     << indent << "NumberOfCandidates: " << this->NumberOfCandidates << "\n"
     << indent << "NumberOfIterations: " << this->NumberOfIterations << "\n"
     << indent << "TrimmedResidual: " << this->TrimmedResidual << "\n";
}
