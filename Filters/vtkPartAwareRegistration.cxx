#include "vtkPartAwareRegistration.h"

#include "Landmarks.h"

#include "PartAwareMeshAdapter.h"
#include "PartAwareMetric.h"
#include "SpectralRegistration.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDataObject.h>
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
#include <numeric>
#include <exception>
#include <utility>

vtkStandardNewMacro(vtkPartAwareRegistration);

namespace
{

/// One vertex per embedded mesh vertex, at the first three coordinates, with the full
/// embedding and the vertex id as point arrays.
void EmbeddingPoints(const partaware::PointMatrix& coordinates, vtkPolyData* out)
{
  const Eigen::MatrixXd embedding = coordinates;
  partaware::vtk::ToVertices(embedding, out);
  std::vector<int> ids(embedding.rows());
  std::iota(ids.begin(), ids.end(), 0);
  out->GetPointData()->AddArray(partaware::vtk::ToDataArray(embedding, "Embedding"));
  out->GetPointData()->AddArray(partaware::vtk::ToDataArray(ids, "VertexId"));
}

} // namespace

vtkPartAwareRegistration::vtkPartAwareRegistration()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(3);
  const partaware::MetricWeights metric =
    partaware::MetricWeights::Preset(partaware::Metric::Registration);
  this->Weights[0] = metric.geodesic;
  this->Weights[1] = metric.vsi;
  this->NumberOfLandmarks = partaware::SpectralRegistrationParameters().numberOfLandmarks;
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, "VolumetricShapeImage");
}

vtkPartAwareRegistration::~vtkPartAwareRegistration() = default;

void vtkPartAwareRegistration::SetWeights(double alpha, double gamma)
{
  if (this->Weights[0] == alpha && this->Weights[1] == gamma)
  {
    return;
  }
  this->Weights[0] = alpha;
  this->Weights[1] = gamma;
  this->Modified();
}

void vtkPartAwareRegistration::GetWeights(double weights[2])
{
  weights[0] = this->Weights[0];
  weights[1] = this->Weights[1];
}

double* vtkPartAwareRegistration::GetWeights()
{
  return this->Weights;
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
  weights.geodesic = this->Weights[0];
  weights.angular = 0.0;
  weights.vsi = this->Weights[1];
  weights.sdf = 0.0;
  const std::string invalid = weights.Validate();
  if (!invalid.empty())
  {
    vtkErrorMacro("Weights (" << this->Weights[0] << ", " << this->Weights[1]
                              << ") must each lie in [0, 1] and sum to 1.");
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
    if (!partaware::vtk::ToTriangleMesh(input, meshes[side], error, this->AutoOrient))
    {
      vtkErrorMacro("The " << names[side] << " mesh: " << error);
      return 0;
    }
    if (meshes[side].flippedComponents > 0)
    {
      vtkWarningMacro("The " << names[side] << " mesh: " << meshes[side].qualityWarning);
    }
    if (!meshes[side].warning.empty())
    {
      vtkErrorMacro("The " << names[side]
                           << " mesh is not a triangle mesh (correspondences refer to its "
                              "vertices and faces as given; triangulate it first).");
      return 0;
    }
    const std::string problem = partaware::CheckRegistrationMesh(meshes[side].mesh,
      partaware::SpectralRegistrationParameters().embeddingDimension + 2);
    if (!problem.empty())
    {
      vtkErrorMacro("The " << names[side] << " mesh: " << problem << ".");
      return 0;
    }
    if (weights.vsi > 0.0)
    {
      int association = vtkDataObject::FIELD_ASSOCIATION_CELLS;
      vtkDataArray* array = this->GetInputArrayToProcess(0, input, association);
      partaware::vtk::CellMatrix values;
      if (association != vtkDataObject::FIELD_ASSOCIATION_CELLS ||
        !partaware::vtk::FromDataArray(array, meshes[side].mesh.NumberOfFaces(), values))
      {
        vtkInformation* info = this->GetInputArrayInformation(0);
        const char* name = info && info->Has(vtkDataObject::FIELD_NAME())
          ? info->Get(vtkDataObject::FIELD_NAME())
          : "";
        vtkErrorMacro("gamma > 0, but the " << names[side] << " mesh has no cell array '" << name
                                            << "' with one tuple per face: run "
                                               "vtkPartAwareVolumetricShapeImage on it first, "
                                               "or set gamma to 0.");
        return 0;
      }
      reaches[side] = std::move(values);
    }
  }
  if (weights.vsi > 0.0 && reaches[0].cols() != reaches[1].cols())
  {
    vtkErrorMacro("The VSIs of the two meshes do not match: "
      << 2 * reaches[0].cols() << " directions on the source, " << 2 * reaches[1].cols()
      << " on the target (use the same NumberOfDirections).");
    return 0;
  }
  this->UpdateProgress(0.02);

  partaware::SpectralRegistrationParameters p;
  p.numberOfLandmarks = this->NumberOfLandmarks;
  for (int side = 0; side < 2; ++side)
  {
    const int nv = meshes[side].mesh.NumberOfVertices();
    const int used = partaware::EffectiveLandmarkCount(this->NumberOfLandmarks, nv);
    if (used < std::min(this->NumberOfLandmarks, nv))
    {
      vtkWarningMacro("NumberOfLandmarks " << this->NumberOfLandmarks << ": using " << used
                                           << " on the " << names[side] << " mesh (at most "
                                           << partaware::kMaxLandmarks
                                           << ", and few enough for 512 MB of distances).");
    }
  }
  p.numberOfThreads = this->NumberOfThreads;
  partaware::ShapeRegistration r;
  if (!this->RunCore([&] {
        r = partaware::RegisterShapes(meshes[0].mesh, reaches[0], meshes[1].mesh, reaches[1],
          weights, p, this->CoreProgress(0.02, 0.98));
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
  os << indent << "Weights: " << this->Weights[0] << " " << this->Weights[1] << "\n"
     << indent << "NumberOfLandmarks: " << this->NumberOfLandmarks << "\n"
     << indent << "NumberOfCandidates: " << this->NumberOfCandidates << "\n"
     << indent << "NumberOfIterations: " << this->NumberOfIterations << "\n"
     << indent << "TrimmedResidual: " << this->TrimmedResidual << "\n";
}
