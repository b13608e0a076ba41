#include "vtkPartAwareSampling.h"

#include "FarthestPointSampling.h"
#include "PartAwareGraphCache.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>


vtkStandardNewMacro(vtkPartAwareSampling);

vtkPartAwareSampling::vtkPartAwareSampling()
{
  this->SetNumberOfOutputPorts(2);
  this->SetMetricToSampling();
  const partaware::FarthestPointSamplingParameters defaults;
  this->NumberOfSamples = defaults.numberOfSamples;
  this->SamplingRate = defaults.samplingRate;
  this->FirstSample = defaults.firstSample;
}

int vtkPartAwareSampling::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* samplesOutput = vtkPolyData::GetData(outputVector, 1);
  this->NumberOfSamplesTaken = 0;
  this->NumberOfComponents = 0;
  const partaware::vtk::GraphCache* cache = this->UpdateMetricGraph(input);
  if (!cache)
  {
    return 0;
  }
  const int nf = cache->Input().mesh.NumberOfFaces();
  if (this->FirstSample >= nf)
  {
    vtkErrorMacro("FirstSample " << this->FirstSample << " is outside [0, " << nf << ").");
    return 0;
  }
  this->UpdateProgress(0.02);
  partaware::FarthestPointSamplingResult result;
  partaware::FarthestPointSamplingParameters p;
  p.numberOfSamples = this->NumberOfSamples;
  p.samplingRate = this->SamplingRate;
  p.firstSample = static_cast<int>(this->FirstSample);
  if (!this->RunCore([&] {
        result = partaware::FarthestPointSampling(cache->Graph(), cache->BlendedWeights(), p,
          this->CoreProgress(0.02, 0.98));
      }))
  {
    return 0;
  }
  this->NumberOfSamplesTaken = static_cast<int>(result.samples.size());
  this->NumberOfComponents = result.numberOfComponents;

  output->ShallowCopy(cache->Input().polyData);
  vtkNew<vtkUnsignedCharArray> isSample;
  isSample->SetName("PartAwareSample");
  isSample->SetNumberOfTuples(nf);
  isSample->FillValue(0);
  for (int s : result.samples)
  {
    isSample->SetValue(s, 1);
  }
  vtkCellData* cd = output->GetCellData();
  cd->AddArray(isSample);
  cd->AddArray(partaware::vtk::ToDataArray(result.region, "PartAwareSampleRegion"));
  cd->AddArray(partaware::vtk::ToDataArray(result.distance, "PartAwareSampleDistance"));
  cd->SetActiveScalars("PartAwareSampleRegion");

  const partaware::Points& centroids = cache->Geometry().centroids;
  const int ns = this->NumberOfSamplesTaken;
  Eigen::MatrixXd positions(ns, 3);
  std::vector<int> order(ns);
  for (int i = 0; i < ns; ++i)
  {
    positions.row(i) = centroids.row(result.samples[i]);
    order[i] = i;
  }
  partaware::vtk::ToVertices(positions, samplesOutput);
  samplesOutput->GetPointData()->AddArray(partaware::vtk::ToDataArray(result.samples, "FaceId"));
  samplesOutput->GetPointData()->AddArray(partaware::vtk::ToDataArray(order, "SampleOrder"));
  samplesOutput->GetPointData()->AddArray(
    partaware::vtk::ToDataArray(result.selectionDistance, "SelectionDistance"));
  this->UpdateProgress(1.0);
  return 1;
}

void vtkPartAwareSampling::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfSamples: " << this->NumberOfSamples << "\n"
     << indent << "SamplingRate: " << this->SamplingRate << "\n"
     << indent << "FirstSample: " << this->FirstSample << "\n";
}
