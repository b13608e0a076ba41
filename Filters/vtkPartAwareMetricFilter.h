/**
 * @class   vtkPartAwareMetricFilter
 * @brief   abstract base of the filters that measure distances with the part-aware metric
 *
 * Holds what vtkPartAwareDistance, vtkPartAwareSegmentation and vtkPartAwareSampling share: the
 * blend weights of paper eq. 3,
 *
 *   w(e) = Alpha * geodesic(e) + Beta * angular(e) + Gamma * vsi(e) + Delta * sdf(e),
 *
 * each term linearly normalised to [0, 1] by dividing by its maximum (partaware::NormalizeWeights),
 * and the names of the input arrays the VSI and SDF terms are read from. The weights lie in
 * [0, 1] and must sum to 1 (checked at update time); the default is the paper's segmentation
 * setting (0.01, 0.195, 0.795, 0). Out-of-range weights are not clamped: the update fails with
 * an error naming the weight, so a wrong blend never passes silently. The terms:
 * - geodesic(e) = |c_i - m_e| + |c_j - m_e| (face centroids, shared-edge midpoint; §3);
 * - angular(e)  = acos(n_i . n_j) / pi on concave edges, 0 on convex ones (§3);
 * - vsi(e)      = the VSI difference of the two faces (§4.3, see partaware::VsiWeights) from the
 *                 cell array VolumetricShapeImageArrayName (vtkPartAwareVolumetricShapeImage);
 * - sdf(e)      = |sdf_i - sdf_j|, the SDF distance of Fig. 7, from the cell array
 *                 ShapeDiameterArrayName (vtkPartAwareReferencePoints).
 * A non-zero Gamma (Delta) without its array is an error.
 *
 * The dual graph and the per-term weights are cached on the input's MTime; the blended graph is
 * rebuilt only when the weights change.
 *
 * @sa vtkPartAwareDistance vtkPartAwareSegmentation
 */
#ifndef vtkPartAwareMetricFilter_h
#define vtkPartAwareMetricFilter_h

#include "PartAwareFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <memory> // For std::unique_ptr

namespace partaware
{
namespace vtk
{
class GraphCache;
}
}

