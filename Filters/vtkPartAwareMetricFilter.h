/**
 * @class   vtkPartAwareMetricFilter
 * @brief   abstract base of the filters that measure distances with the part-aware metric
 *
 * Holds what vtkPartAwareDistance, vtkPartAwareSegmentation, vtkPartAwareSampling and
 * vtkPartAwareShapeDistribution share: the metric, a blend of four dual-graph edge weights
 * (paper eq. 3, plus the SDF term of Fig. 7),
 *
 *   w(e) = alpha * geodesic(e) + beta * angular(e) + gamma * vsi(e) + delta * sdf(e),
 *
 * each term linearly normalised to [0, 1] by dividing by its maximum (partaware::NormalizeWeights):
 * - geodesic(e) = |c_i - m_e| + |c_j - m_e| (face centroids, shared-edge midpoint; §3);
 * - angular(e)  = acos(n_i . n_j) / pi on concave edges, 0 on convex ones (§3);
 * - vsi(e)      = the VSI difference of the two faces (§4.3, see VsiWeighting) from input
 *                 array 0, by default the cell array "VolumetricShapeImage"
 *                 (vtkPartAwareVolumetricShapeImage);
 * - sdf(e)      = |sdf_i - sdf_j|, the SDF distance of Fig. 7, from input array 1, by default
 *                 the cell array "ShapeDiameter" (vtkPartAwareReferencePoints).
 * Choose the input arrays with SetInputArrayToProcess(idx, 0, 0,
 * vtkDataObject::FIELD_ASSOCIATION_CELLS, name). A non-zero gamma (delta) without its array is
 * an error.
 *
 * The metric is a named preset (SetMetricToSegmentation() ...) or four weights set with
 * SetWeights(); the weights must each lie in [0, 1] and sum to 1, checked at update time: an
 * invalid blend is an error naming the weights, and the filter produces no output.
 *
 * The dual graph and the per-term weights are cached on the input's MTime; the blended graph is
 * rebuilt only when the weights change.
 *
 * @sa vtkPartAwareDistance vtkPartAwareSegmentation vtkPartAwareSampling
 */
#ifndef vtkPartAwareMetricFilter_h
#define vtkPartAwareMetricFilter_h

#include "PartAwareFiltersModule.h" // For export macro
#include "vtkPartAwareAlgorithm.h"

#include <memory> // For std::unique_ptr
#include <string> // For std::string

namespace partaware
{
namespace vtk
{
class GraphCache;
}
}

