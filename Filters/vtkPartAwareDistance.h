/**
 * @class   vtkPartAwareDistance
 * @brief   part-aware (and geodesic, angular, VSI, SDF) distance from source faces
 *
 * Computes, for every face of a closed triangle mesh, the shortest-path distance on the dual
 * graph (faces as nodes, edges across shared mesh edges) from the nearest of the source faces,
 * under the blended metric of Liu, Zhang, Shamir, Cohen-Or, "A Part-Aware Surface Metric for
 * Shape Analysis" (EG 2009), eq. 3:
 *
 *   w(e) = Alpha * geodesic(e) + Beta * angular(e) + Gamma * vsi(e) + Delta * sdf(e)
 *
 * where each term is first linearly normalised to [0, 1] by dividing by its maximum over the
 * mesh (see partaware::NormalizeWeights):
 * - geodesic(e) = |c_i - m_e| + |c_j - m_e| (face centroids, shared-edge midpoint; §3);
 * - angular(e)  = acos(n_i . n_j) / pi on concave edges, 0 on convex ones (§3);
 * - vsi(e)      = the VSI difference of the two faces (§4.3), computed from the input's cell
 *                 array VolumetricShapeImageArrayName (made by vtkPartAwareVolumetricShapeImage);
 * - sdf(e)      = |sdf_i - sdf_j| (the SDF distance of Fig. 7), from the cell array
 *                 ShapeDiameterArrayName (made by vtkPartAwareReferencePoints).
 * The weights must lie in [0, 1] and sum to 1; the default is the paper's segmentation setting
 * (0.01, 0.195, 0.795, 0). A non-zero Gamma (Delta) without the VSI (SDF) array is an error.
 *
 * Input: a vtkPolyData triangle mesh with outward normals (consistently oriented), ideally
 * closed and manifold. Non-triangle cells are triangulated with a warning (cell ids then refer
 * to the triangulation). Faces in other connected components than every source get an infinite
 * distance; NumberOfUnreachableFaces counts them and a warning says so.
 *
 * Output: the input (shallow copy) plus
 * - cell array DistanceArrayName (default "PartAwareDistance", double, active scalars);
 * - point array of the same name: the area-weighted mean of the finite distances of the faces
 *   around each point (for contouring, e.g. vtkContourFilter / vtkBandedPolyDataContourFilter).
 *
 * Caching: the dual graph and the per-term edge weights are rebuilt only when the input
 * changes; changing the weights rebuilds the blended graph; changing the sources only re-runs
 * Dijkstra (Boost.Graph).
 *
 * @sa vtkPartAwareReferencePoints vtkPartAwareVolumetricShapeImage vtkPartAwareSegmentation
 */
#ifndef vtkPartAwareDistance_h
#define vtkPartAwareDistance_h

#include "PartAwareFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <memory> // For std::unique_ptr

class vtkIdList;

class PARTAWAREFILTERS_EXPORT vtkPartAwareDistance : public vtkPolyDataAlgorithm
{
public:
  static vtkPartAwareDistance* New();
  vtkTypeMacro(vtkPartAwareDistance, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Weight of the geodesic graph (alpha). Range [0, 1]; default 0.01.
   */
  vtkSetClampMacro(Alpha, double, 0.0, 1.0);
  vtkGetMacro(Alpha, double);
  ///@}

  ///@{
  /**
   * Weight of the angular graph (beta). Range [0, 1]; default 0.195.
   */
  vtkSetClampMacro(Beta, double, 0.0, 1.0);
  vtkGetMacro(Beta, double);
  ///@}

  ///@{
  /**
   * Weight of the VSI graph (gamma). Range [0, 1]; default 0.795.
   */
  vtkSetClampMacro(Gamma, double, 0.0, 1.0);
  vtkGetMacro(Gamma, double);
  ///@}

  ///@{
  /**
   * Weight of the SDF graph (delta, Fig. 7's SDF distance). Range [0, 1]; default 0.
   */
  vtkSetClampMacro(Delta, double, 0.0, 1.0);
  vtkGetMacro(Delta, double);
  ///@}

  /**
   * Set (Alpha, Beta, Gamma, Delta) at once.
   */
  void SetWeights(double alpha, double beta, double gamma, double delta = 0.0);

  ///@{
  /**
   * The paper's settings and the surface-only baselines (see partaware::MetricWeights::Preset):
   * segmentation (0.01, 0.195, 0.795), registration (0.1, 0, 0.9), sampling (0.01, 0, 0.99),
   * retrieval (0.02, 0, 0.98), geodesic (1, 0, 0), geodesic-angular (0.2, 0.8, 0), SDF (delta 1).
   */
  void SetWeightsToSegmentation();
  void SetWeightsToRegistration();
  void SetWeightsToSampling();
  void SetWeightsToRetrieval();
  void SetWeightsToGeodesic();
  void SetWeightsToGeodesicAngular();
  void SetWeightsToShapeDiameter();
  /** By name ("segmentation", "registration", ...); returns false for an unknown name. */
  bool SetWeightsToPreset(const char* name);
  ///@}

  ///@{
  /**
   * Source faces (cell ids). Default: face 0. Distances are to the nearest source.
   */
  void SetSourceFace(vtkIdType face);
  void AddSourceFace(vtkIdType face);
  void RemoveAllSourceFaces();
  vtkIdType GetNumberOfSourceFaces();
  vtkIdType GetSourceFace(vtkIdType i);
  ///@}

  ///@{
  /**
   * Name of the output distance array (cell and point). Default "PartAwareDistance".
   */
  vtkSetStringMacro(DistanceArrayName);
  vtkGetStringMacro(DistanceArrayName);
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

  /**
   * Faces with an infinite distance (in no source's connected component) after the last update.
   */
  vtkGetMacro(NumberOfUnreachableFaces, vtkIdType);

protected:
  vtkPartAwareDistance();
  ~vtkPartAwareDistance() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Alpha = 0.01;
  double Beta = 0.195;
  double Gamma = 0.795;
  double Delta = 0.0;
  vtkIdList* SourceFaces;
  char* DistanceArrayName = nullptr;
  char* VolumetricShapeImageArrayName = nullptr;
  char* ShapeDiameterArrayName = nullptr;
  vtkIdType NumberOfUnreachableFaces = 0;

private:
  vtkPartAwareDistance(const vtkPartAwareDistance&) = delete;
  void operator=(const vtkPartAwareDistance&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Impl;
};

#endif
