/**
 * @class   vtkPartAwareShapeDistribution
 * @brief   shape distribution (histogram of face-pair distances) for shape retrieval (§5.4)
 *
 * The descriptor of Osada et al., "Shape Distributions" (ACM TOG 2002), under the part-aware
 * metric as in paper §5.4: NumberOfSamples faces are drawn with probability proportional to their
 * area (std::mt19937_64 seeded with Seed; faces are put in a canonical order by centroid first, so
 * the samples do not depend on the face order), the distances of all pairs of samples are
 * divided by their mean (scale normalisation) and binned into NumberOfBins bins on
 * [0, 4] means; pairs beyond 4 means go to the last bin. Descriptor chooses the distance:
 * - METRIC (default): the dual-graph metric of vtkPartAwareMetricFilter, which the constructor
 *   sets to the paper's retrieval metric (RETRIEVAL: 0.02, 0, 0.98, 0) with the GLOBAL VSI
 *   outlier rule (better for retrieval, docs/results-retrieval.md); a metric with gamma > 0
 *   needs the VSI cell array (run vtkPartAwareVolumetricShapeImage upstream), and
 *   SetMetricToGeodesic() gives the geodesic descriptor;
 * - EUCLIDEAN_D2: Osada's D2, Euclidean distances between the samples' face centroids.
 * For the graph metrics one Dijkstra runs per sample (OpenMP, NumberOfThreads); pairs in
 * different connected components are skipped and counted (NumberOfSkippedPairs, with a
 * warning). The result does not depend on the thread count. The metric graph is cached on the
 * input's MTime, so changing NumberOfBins or Seed does not rebuild it. EUCLIDEAN_D2 goes through
 * the same (geodesic) graph cache for its mesh checks and face geometry, so the metric filters'
 * warnings (triangulated polygons, several connected components) appear there too.
 *
 * Output: a vtkTable (GetOutputTable(), or GetOutputDataObject(0)) with NumberOfBins rows and
 * the columns
 * - "BinCenter" (double): the bin centre in units of the mean pair distance, (k + 1/2) 4 / B;
 * - "Frequency" (double): the fraction of the counted pairs in the bin (the column sums to 1).
 * The table's field data holds "MeanDistance" (the mean pair distance in the metric's units),
 * "NumberOfPairs", "NumberOfSkippedPairs" and "NumberOfPairsBeyondRange"; the same values are
 * available from the Get methods after an update.
 *
 * Compare two outputs with partaware::HistogramDistance (L1) or the `partaware retrieve`
 * command.
 *
 * @sa vtkPartAwareMetricFilter vtkPartAwareDistance vtkPartAwareVolumetricShapeImage
 */
#ifndef vtkPartAwareShapeDistribution_h
#define vtkPartAwareShapeDistribution_h

#include "PartAwareFiltersModule.h" // For export macro
#include "vtkPartAwareMetricFilter.h"

class vtkTable;

class PARTAWAREFILTERS_EXPORT vtkPartAwareShapeDistribution : public vtkPartAwareMetricFilter
{
public:
  static vtkPartAwareShapeDistribution* New();
  vtkTypeMacro(vtkPartAwareShapeDistribution, vtkPartAwareMetricFilter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Descriptors
  {
    METRIC = 0,
    EUCLIDEAN_D2
  };

  ///@{
  /**
   * The distance whose distribution is computed: METRIC (default: the filter's metric) or
   * EUCLIDEAN_D2 (rigid, needs no ray casting).
   */
  vtkSetClampMacro(Descriptor, int, METRIC, EUCLIDEAN_D2);
  vtkGetMacro(Descriptor, int);
  void SetDescriptorToMetric() { this->SetDescriptor(METRIC); }
  void SetDescriptorToEuclideanD2() { this->SetDescriptor(EUCLIDEAN_D2); }
  ///@}

  ///@{
  /**
   * S, the number of sampled faces: more lower the noise of the histogram, at one Dijkstra each
   * for the graph metrics (S(S-1)/2 pairs, kept in memory: 4 S^2 bytes). Range [2, 10000];
   * default 512.
   */
  vtkSetClampMacro(NumberOfSamples, int, 2, 10000);
  vtkGetMacro(NumberOfSamples, int);
  ///@}

  ///@{
  /**
   * B, the number of histogram bins: more resolve finer differences but need more samples.
   * Range [1, 10000]; default 64.
   */
  vtkSetClampMacro(NumberOfBins, int, 1, 10000);
  vtkGetMacro(NumberOfBins, int);
  ///@}

  ///@{
  /**
   * Seed of the sampling (std::mt19937_64), for repeated draws. Range [0, VTK_INT_MAX];
   * default 1.
   */
  vtkSetClampMacro(Seed, int, 0, VTK_INT_MAX);
  vtkGetMacro(Seed, int);
  ///@}

  /** The output table. */
  vtkTable* GetOutputTable();

  ///@{
  /**
   * After an update: the mean pair distance (metric units), the pairs counted, skipped (in
   * different components) and beyond the histogram's end (counted in the last bin).
   */
  vtkGetMacro(MeanDistance, double);
  vtkGetMacro(NumberOfPairs, vtkIdType);
  vtkGetMacro(NumberOfSkippedPairs, vtkIdType);
  vtkGetMacro(NumberOfPairsBeyondRange, vtkIdType);
  ///@}

protected:
  vtkPartAwareShapeDistribution();
  ~vtkPartAwareShapeDistribution() override;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  double MeanDistance = 0.0; // of the last update
  vtkIdType NumberOfPairs = 0;
  vtkIdType NumberOfSkippedPairs = 0;
  vtkIdType NumberOfPairsBeyondRange = 0;
  int Descriptor = METRIC;
  int NumberOfSamples; // the core's defaults (ShapeDistributionParameters)
  int NumberOfBins;
  int Seed;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
};

#endif
