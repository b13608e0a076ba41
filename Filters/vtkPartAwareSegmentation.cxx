#include "vtkPartAwareSegmentation.h"

#include "FuzzySegmentation.h"
#include "PartAwareGraphCache.h"
#include "SpectralSegmentation.h"

#include <vtkCellData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

vtkStandardNewMacro(vtkPartAwareSegmentation);

vtkPartAwareSegmentation::vtkPartAwareSegmentation()
{
  this->SetSegmentArrayName("PartId");
}

vtkPartAwareSegmentation::~vtkPartAwareSegmentation()
{
  this->SetSegmentArrayName(nullptr);
}

int vtkPartAwareSegmentation::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->NumberOfPartsFound = 0;
  this->NumberOfFuzzyFaces = 0;
  this->FuzzyAreaFraction = 0.0;
  if (!this->UpdateMetricGraph(input))
  {
    return 0;
  }
  partaware::vtk::GraphCache& cache = this->Graph();
  const int nf = cache.Input().mesh.NumberOfFaces();
  if (this->NumberOfParts > nf)
  {
    vtkErrorMacro("NumberOfParts " << this->NumberOfParts << " is larger than the number of faces ("
                                   << nf << ").");
    return 0;
  }
  this->UpdateProgress(0.02);
  std::vector<int> labels;
  Eigen::MatrixXd memberships;
  std::vector<bool> fuzzy;
  if (!partaware::vtk::RunCore(this, [&] {
        auto progress = partaware::vtk::MakeProgressCallback(this, 0.02, 0.96);
        if (this->Method == SPECTRAL)
        {
          partaware::SpectralSegmentationParameters p;
          p.numberOfParts = this->NumberOfParts;
          p.maxParts = this->MaxParts;
          p.numberOfLandmarks = this->NumberOfLandmarks;
          p.sigmaScale = this->SigmaScale;
          p.refineBoundaries = this->RefineBoundaries;
          p.minPartAreaFraction = this->MinPartAreaFraction;
          p.numberOfThreads = this->NumberOfThreads;
          partaware::SpectralSegmentationResult r = partaware::SpectralSegmentation(
            cache.Graph(), cache.Geometry(), cache.BlendedWeights(), p, progress);
          labels = std::move(r.labels);
          this->NumberOfPartsFound = r.numberOfParts;
        }
        else
        {
          partaware::FuzzySegmentationParameters p;
          p.numberOfParts = this->NumberOfParts;
          p.maxParts = this->MaxParts;
          p.numberOfLandmarks = this->NumberOfLandmarks;
          p.epsilon = this->FuzzyEpsilon;
          p.minPartAreaFraction = this->MinPartAreaFraction;
          p.numberOfThreads = this->NumberOfThreads;
          partaware::FuzzySegmentationResult r = partaware::FuzzySegmentation(
            cache.Graph(), cache.Geometry(), cache.BlendedWeights(), p, progress);
          labels = std::move(r.labels);
          memberships = std::move(r.memberships);
          fuzzy = std::move(r.fuzzyMask);
          this->NumberOfPartsFound = r.numberOfParts;
          this->NumberOfFuzzyFaces = r.fuzzyFaces;
          this->FuzzyAreaFraction = r.fuzzyAreaFraction;
        }
      }))
  {
    return 0;
  }
  if (this->NumberOfParts > 0 && this->NumberOfPartsFound != this->NumberOfParts)
  {
    vtkWarningMacro("Found " << this->NumberOfPartsFound << " parts instead of the "
                             << this->NumberOfParts
                             << " asked for: clusters split into several large connected pieces "
                                "are kept as parts, and parts below MinPartAreaFraction are merged.");
  }
  output->ShallowCopy(cache.Input().polyData);
  output->GetCellData()->AddArray(partaware::vtk::ToDataArray(labels, this->SegmentArrayName));
  output->GetCellData()->SetActiveScalars(this->SegmentArrayName);
  if (this->Method == FUZZY)
  {
    if (memberships.rows() == nf)
    {
      output->GetCellData()->AddArray(partaware::vtk::ToDataArray(memberships, "PartMembership"));
    }
    if (static_cast<int>(fuzzy.size()) == nf)
    {
      vtkNew<vtkUnsignedCharArray> region;
      region->SetName("FuzzyRegion");
      region->SetNumberOfTuples(nf);
      for (int f = 0; f < nf; ++f)
      {
        region->SetValue(f, fuzzy[f] ? 1 : 0);
      }
      output->GetCellData()->AddArray(region);
    }
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkPartAwareSegmentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Method: " << (this->Method == SPECTRAL ? "Spectral" : "Fuzzy") << "\n"
     << indent << "NumberOfParts: " << this->NumberOfParts << "\n"
     << indent << "MaxParts: " << this->MaxParts << "\n"
     << indent << "NumberOfLandmarks: " << this->NumberOfLandmarks << "\n"
     << indent << "SigmaScale: " << this->SigmaScale << "\n"
     << indent << "RefineBoundaries: " << this->RefineBoundaries << "\n"
     << indent << "FuzzyEpsilon: " << this->FuzzyEpsilon << "\n"
     << indent << "MinPartAreaFraction: " << this->MinPartAreaFraction << "\n"
     << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n"
     << indent << "SegmentArrayName: " << (this->SegmentArrayName ? this->SegmentArrayName : "")
     << "\n";
}
