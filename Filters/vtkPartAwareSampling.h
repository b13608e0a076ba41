/**
 * @class   vtkPartAwareSampling
 * @brief   max-min (farthest-point) sampling of the faces under the part-aware metric (§5.3)
 *
 * Chooses NumberOfSamples faces (or SamplingRate times the number of faces; the paper samples
 * 10 %) by max-min sampling on the dual graph under the blended metric of
 * vtkPartAwareMetricFilter: every new sample is the face farthest, in the metric, from all the
 * samples so far. Under the part-aware metric the distance jumps across part boundaries, even
 * flat ones, so the samples gather there (Liu, Zhang, Shamir, Cohen-Or, EG 2009, §5.3 and
 * Fig. 11); under the geodesic metric they spread evenly by area.
 *
 * The constructor sets the paper's sampling metric (SAMPLING: alpha 0.01, gamma 0.99): the input
 * then needs the VSI cell array (vtkPartAwareVolumetricShapeImage upstream). Any other metric
 * works (SetMetricToGeodesic() needs no VSI, for comparison).
 *
 * Algorithm (partaware::FarthestPointSampling): the distance of each face to its nearest sample
 * is kept and, after each new sample, lowered by a Dijkstra from it that only relaxes faces
 * whose distance improves (incremental multi-source Dijkstra; never a full recomputation).
 * Deterministic: the first sample is FirstSample, or by default the face farthest from face 0;
 * ties go to the lowest face id. Each connected component gets a seed first (in order of its
 * lowest face id); fewer samples than components is an error.
 *
 * Output port 0: the (triangulated) input plus cell arrays
 * - "PartAwareSample" (unsigned char): 1 on the samples, 0 elsewhere;
 * - "PartAwareSampleRegion" (int, active scalars): index, in sampling order, of the face's
 *   nearest sample (its metric Voronoi region; ties go to the earlier sample);
 * - "PartAwareSampleDistance" (double): the metric distance to that sample.
 * Output port 1: the samples as points (vtkPolyData with one vertex cell each) at their face
 * centroids, in sampling order, with point arrays "FaceId" (int), "SampleOrder" (int) and
 * "SelectionDistance" (double: the distance to the earlier samples when chosen, i.e. the
 * covering radius at that step; infinite for a component's seed).
 *
 * Progress: ProgressEvent per 1 % of the samples; AbortExecute stops the sampling.
 *
 * @sa vtkPartAwareMetricFilter vtkPartAwareSampleTessellation vtkPartAwareDistance
 */
#ifndef vtkPartAwareSampling_h
#define vtkPartAwareSampling_h

#include "PartAwareFiltersModule.h" // For export macro
#include "vtkPartAwareMetricFilter.h"

class PARTAWAREFILTERS_EXPORT vtkPartAwareSampling : public vtkPartAwareMetricFilter
{
public:
  static vtkPartAwareSampling* New();
  vtkTypeMacro(vtkPartAwareSampling, vtkPartAwareMetricFilter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Number of samples, for a fixed budget. Range [0, VTK_INT_MAX]; default 0 = use
   * SamplingRate. More samples than faces is an error at update time.
   */
  vtkSetClampMacro(NumberOfSamples, int, 0, VTK_INT_MAX);
  vtkGetMacro(NumberOfSamples, int);
  ///@}

  ///@{
  /**
   * Fraction of the faces to sample when NumberOfSamples is 0, for a density that follows the
   * mesh: round(rate * #faces), at least 1. Range [0, 1] (0 is an error at update time when
   * NumberOfSamples is 0); default 0.1, the paper's 10 %.
   */
  vtkSetClampMacro(SamplingRate, double, 0.0, 1.0);
  vtkGetMacro(SamplingRate, double);
  ///@}

  ///@{
  /**
   * The first sample (a cell id), to start from a chosen face. Default -1 = automatic: the face
   * farthest from face 0. A value outside [0, #faces) other than -1 is an error at update time.
   */
  vtkSetClampMacro(FirstSample, vtkIdType, -1, VTK_ID_MAX);
  vtkGetMacro(FirstSample, vtkIdType);
  ///@}

  /**
   * Samples taken and connected components of the mesh after the last update.
   */
  vtkGetMacro(NumberOfSamplesTaken, int);
  vtkGetMacro(NumberOfComponents, int);

protected:
  vtkPartAwareSampling();
  ~vtkPartAwareSampling() override = default;

  int NumberOfSamplesTaken = 0; // of the last update
  int NumberOfComponents = 0;
  // the core's defaults (FarthestPointSamplingParameters)
  int NumberOfSamples;
  double SamplingRate;
  vtkIdType FirstSample;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
};

#endif
