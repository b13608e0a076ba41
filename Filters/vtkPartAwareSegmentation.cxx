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
  const partaware::SpectralSegmentationParameters spectral;
  this->NumberOfParts = spectral.numberOfParts;
  this->MaxParts = spectral.maxParts;
  this->NumberOfLandmarks = spectral.numberOfLandmarks;
  this->FuzzyEpsilon = partaware::FuzzySegmentationParameters().epsilon;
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
  const partaware::vtk::GraphCache* cache = this->UpdateMetricGraph(input);
  if (!cache)
  {
    return 0;
  }
  const int nf = cache->Input().mesh.NumberOfFaces();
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
  const auto common = [this](auto& p) {
    p.numberOfParts = this->NumberOfParts;
    p.maxParts = this->MaxParts;
    p.numberOfLandmarks = this->NumberOfLandmarks;
    p.numberOfThreads = this->NumberOfThreads;
  };
  if (!this->RunCore([&] {
        const auto progress = this->CoreProgress(0.02, 0.98);
        if (this->Method == SPECTRAL)
        {
          partaware::SpectralSegmentationParameters p;
          common(p);
          partaware::SpectralSegmentationResult r = partaware::SpectralSegmentation(
            cache->Graph(), cache->Geometry(), cache->BlendedWeights(), p, progress);
          labels = std::move(r.labels);
          this->NumberOfPartsFound = r.numberOfParts;
        }
        else
        {
          partaware::FuzzySegmentationParameters p;
          common(p);
          p.epsilon = this->FuzzyEpsilon;
          partaware::FuzzySegmentationResult r = partaware::FuzzySegmentation(
            cache->Graph(), cache->Geometry(), cache->BlendedWeights(), p, progress);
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
                                "are kept as parts, and tiny parts are merged into a neighbour.");
  }
  output->ShallowCopy(cache->Input().polyData);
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
     << indent << "FuzzyEpsilon: " << this->FuzzyEpsilon << "\n"
     << indent << "SegmentArrayName: " << (this->SegmentArrayName ? this->SegmentArrayName : "")
     << "\n";
}
