/**
 * @class   vtkPartAwareShapeDistribution
 * @brief   shape distribution (histogram of face-pair distances) for shape retrieval (§5.4)
 *
 * The descriptor of Osada et al., "Shape Distributions" (ACM TOG 2002), under the part-aware
 * metric as in paper §5.4: NumberOfSamples faces are drawn with probability proportional to their
 * area (std::mt19937_64 seeded with Seed; faces are put in a canonical order by centroid first, so
 * the samples do not depend on the face order), the distances of all pairs of samples are
 * divided by their mean (scale normalisation) and binned into NumberOfBins bins on
 * [0, Range] means; pairs beyond Range go to the last bin. Descriptor chooses the distance:
 * - PART_AWARE (default): the dual-graph metric of vtkPartAwareMetricFilter with this filter's
 *   Alpha/Beta/Gamma/Delta, which the constructor sets to the paper's retrieval preset
 *   (0.02, 0, 0.98, 0); Gamma > 0 needs the VSI cell array (run
 *   vtkPartAwareVolumetricShapeImage upstream);
 * - GEODESIC: the dual-graph geodesic metric (weights 1, 0, 0, 0 whatever Alpha..Delta say);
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
 * - "BinCenter" (double): the bin centre in units of the mean pair distance, (k + 1/2) R / B;
 * - "Frequency" (double): the fraction of the counted pairs in the bin (the column sums to 1).
 * The table's field data holds "MeanDistance" (the mean pair distance in the metric's units),
 * "NumberOfPairs", "NumberOfSkippedPairs" and "NumberOfPairsBeyondRange"; the same values are
 * available from the Get methods after an update.
 *
 * Compare two outputs with partaware::CompareHistograms (EMD, L1, chi-square) or the
 * `partaware retrieve` command.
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

  enum DescriptorType
  {
    PART_AWARE = 0,
    GEODESIC = 1,
    EUCLIDEAN_D2 = 2
  };

  ///@{
  /**
   * The distance whose distribution is computed: PART_AWARE (0, default), GEODESIC (1) or
   * EUCLIDEAN_D2 (2).
   */
  vtkSetClampMacro(Descriptor, int, PART_AWARE, EUCLIDEAN_D2);
  vtkGetMacro(Descriptor, int);
  void SetDescriptorToPartAware() { this->SetDescriptor(PART_AWARE); }
  void SetDescriptorToGeodesic() { this->SetDescriptor(GEODESIC); }
  void SetDescriptorToEuclideanD2() { this->SetDescriptor(EUCLIDEAN_D2); }
  ///@}

  ///@{
  /**
   * S, the number of sampled faces (S(S-1)/2 pairs; one Dijkstra each for the graph metrics).
   * Range [2, 10000] (the pairs are kept in memory: 4 S^2 bytes); default 512.
   */
  vtkSetClampMacro(NumberOfSamples, int, 2, 10000);
  vtkGetMacro(NumberOfSamples, int);
  ///@}

  ///@{
  /**
   * B, the number of histogram bins. Range [1, 10000]; default 64.
   */
  vtkSetClampMacro(NumberOfBins, int, 1, 10000);
  vtkGetMacro(NumberOfBins, int);
  ///@}

  ///@{
  /**
   * R, the end of the histogram in units of the mean pair distance. Range [0.01, 1000];
   * default 4.
   */
  vtkSetClampMacro(Range, double, 0.01, 1000.0);
  vtkGetMacro(Range, double);
  ///@}

  ///@{
  /**
   * Seed of the sampling (std::mt19937_64). Range [0, VTK_INT_MAX]; default 1.
   */
  vtkSetClampMacro(Seed, int, 0, VTK_INT_MAX);
  vtkGetMacro(Seed, int);
  ///@}

  ///@{
  /**
   * OpenMP threads (0 = OpenMP default). Range [0, 1024]; default 0. The result does not depend
   * on it.
   */
  vtkSetClampMacro(NumberOfThreads, int, 0, 1024);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  /** The output table. */
  vtkTable* GetOutputTable();

  ///@{
  /**
   * After an update: the mean pair distance (metric units), the pairs counted, skipped (in
   * different components) and beyond Range (counted in the last bin).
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
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Descriptor = PART_AWARE;
  int NumberOfSamples = 512;
  int NumberOfBins = 64;
  double Range = 4.0;
  int Seed = 1;
  int NumberOfThreads = 0;
  double MeanDistance = 0.0;
  vtkIdType NumberOfPairs = 0;
  vtkIdType NumberOfSkippedPairs = 0;
  vtkIdType NumberOfPairsBeyondRange = 0;

private:
  vtkPartAwareShapeDistribution(const vtkPartAwareShapeDistribution&) = delete;
  void operator=(const vtkPartAwareShapeDistribution&) = delete;
};

#endif
