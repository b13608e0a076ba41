/**
 * @class   vtkPartAwareSegmentation
 * @brief   cut a mesh into parts with the part-aware metric (paper §5.1)
 *
 * Two algorithms over the distances of the metric of vtkPartAwareMetricFilter (default: the
 * paper's segmentation metric, SEGMENTATION):
 * - Spectral (default; Liu & Zhang 2004 as used in §5.1): landmark distances (farthest-point
 *   landmarks in the metric, NumberOfLandmarks Dijkstra runs in parallel) -> Gaussian affinity
 *   -> symmetric normalisation -> leading eigenvectors by the Nyström method (Fowlkes et al.
 *   2004; exact when the mesh has no more faces than landmarks) -> row-normalised embedding ->
 *   k-means over-segmentation (k-means++ seeding, fixed seed, restarts) with a minimum-cut
 *   refinement of its boundaries -> merges of the weakest boundaries, splits at the cheapest
 *   cuts and swaps between them, scored by the metric's boundary strength, to exactly k
 *   parts -> a snap of every cut to the concave crease next to it (a minimum cut in a band
 *   around it). Extra cuts go where the metric shows a part wall (a rim, a cap, a base, a neck,
 *   the join of a handle) rather than lengthwise through a smooth body. See
 *   partaware::SpectralSegmentation.
 * - Fuzzy (Katz & Tal 2003): k representatives by max-min in the metric, fuzzy memberships,
 *   a fuzzy region between parts (FuzzyEpsilon), exact boundaries inside it by a minimum cut
 *   (Boost.Graph) with capacities from the angular term. See
 *   partaware::FuzzySegmentationParameters.
 * NumberOfParts = 0 picks the number automatically within [2, MaxParts]. Spectral: the larger
 * of the count left when the over-segmentation is merged while its weakest boundary is weak and
 * the count up to which every wall between two parts is a thickness change or a concave crease;
 * the output is the segmentation into that many parts. The thickness comes from the input's
 * shape diameters (input array 1, default "ShapeDiameter" of vtkPartAwareReferencePoints; a
 * warning when absent). Fuzzy: Katz & Tal's representative distance drop. Every part is
 * edge-connected. Spectral gives exactly
 * NumberOfParts parts whenever the mesh has that many faces and at most that many connected
 * components, and warns with the reason otherwise; fuzzy merges stray islands and parts
 * smaller than 0.5 % of the area into a neighbour.
 *
 * Input: a triangle mesh carrying the arrays the metric needs (for gamma > 0 the output of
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
   * Number of parts k; 0 (default) = automatic within [2, MaxParts] (spectral: from the
   * boundary strengths; fuzzy: the drop of the representatives' distances). Range [0, 256]. A
   * k larger than the number of faces is an error.
   */
  vtkSetClampMacro(NumberOfParts, int, 0, 256);
  vtkGetMacro(NumberOfParts, int);
  ///@}

  ///@{
  /**
   * Upper bound of the automatic number of parts: raise it for shapes with many parts. Range
   * [2, 256]; default 10.
   */
  vtkSetClampMacro(MaxParts, int, 2, 256);
  vtkGetMacro(MaxParts, int);
  ///@}

  ///@{
  /**
   * Landmark faces (Nyström samples / fuzzy representative candidates): more follow small
   * parts better, fewer are faster. Memory is O(landmarks x faces): at most
   * partaware::kMaxLandmarks (1000) are used, fewer on meshes beyond 64K faces (512 MB of
   * distances), with a warning; a mesh with no more faces than landmarks is decomposed
   * exactly. Range [1, 100000]; default 200.
   */
  vtkSetClampMacro(NumberOfLandmarks, int, 1, 100000);
  vtkGetMacro(NumberOfLandmarks, int);
  ///@}

  ///@{
  /**
   * Fuzzy: width of the fuzzy region between parts; a face is crisp when p1 / (p1 + p2) >
   * 0.5 + FuzzyEpsilon. Wider lets the minimum cut move boundaries further. Range [0, 0.5];
   * default 0.05.
   */
  vtkSetClampMacro(FuzzyEpsilon, double, 0.0, 0.5);
  vtkGetMacro(FuzzyEpsilon, double);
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

  int NumberOfPartsFound = 0; // of the last update
  vtkIdType NumberOfFuzzyFaces = 0;
  double FuzzyAreaFraction = 0.0;
  int Method = SPECTRAL;
  char* SegmentArrayName = nullptr;
  // the core's defaults (SpectralSegmentationParameters, FuzzySegmentationParameters)
  int NumberOfParts;
  int MaxParts;
  int NumberOfLandmarks;
  double FuzzyEpsilon;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
};

#endif
