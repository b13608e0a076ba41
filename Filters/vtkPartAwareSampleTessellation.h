/**
 * @class   vtkPartAwareSampleTessellation
 * @brief   triangle mesh over the samples of vtkPartAwareSampling: the dual of their regions
 *
 * The paper's motivation for part-aware sampling (§5.3): a mesh over the samples gets more
 * triangles near part boundaries. This filter builds it as the dual of the samples' metric
 * Voronoi regions (partaware::TessellateSamples): one output point per sample, at the centroid
 * of its face, and one triangle wherever three regions meet at a mesh vertex, oriented like the
 * surface (counter-clockwise seen from outside); a vertex where four or more regions meet in a
 * cycle gives a polygon, triangulated by ear clipping after all triple points so that it closes
 * gaps rather than opening them; a triangle that another vertex already produced is dropped.
 *
 * Limits: the result can have holes (a vertex around which a region appears twice, a boundary
 * or non-manifold vertex: counted in GetNumberOfSkippedVertices()) and non-manifold edges where
 * the discrete regions are not discs; with dense, well-spread samples on a closed mesh it is
 * usually closed.
 *
 * Input: the output port 0 of vtkPartAwareSampling, i.e. a triangle mesh with the cell arrays
 * "PartAwareSample" (non-zero on the samples) and "PartAwareSampleRegion" (the index of each
 * face's sample, in sampling order). Missing arrays, labels out of range, or a region without
 * exactly one sample face are errors.
 *
 * Output: points = the samples in sampling order, with the point array "FaceId" (int, the
 * sample's face in the input); polys = the triangles.
 *
 * @sa vtkPartAwareSampling
 */
#ifndef vtkPartAwareSampleTessellation_h
#define vtkPartAwareSampleTessellation_h

#include "PartAwareFiltersModule.h" // For export macro
#include "vtkPartAwareAlgorithm.h"

class PARTAWAREFILTERS_EXPORT vtkPartAwareSampleTessellation : public vtkPartAwareAlgorithm
{
public:
  static vtkPartAwareSampleTessellation* New();
  vtkTypeMacro(vtkPartAwareSampleTessellation, vtkPartAwareAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Counts of the last update: mesh vertices where three regions meet, where four or more meet
   * (polygons, ear-clipped), that were skipped (holes), and triangles dropped as duplicates.
   */
  vtkGetMacro(NumberOfTripleVertices, int);
  vtkGetMacro(NumberOfPolygonVertices, int);
  vtkGetMacro(NumberOfSkippedVertices, int);
  vtkGetMacro(NumberOfDuplicateTriangles, int);
  ///@}

protected:
  vtkPartAwareSampleTessellation() = default;
  ~vtkPartAwareSampleTessellation() override = default;

  // counts of the last update
  int NumberOfTripleVertices = 0;
  int NumberOfPolygonVertices = 0;
  int NumberOfSkippedVertices = 0;
  int NumberOfDuplicateTriangles = 0;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
};

#endif
