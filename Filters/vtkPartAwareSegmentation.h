/**
 * @class   vtkPartAwareSegmentation
 * @brief   cut a mesh into parts with the part-aware metric (paper §5.1)
 *
 * Two algorithms over the distances of the metric of vtkPartAwareMetricFilter (default: the
 * paper's segmentation weights 0.01, 0.195, 0.795):
 * - Spectral (default; Liu & Zhang 2004 as used in §5.1): landmark distances (farthest-point
 *   landmarks in the metric, NumberOfLandmarks Dijkstra runs in parallel) -> Gaussian affinity
 *   with sigma = SigmaScale x mean distance -> symmetric normalisation -> leading eigenvectors by
 *   the Nyström method (Fowlkes et al. 2004; exact when the mesh has no more faces than
 *   landmarks) -> row-normalised embedding -> k-means (k-means++ seeding, fixed seed, restarts)
 *   -> optional minimum-cut refinement of the boundaries (RefineBoundaries).
 *   See partaware::SpectralSegmentationParameters.
 * - Fuzzy (Katz & Tal 2003): k representatives by max-min in the metric, fuzzy memberships,
 *   a fuzzy region between parts (FuzzyEpsilon), exact boundaries inside it by a minimum cut
 *   (Boost.Graph) with capacities from the angular term. See
 *   partaware::FuzzySegmentationParameters.
 * NumberOfParts = 0 picks the number automatically (eigengap, or Katz & Tal's representative
 * distance drop), within [2, MaxParts]. Every part is edge-connected: stray islands and parts
 * smaller than MinPartAreaFraction of the area are merged into a neighbour.
 *
 * Input: a triangle mesh carrying the arrays the metric needs (for Gamma > 0 the output of
 * vtkPartAwareVolumetricShapeImage). Changing only the segmentation parameters does not re-run
 * the ray casting upstream.
 *
 * Output: the input (shallow copy) plus cell arrays
 * - SegmentArrayName (default "PartId", int, 0..k-1, active scalars);
 * - Fuzzy method only: "PartMembership" (k doubles) and "FuzzyRegion" (unsigned char 0/1).
 *
 * @sa vtkPartAwareDistance vtkPartAwareVolumetricShapeImage
 */
#ifndef vtkPartAwareSegmentation_h
#define vtkPartAwareSegmentation_h

#include "PartAwareFiltersModule.h" // For export macro
#include "vtkPartAwareMetricFilter.h"

class PARTAWAREFILTERS_EXPORT vtkPartAwareSegmentation : public vtkPartAwareMetricFilter
{
public:
  static vtkPartAwareSegmentation* New();
  vtkTypeMacro(vtkPartAwareSegmentation, vtkPartAwareMetricFilter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Methods
  {
    SPECTRAL = 0,
    FUZZY = 1
  };

  ///@{
  /**
   * The algorithm: SPECTRAL (default) or FUZZY.
   */
  vtkSetClampMacro(Method, int, SPECTRAL, FUZZY);
  vtkGetMacro(Method, int);
  void SetMethodToSpectral() { this->SetMethod(SPECTRAL); }
  void SetMethodToFuzzy() { this->SetMethod(FUZZY); }
  ///@}

  ///@{
  /**
   * Number of parts k; 0 (default) = automatic within [2, MaxParts]. Range [0, 256]. A k larger
   * than the number of faces is an error.
   */
  vtkSetClampMacro(NumberOfParts, int, 0, 256);
  vtkGetMacro(NumberOfParts, int);
  ///@}

  ///@{
  /**
   * Upper bound of the automatic number of parts. Range [2, 256]; default 10.
   */
  vtkSetClampMacro(MaxParts, int, 2, 256);
  vtkGetMacro(MaxParts, int);
  ///@}

  ///@{
  /**
   * Landmark faces (Nyström samples / fuzzy representative candidates). Range [1, 100000];
   * default 200 (see partaware::SpectralSegmentationParameters::numberOfLandmarks for what
   * 150-300 measured on the benchmark). Memory is O(landmarks x faces).
   */
  vtkSetClampMacro(NumberOfLandmarks, int, 1, 100000);
  vtkGetMacro(NumberOfLandmarks, int);
  ///@}

  ///@{
  /**
   * Spectral: the affinity's sigma as a multiple of the mean landmark distance. Range
   * [0.001, 100]; default 0.3 (Liu & Zhang use the mean distance, 1; on the benchmark 0.3 gave
   * Rand Index error 0.156 against 0.197 for 1, per-edge VSI weighting; see
   * Testing/Benchmark/RESULTS-segmentation.md).
   */
  vtkSetClampMacro(SigmaScale, double, 0.001, 100.0);
  vtkGetMacro(SigmaScale, double);
  ///@}

  ///@{
  /**
   * Spectral: refine the boundaries by a minimum cut inside the ambiguous band. Default on.
   */
  vtkSetMacro(RefineBoundaries, bool);
  vtkGetMacro(RefineBoundaries, bool);
  vtkBooleanMacro(RefineBoundaries, bool);
  ///@}

  ///@{
  /**
   * Fuzzy: a face is crisp when p1 / (p1 + p2) > 0.5 + FuzzyEpsilon. Range [0, 0.5]; default
   * 0.05.
   */
  vtkSetClampMacro(FuzzyEpsilon, double, 0.0, 0.5);
  vtkGetMacro(FuzzyEpsilon, double);
  ///@}

  ///@{
  /**
   * Parts smaller than this fraction of the surface area are merged into a neighbour. Range
   * [0, 0.5]; default 0.005.
   */
  vtkSetClampMacro(MinPartAreaFraction, double, 0.0, 0.5);
  vtkGetMacro(MinPartAreaFraction, double);
  ///@}

  ///@{
  /**
   * OpenMP threads; 0 = the OpenMP default. Range [0, 1024]; default 0. Results do not depend
   * on it.
   */
  vtkSetClampMacro(NumberOfThreads, int, 0, 1024);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /**
   * Name of the output part-id array. Default "PartId".
   */
  vtkSetStringMacro(SegmentArrayName);
  vtkGetStringMacro(SegmentArrayName);
  ///@}

  /** Number of parts of the last result. */
  vtkGetMacro(NumberOfPartsFound, int);
  /** Fuzzy method: faces in the fuzzy region, and their share of the area, of the last result. */
  vtkGetMacro(NumberOfFuzzyFaces, vtkIdType);
  vtkGetMacro(FuzzyAreaFraction, double);

protected:
  vtkPartAwareSegmentation();
  ~vtkPartAwareSegmentation() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Method = SPECTRAL;
  int NumberOfParts = 0;
  int MaxParts = 10;
  int NumberOfLandmarks = 200;
  double SigmaScale = 0.3;
  bool RefineBoundaries = true;
  double FuzzyEpsilon = 0.05;
  double MinPartAreaFraction = 0.005;
  int NumberOfThreads = 0;
  char* SegmentArrayName = nullptr;
  int NumberOfPartsFound = 0;
  vtkIdType NumberOfFuzzyFaces = 0;
  double FuzzyAreaFraction = 0.0;

private:
  vtkPartAwareSegmentation(const vtkPartAwareSegmentation&) = delete;
  void operator=(const vtkPartAwareSegmentation&) = delete;
};

#endif
