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
 * The weights (Alpha, Beta, Gamma, Delta, the presets) and input array names are those of
 * vtkPartAwareMetricFilter.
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
#include "vtkPartAwareMetricFilter.h"

class vtkIdList;

class PARTAWAREFILTERS_EXPORT vtkPartAwareDistance : public vtkPartAwareMetricFilter
{
public:
  static vtkPartAwareDistance* New();
  vtkTypeMacro(vtkPartAwareDistance, vtkPartAwareMetricFilter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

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

  /**
   * Faces with an infinite distance (in no source's connected component) after the last update.
   */
  vtkGetMacro(NumberOfUnreachableFaces, vtkIdType);

protected:
  vtkPartAwareDistance();
  ~vtkPartAwareDistance() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkIdList* SourceFaces;
  char* DistanceArrayName = nullptr;
  vtkIdType NumberOfUnreachableFaces = 0;

private:
  vtkPartAwareDistance(const vtkPartAwareDistance&) = delete;
  void operator=(const vtkPartAwareDistance&) = delete;
};

#endif
