#include "vtkPartAwareSegmentation.h"

#include "FuzzySegmentation.h"
#include "Landmarks.h"
#include "PartAwareGraphCache.h"
#include "SpectralSegmentation.h"

#include <vtkCellData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <string>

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
  const int landmarks = partaware::EffectiveLandmarkCount(this->NumberOfLandmarks, nf);
  if (landmarks < std::min(this->NumberOfLandmarks, nf))
  {
    vtkWarningMacro("NumberOfLandmarks " << this->NumberOfLandmarks << ": using " << landmarks
                                         << " (at most " << partaware::kMaxLandmarks
                                         << ", and few enough for 512 MB of distances).");
  }
  // The automatic k reads the thickness changes between parts from the shape diameters
  // (vtkPartAwareReferencePoints), when the input has them.
  Eigen::VectorXd diameters;
  if (this->Method == SPECTRAL && this->NumberOfParts == 0)
  {
    std::string error;
    const std::string name = this->CellArrayName(1, input, error);
    partaware::vtk::CellMatrix values;
    if (error.empty() && !name.empty() &&
      partaware::vtk::FromDataArray(
        cache->Input().polyData->GetCellData()->GetArray(name.c_str()), nf, values) &&
      values.cols() == 1)
    {
      diameters = values.col(0);
    }
    else
    {
      vtkWarningMacro("The input has no cell array '"
        << name << "' of shape diameters: the automatic number of parts sees concave creases "
        << "but not changes of thickness. Run vtkPartAwareReferencePoints upstream.");
    }
  }
  this->UpdateProgress(0.02);
  std::vector<int> labels;
  Eigen::MatrixXd memberships;
  std::vector<bool> fuzzy;
  std::string shortfall;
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
            cache->Graph(), cache->Geometry(), cache->BlendedWeights(), p, progress, diameters);
          labels = std::move(r.labels);
          this->NumberOfPartsFound = r.numberOfParts;
          shortfall = std::move(r.partsShortfall);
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
    if (shortfall.empty())
    {
      shortfall = "clusters split into several large connected pieces are kept as parts, and "
                  "tiny parts are merged into a neighbour";
    }
    vtkWarningMacro("Found " << this->NumberOfPartsFound << " parts instead of the "
                             << this->NumberOfParts << " asked for: " << shortfall << ".");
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
