/**
 * @class   vtkPartAwareDistance
 * @brief   part-aware (and geodesic, angular, VSI, SDF) distance from source faces
 *
 * Computes, for every face of a closed triangle mesh, the shortest-path distance on the dual
 * graph (faces as nodes, edges across shared mesh edges) from the nearest of the source faces,
 * under the metric of vtkPartAwareMetricFilter: by default the part-aware metric of Liu, Zhang,
 * Shamir, Cohen-Or, "A Part-Aware Surface Metric for Shape Analysis" (EG 2009), eq. 3, with the
 * paper's segmentation weights (SEGMENTATION), which needs the VSI cell array of
 * vtkPartAwareVolumetricShapeImage upstream; SetMetricToGeodesic() and the other surface-only
 * metrics need nothing upstream.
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

  vtkIdType NumberOfUnreachableFaces = 0; // of the last update
  char* DistanceArrayName = nullptr;
  vtkIdList* SourceFaces;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
};

#endif