class PARTAWAREFILTERS_EXPORT vtkPartAwareMetricFilter : public vtkPartAwareAlgorithm
{
public:
  vtkTypeMacro(vtkPartAwareMetricFilter, vtkPartAwareAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The named metrics, as weights (alpha, beta, gamma, delta): the paper's settings for
   * SEGMENTATION (0.01, 0.195, 0.795, 0; §5.1), SAMPLING (0.01, 0, 0.99, 0; §5.3) and
   * RETRIEVAL (0.02, 0, 0.98, 0; §5.4), and the surface-only metrics it compares with:
   * GEODESIC (1, 0, 0, 0), GEODESIC_ANGULAR (0.2, 0.8, 0, 0) and SHAPE_DIAMETER (0, 0, 0, 1).
   * CUSTOM is the blend given to SetWeights().
   */
  enum Metrics
  {
    SEGMENTATION = 0,
    SAMPLING,
    RETRIEVAL,
    GEODESIC,
    GEODESIC_ANGULAR,
    SHAPE_DIAMETER,
    CUSTOM
  };

  ///@{
  /**
   * The metric. Default: SEGMENTATION (vtkPartAwareSampling: SAMPLING,
   * vtkPartAwareShapeDistribution: RETRIEVAL). The surface-only metrics need no upstream ray
   * casting: use them for comparison or on open or broken meshes.
   */
  vtkSetClampMacro(Metric, int, SEGMENTATION, CUSTOM);
  vtkGetMacro(Metric, int);
  void SetMetricToSegmentation() { this->SetMetric(SEGMENTATION); }
  void SetMetricToSampling() { this->SetMetric(SAMPLING); }
  void SetMetricToRetrieval() { this->SetMetric(RETRIEVAL); }
  void SetMetricToGeodesic() { this->SetMetric(GEODESIC); }
  void SetMetricToGeodesicAngular() { this->SetMetric(GEODESIC_ANGULAR); }
  void SetMetricToShapeDiameter() { this->SetMetric(SHAPE_DIAMETER); }
  ///@}

  ///@{
  /**
   * A custom blend: the weights of the geodesic, angular, VSI and SDF terms, each in [0, 1],
   * summing to 1 (checked at update time). Sets Metric to CUSTOM. GetWeights() returns the
   * weights in effect: those of the preset, or the custom ones.
   */
  void SetWeights(double alpha, double beta, double gamma, double delta);
  void GetWeights(double weights[4]);
  double* GetWeights() VTK_SIZEHINT(4);
  ///@}

  /**
   * How the VSI difference of two faces treats outlier direction pairs (paper §4.3,
   * partaware::VsiWeighting): CLIPPED (default) clips the squared reach differences at
   * mean + 2 deviations of all edges; GLOBAL weights them by the paper's Gaussian and drops
   * those above (better for retrieval, vtkPartAwareShapeDistribution's default); MEDIAN
   * median-filters the reaches once and takes the plain mean.
   */
  enum VsiWeightings
  {
    CLIPPED = 0,
    GLOBAL,
    MEDIAN
  };

  ///@{
  /**
   * The VSI outlier rule. Default CLIPPED (vtkPartAwareShapeDistribution: GLOBAL).
   */
  vtkSetClampMacro(VsiWeighting, int, CLIPPED, MEDIAN);
  vtkGetMacro(VsiWeighting, int);
  void SetVsiWeightingToClipped() { this->SetVsiWeighting(CLIPPED); }
  void SetVsiWeightingToGlobal() { this->SetVsiWeighting(GLOBAL); }
  void SetVsiWeightingToMedian() { this->SetVsiWeighting(MEDIAN); }
  ///@}

  ///@{
  /**
   * Which VSI direction pairs count (partaware::VsiWeightParameters::crossSectionPower): pair k
   * of two neighbouring faces counts with the weight (1 - (d_k . u)^2)^p, u the step between
   * their centroids, so the pairs across the step (the part's local cross-section) decide the
   * VSI difference. 0 = every pair alike. Default 128 (vtkPartAwareShapeDistribution: 0).
   */
  vtkSetClampMacro(VsiCrossSectionPower, double, 0.0, 10000.0);
  vtkGetMacro(VsiCrossSectionPower, double);
  ///@}

protected:
  vtkPartAwareMetricFilter();
  ~vtkPartAwareMetricFilter() override;

  /// Brings the metric graph up to date for `input` and the filter's metric (for a subclass's
  /// metric after CUSTOM, which is no blend, the geodesic graph); nullptr after a vtkErrorMacro.
  partaware::vtk::GraphCache* UpdateMetricGraph(vtkPolyData* input);
  /// The same with the weights of `metric` instead of the filter's (e.g. the geodesic graph
  /// whose face geometry a Euclidean descriptor needs).
  partaware::vtk::GraphCache* UpdateMetricGraph(vtkPolyData* input, int metric);
  /// The graph cache as the last update left it, without updating it (nullptr before the
  /// first): what a test counts the builds of.
  const partaware::vtk::GraphCache* GetGraphCache() const { return this->Cache.get(); }

  int Metric = SEGMENTATION;
  double CustomWeights[4]; // the core's segmentation weights until SetWeights()
  double EffectiveWeights[4];
  int VsiWeighting = CLIPPED;
  double VsiCrossSectionPower; // the core's default (VsiWeightParameters)

  /// The name of input array `idx` (a cell array: 0 the VSIs, 1 the shape diameters), "" with
  /// `error` set when it is not one.
  std::string CellArrayName(int idx, vtkPolyData* input, std::string& error);

private:

  std::unique_ptr<partaware::vtk::GraphCache> Cache;
};

#endif
