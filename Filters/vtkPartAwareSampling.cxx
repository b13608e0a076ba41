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
  this->SetWeightsToSampling();
}

int vtkPartAwareSampling::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* samplesOutput = vtkPolyData::GetData(outputVector, 1);
  this->NumberOfSamplesTaken = 0;
  this->NumberOfComponents = 0;
  if (!this->UpdateMetricGraph(input))
  {
    return 0;
  }
  partaware::vtk::GraphCache& cache = this->Graph();
  const int nf = cache.Input().mesh.NumberOfFaces();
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
  if (!partaware::vtk::RunCore(this, [&] {
        result = partaware::FarthestPointSampling(cache.Graph(), cache.BlendedWeights(), p,
          partaware::vtk::MakeProgressCallback(this, 0.02, 0.96));
      }))
  {
    return 0;
  }
  this->NumberOfSamplesTaken = static_cast<int>(result.samples.size());
  this->NumberOfComponents = result.numberOfComponents;

  output->ShallowCopy(cache.Input().polyData);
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

  const partaware::Points& centroids = cache.Geometry().centroids;
  const vtkIdType ns = this->NumberOfSamplesTaken;
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(ns);
  vtkNew<vtkCellArray> verts;
  vtkNew<vtkIntArray> faceId, order;
  faceId->SetName("FaceId");
  faceId->SetNumberOfTuples(ns);
  order->SetName("SampleOrder");
  order->SetNumberOfTuples(ns);
  for (vtkIdType i = 0; i < ns; ++i)
  {
    const int f = result.samples[i];
    pts->SetPoint(i, centroids(f, 0), centroids(f, 1), centroids(f, 2));
    verts->InsertNextCell(1, &i);
    faceId->SetValue(i, f);
    order->SetValue(i, static_cast<int>(i));
  }
  samplesOutput->SetPoints(pts);
  samplesOutput->SetVerts(verts);
  samplesOutput->GetPointData()->AddArray(faceId);
  samplesOutput->GetPointData()->AddArray(order);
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