class PARTAWAREFILTERS_EXPORT vtkPartAwareMetricFilter : public vtkPolyDataAlgorithm
{
public:
  vtkTypeMacro(vtkPartAwareMetricFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Weight of the geodesic graph (alpha). Range [0, 1] (checked at update); default 0.01.
   */
  vtkSetMacro(Alpha, double);
  vtkGetMacro(Alpha, double);
  ///@}

  ///@{
  /**
   * Weight of the angular graph (beta). Range [0, 1] (checked at update); default 0.195.
   */
  vtkSetMacro(Beta, double);
  vtkGetMacro(Beta, double);
  ///@}

  ///@{
  /**
   * Weight of the VSI graph (gamma). Range [0, 1] (checked at update); default 0.795.
   */
  vtkSetMacro(Gamma, double);
  vtkGetMacro(Gamma, double);
  ///@}

  ///@{
  /**
   * Weight of the SDF graph (delta, Fig. 7's SDF distance). Range [0, 1] (checked at update); default 0.
   */
  vtkSetMacro(Delta, double);
  vtkGetMacro(Delta, double);
  ///@}

  /**
   * Set (Alpha, Beta, Gamma, Delta) at once.
   */
  void SetWeights(double alpha, double beta, double gamma, double delta = 0.0);

  ///@{
  /**
   * The paper's settings and the surface-only baselines (partaware::MetricWeights::Preset):
   * segmentation (0.01, 0.195, 0.795), registration (0.1, 0, 0.9), sampling (0.01, 0, 0.99),
   * retrieval (0.02, 0, 0.98), geodesic (1, 0, 0), geodesic-angular (0.2, 0.8, 0), shape
   * diameter (delta 1).
   */
  void SetWeightsToSegmentation();
  void SetWeightsToRegistration();
  void SetWeightsToSampling();
  void SetWeightsToRetrieval();
  void SetWeightsToGeodesic();
  void SetWeightsToGeodesicAngular();
  void SetWeightsToShapeDiameter();
  /** By name ("segmentation", "registration", ...); false (and an error) for an unknown name. */
  bool SetWeightsToPreset(const char* name);
  ///@}

  ///@{
  /**
   * Name of the input cell array of VSI reaches (m/2 components). Default
   * "VolumetricShapeImage".
   */
  vtkSetStringMacro(VolumetricShapeImageArrayName);
  vtkGetStringMacro(VolumetricShapeImageArrayName);
  ///@}

  ///@{
  /**
   * Name of the input cell array of shape diameters. Default "ShapeDiameter".
   */
  vtkSetStringMacro(ShapeDiameterArrayName);
  vtkGetStringMacro(ShapeDiameterArrayName);
  ///@}

  ///@{
  /**
   * How the VSI difference of a dual edge weights its direction pairs (paper §4.3, see
   * partaware::VsiWeights), in [0, 3]: 0 = a Gaussian fitted to the edge's own squared reach
   * differences, outliers above mean + 2 sigma dropped (the most literal reading of the paper);
   * 1 = the same with one Gaussian fitted to the squared differences of all edges, outliers
   * dropped; 2 = no weighting (plain mean); 3 = the pooled fit of 1, outliers clipped to
   * mean + 2 sigma instead of dropped, plain mean of the clipped values (default). Default 3,
   * chosen on the segmentation benchmark (76 PSB meshes, spectral, sigma 0.3: Rand Index error
   * 0.109 clipped, 0.135 global in one run, 0.160 none, 0.156 per edge in earlier ones; see
   * Testing/Benchmark/RESULTS-segmentation.md); vtkPartAwareShapeDistribution sets 1 (better
   * for retrieval). With 2 the iso-contours of the T shape bunch
   * on its flat part boundary as in the paper's Fig. 1(d); with the others they rise through a
   * band around it.
   */
  vtkSetClampMacro(VsiWeighting, int, 0, 3);
  vtkGetMacro(VsiWeighting, int);
  void SetVsiWeightingToPerEdge() { this->SetVsiWeighting(0); }
  void SetVsiWeightingToGlobal() { this->SetVsiWeighting(1); }
  void SetVsiWeightingToNone() { this->SetVsiWeighting(2); }
  void SetVsiWeightingToClipped() { this->SetVsiWeighting(3); }
  ///@}

  ///@{
  /**
   * c of the outlier limit mean + c sigma of VsiWeighting 0, 1 and 3, in [0, 100]. Default 2
   * (the paper's "two deviations above the mean").
   */
  vtkSetClampMacro(VsiOutlierDeviations, double, 0.0, 100.0);
  vtkGetMacro(VsiOutlierDeviations, double);
  ///@}

  ///@{
  /**
   * Passes of the per-pair median filter of the reaches over each face and its edge neighbours
   * before the VSI differences are taken (partaware::MedianFilterReaches), in [0, 5]: it removes
   * the reach of a single face that disagrees with all its neighbours (a ray pair slipping
   * through a gap) and keeps steps (part boundaries) in place. Default 0 (benchmark, spectral:
   * with VsiWeighting 2 it improves the Rand Index error from 0.160 to 0.122, with 3 it does
   * not help: 0.115 at c = 3 against 0.112 without).
   */
  vtkSetClampMacro(VsiMedianPasses, int, 0, 5);
  vtkGetMacro(VsiMedianPasses, int);
  ///@}

  ///@{
  /**
   * VsiWeighting 3 only: slope above the clip limit L, in [0, 1]: a squared reach difference
   * d > L counts as L + slope (d - L); 0 = hard clip, 1 = no clip (= VsiWeighting 2). Default 0
   * (the benchmark measured every slope tried, 0.1-0.3, worse).
   */
  vtkSetClampMacro(VsiClipSlope, double, 0.0, 1.0);
  vtkGetMacro(VsiClipSlope, double);
  ///@}

protected:
  vtkPartAwareMetricFilter();
  ~vtkPartAwareMetricFilter() override;

  /// Brings the metric graph up to date for `input`; false after a vtkErrorMacro.
  bool UpdateMetricGraph(vtkPolyData* input);
  /// The same with explicit weights instead of Alpha..Delta (e.g. a fixed geodesic metric).
  bool UpdateMetricGraph(vtkPolyData* input, double alpha, double beta, double gamma, double delta);
  partaware::vtk::GraphCache& Graph();

  double Alpha = 0.01;
  double Beta = 0.195;
  double Gamma = 0.795;
  double Delta = 0.0;
  int VsiWeighting = 3;
  // The core's defaults (partaware::VsiWeightParameters; TestPartAwareDistance checks they agree).
  double VsiOutlierDeviations = 2.0;
  int VsiMedianPasses = 0;
  double VsiClipSlope = 0.0;
  char* VolumetricShapeImageArrayName = nullptr;
  char* ShapeDiameterArrayName = nullptr;

private:
  vtkPartAwareMetricFilter(const vtkPartAwareMetricFilter&) = delete;
  void operator=(const vtkPartAwareMetricFilter&) = delete;

  std::unique_ptr<partaware::vtk::GraphCache> Cache;
};

#endif
