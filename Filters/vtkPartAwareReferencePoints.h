/**
 * @class   vtkPartAwareReferencePoints
 * @brief   shape diameter (SDF) and inner reference points of every face (paper §4.2)
 *
 * From each face centroid c_i a cone of NumberOfRays rays (one along -n_i, the others on rings,
 * full opening angle ConeOpeningAngle) is cast into the shape; the shape diameter is
 * d_i = min_k |l_k| / cos(theta_k) (Shapira et al.'s SDF as used by Liu et al.), and the reference
 * point r_i = c_i - d_i/2 n_i, the centre of the inscribed sphere touching c_i, lies near the
 * medial sheet. The points are then Laplacian-smoothed (SmoothingIterations passes of weight
 * SmoothingWeight) over a graph joining adjacent faces and, optionally, the EuclideanNeighbours
 * nearest reference points. Rays that miss are ignored, so open meshes work; faces whose rays all miss
 * are flagged and get the median diameter of their neighbours. See partaware::ReferencePointParameters
 * for every detail and choice.
 *
 * Input: a triangle mesh with outward, consistently oriented normals (closed or nearly closed).
 * Non-triangles are triangulated with a warning.
 *
 * Output port 0: the mesh (shallow copy) plus cell arrays
 * - ShapeDiameterArrayName (default "ShapeDiameter", double): d_i;
 * - ReferencePointArrayName (default "ReferencePoint", 3 doubles): smoothed r_i;
 * - "RawReferencePoint" (3 doubles): r_i before smoothing;
 * - "AllRaysMissed" (unsigned char 0/1) and "MissedRays" (int) per face.
 * Output port 1: the reference points as a vtkPolyData of vertices (point i = face i), with point
 * arrays "FaceId" and the shape diameter.
 *
 * The ray caster (Embree by default, vtkStaticCellLocator as the fallback) is built once per
 * input and the loops over faces run with OpenMP; results do not depend on NumberOfThreads.
 * Progress is reported and AbortExecute is honoured.
 *
 * @sa vtkPartAwareVolumetricShapeImage vtkPartAwareDistance
 */
#ifndef vtkPartAwareReferencePoints_h
#define vtkPartAwareReferencePoints_h

#include "PartAwareFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <memory> // For std::unique_ptr

class PARTAWAREFILTERS_EXPORT vtkPartAwareReferencePoints : public vtkPolyDataAlgorithm
{
public:
  static vtkPartAwareReferencePoints* New();
  vtkTypeMacro(vtkPartAwareReferencePoints, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Full apex angle of the cone of rays, degrees. Range [1, 179]; default 80 (paper §4.2).
   */
  vtkSetClampMacro(ConeOpeningAngle, double, 1.0, 179.0);
  vtkGetMacro(ConeOpeningAngle, double);
  ///@}

  ///@{
  /**
   * Rays per face (one along -n plus rings). Range [1, 1000]; default 31.
   */
  vtkSetClampMacro(NumberOfRays, int, 1, 1000);
  vtkGetMacro(NumberOfRays, int);
  ///@}

  ///@{
  /**
   * Laplacian smoothing passes. Range [0, 1000]; default 20 (the paper gives no number; 20
   * separated human part boundaries best on the benchmark, see
   * partaware::ReferencePointParameters).
   */
  vtkSetClampMacro(SmoothingIterations, int, 0, 1000);
  vtkGetMacro(SmoothingIterations, int);
  ///@}

  ///@{
  /**
   * Laplacian step lambda. Range [0, 1]; default 0.5.
   */
  vtkSetClampMacro(SmoothingWeight, double, 0.0, 1.0);
  vtkGetMacro(SmoothingWeight, double);
  ///@}

  ///@{
  /**
   * Nearest reference points joined to each face's smoothing neighbourhood (the paper's "close
   * Euclidean neighbours"). Range [0, 64]; default 0: measured on the benchmark, joining them
   * mixes the reference points of different parts where the parts meet (see
   * partaware::ReferencePointParameters).
   */
  vtkSetClampMacro(EuclideanNeighbours, int, 0, 64);
  vtkGetMacro(EuclideanNeighbours, int);
  ///@}

  ///@{
  /**
   * With EuclideanNeighbours > 0: only neighbours closer than EuclideanRadius x d_i are joined;
   * 0 = no limit. Range [0, 100]; default 0.
   */
  vtkSetClampMacro(EuclideanRadius, double, 0.0, 100.0);
  vtkGetMacro(EuclideanRadius, double);
  ///@}

  ///@{
  /**
   * Move a smoothed point back inside when its segment to the centroid crosses the surface.
   * Default on.
   */
  vtkSetMacro(KeepVisible, bool);
  vtkGetMacro(KeepVisible, bool);
  vtkBooleanMacro(KeepVisible, bool);
  ///@}

  ///@{
  /**
   * OpenMP threads; 0 = the OpenMP default. Range [0, 1024]; default 0. Results do not depend on
   * it.
   */
  vtkSetClampMacro(NumberOfThreads, int, 0, 1024);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /**
   * Ray-casting backend: 0 = Embree (default; falls back to 1 with a warning when PartAware was
   * built without it), 1 = vtkStaticCellLocator.
   */
  vtkSetClampMacro(RayCastingBackend, int, 0, 1);
  vtkGetMacro(RayCastingBackend, int);
  void SetRayCastingBackendToEmbree() { this->SetRayCastingBackend(0); }
  void SetRayCastingBackendToVTKLocator() { this->SetRayCastingBackend(1); }
  ///@}

  ///@{
  /**
   * Output array names. Defaults "ShapeDiameter" and "ReferencePoint".
   */
  vtkSetStringMacro(ShapeDiameterArrayName);
  vtkGetStringMacro(ShapeDiameterArrayName);
  vtkSetStringMacro(ReferencePointArrayName);
  vtkGetStringMacro(ReferencePointArrayName);
  ///@}

  /**
   * Faces whose rays all missed, after the last update.
   */
  vtkGetMacro(NumberOfFacesWithoutHit, vtkIdType);

protected:
  vtkPartAwareReferencePoints();
  ~vtkPartAwareReferencePoints() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double ConeOpeningAngle = 80.0;
  int NumberOfRays = 31;
  int SmoothingIterations = 20;
  double SmoothingWeight = 0.5;
  int EuclideanNeighbours = 0;
  double EuclideanRadius = 0.0;
  bool KeepVisible = true;
  int NumberOfThreads = 0;
  int RayCastingBackend = 0;
  char* ShapeDiameterArrayName = nullptr;
  char* ReferencePointArrayName = nullptr;
  vtkIdType NumberOfFacesWithoutHit = 0;

private:
  vtkPartAwareReferencePoints(const vtkPartAwareReferencePoints&) = delete;
  void operator=(const vtkPartAwareReferencePoints&) = delete;
};

#endif
