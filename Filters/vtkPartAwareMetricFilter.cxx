#include "vtkPartAwareMetricFilter.h"

#include "PartAwareGraphCache.h"

#include <vtkPolyData.h>

vtkPartAwareMetricFilter::vtkPartAwareMetricFilter()
  : Cache(new partaware::vtk::GraphCache)
{
  this->SetVolumetricShapeImageArrayName("VolumetricShapeImage");
  this->SetShapeDiameterArrayName("ShapeDiameter");
}

vtkPartAwareMetricFilter::~vtkPartAwareMetricFilter()
{
  this->SetVolumetricShapeImageArrayName(nullptr);
  this->SetShapeDiameterArrayName(nullptr);
}

void vtkPartAwareMetricFilter::SetWeights(double alpha, double beta, double gamma, double delta)
{
  this->SetAlpha(alpha);
  this->SetBeta(beta);
  this->SetGamma(gamma);
  this->SetDelta(delta);
}

bool vtkPartAwareMetricFilter::SetWeightsToPreset(const char* name)
{
  return partaware::vtk::RunCore(this, [&] {
    const partaware::MetricWeights w = partaware::MetricWeights::Preset(name ? name : "");
    this->SetWeights(w.geodesic, w.angular, w.vsi, w.sdf);
  });
}

void vtkPartAwareMetricFilter::SetWeightsToSegmentation() { this->SetWeightsToPreset("segmentation"); }
void vtkPartAwareMetricFilter::SetWeightsToRegistration() { this->SetWeightsToPreset("registration"); }
void vtkPartAwareMetricFilter::SetWeightsToSampling() { this->SetWeightsToPreset("sampling"); }
void vtkPartAwareMetricFilter::SetWeightsToRetrieval() { this->SetWeightsToPreset("retrieval"); }
void vtkPartAwareMetricFilter::SetWeightsToGeodesic() { this->SetWeightsToPreset("geodesic"); }
void vtkPartAwareMetricFilter::SetWeightsToGeodesicAngular()
{
  this->SetWeightsToPreset("geodesic-angular");
}
void vtkPartAwareMetricFilter::SetWeightsToShapeDiameter() { this->SetWeightsToPreset("sdf"); }

partaware::vtk::GraphCache& vtkPartAwareMetricFilter::Graph()
{
  return *this->Cache;
}

bool vtkPartAwareMetricFilter::UpdateMetricGraph(vtkPolyData* input)
{
  return this->UpdateMetricGraph(input, this->Alpha, this->Beta, this->Gamma, this->Delta);
}

bool vtkPartAwareMetricFilter::UpdateMetricGraph(
  vtkPolyData* input, double alpha, double beta, double gamma, double delta)
{
  if (!input || input->GetNumberOfCells() == 0)
  {
    vtkErrorMacro("The input mesh is empty.");
    return false;
  }
  partaware::MetricWeights weights;
  weights.geodesic = alpha;
  weights.angular = beta;
  weights.vsi = gamma;
  weights.sdf = delta;
  static const partaware::VsiGaussianFit fits[] = { partaware::VsiGaussianFit::PerEdge,
    partaware::VsiGaussianFit::Global, partaware::VsiGaussianFit::None,
    partaware::VsiGaussianFit::Clipped };
  partaware::VsiWeightParameters vsiWeighting;
  vsiWeighting.fit = fits[this->VsiWeighting];
  vsiWeighting.outlierDeviations = this->VsiOutlierDeviations;
  vsiWeighting.medianRings = this->VsiMedianPasses;
  vsiWeighting.clipSlope = this->VsiClipSlope;
  std::string error, warning;
  if (!this->Cache->Update(input, weights, this->VolumetricShapeImageArrayName,
        this->ShapeDiameterArrayName, vsiWeighting, error, warning))
  {
    vtkErrorMacro(<< error);
    return false;
  }
  if (!warning.empty())
  {
    vtkWarningMacro(<< warning);
  }
  return true;
}

void vtkPartAwareMetricFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Alpha: " << this->Alpha << "\n"
     << indent << "Beta: " << this->Beta << "\n"
     << indent << "Gamma: " << this->Gamma << "\n"
     << indent << "Delta: " << this->Delta << "\n"
     << indent << "VsiWeighting: " << this->VsiWeighting << "\n"
     << indent << "VsiOutlierDeviations: " << this->VsiOutlierDeviations << "\n"
     << indent << "VsiMedianPasses: " << this->VsiMedianPasses << "\n"
     << indent << "VsiClipSlope: " << this->VsiClipSlope << "\n"
     << indent << "VolumetricShapeImageArrayName: "
     << (this->VolumetricShapeImageArrayName ? this->VolumetricShapeImageArrayName : "") << "\n"
     << indent << "ShapeDiameterArrayName: "
     << (this->ShapeDiameterArrayName ? this->ShapeDiameterArrayName : "") << "\n";
}
