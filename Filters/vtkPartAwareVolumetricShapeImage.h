/**
 * @class   vtkPartAwareVolumetricShapeImage
 * @brief   volumetric shape images (VSIs) seen from each face's reference point (paper §4.3)
 *
 * From every face's reference point r_i (the input cell array ReferencePointArrayName, made by
 * vtkPartAwareReferencePoints) NumberOfDirections rays are cast in fixed global directions that
 * come in antipodal pairs (a deterministic, near-uniform spiral set, partaware::SphereDirections).
 * The VSI of face i is stored in the form the VSI distance uses: per pair k the reach
 * l_i^(k) = t(+d_k) + t(-d_k), the length of the chord through r_i along d_k. A reach is NaN when
 * either ray misses (open meshes: those rays are ignored, paper §4.3).
 *
 * Dense meshes: with SubsetCellSize > 0, only one reference point per grid cell of that size
 * (fraction of the bounding-box diagonal) is ray-cast and the others are interpolated from the
 * InterpolationNeighbours nearest ray-cast ones (the paper's speed-up).
 *
 * Output port 0: the input (shallow copy) plus cell arrays
 * - VolumetricShapeImageArrayName (default "VolumetricShapeImage", double, m/2 components);
 * - "VolumetricShapeImageRayCast" (unsigned char: 1 ray-cast, 0 interpolated);
 * - "ReferencePointOutside" (unsigned char: 1 when the reference point was found outside).
 * Output port 1: the rays of face ProbeFace (if >= 0) as line segments from its reference point
 * to each hit, for pictures like the paper's Fig. 5.
 *
 * @sa vtkPartAwareReferencePoints vtkPartAwareDistance
 */
#ifndef vtkPartAwareVolumetricShapeImage_h
#define vtkPartAwareVolumetricShapeImage_h

#include "PartAwareFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class PARTAWAREFILTERS_EXPORT vtkPartAwareVolumetricShapeImage : public vtkPolyDataAlgorithm
{
public:
  static vtkPartAwareVolumetricShapeImage* New();
  vtkTypeMacro(vtkPartAwareVolumetricShapeImage, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * m, the number of ray directions (even). Range [2, 2000]; default 100 (paper §4.3).
   */
  vtkSetClampMacro(NumberOfDirections, int, 2, 2000);
  vtkGetMacro(NumberOfDirections, int);
  ///@}

  ///@{
  /**
   * Subset mode grid cell size, fraction of the bounding-box diagonal; 0 = ray-cast every face
   * (default). Range [0, 1].
   */
  vtkSetClampMacro(SubsetCellSize, double, 0.0, 1.0);
  vtkGetMacro(SubsetCellSize, double);
  ///@}

  ///@{
  /**
   * Ray-cast points interpolated from in subset mode. Range [1, 64]; default 4.
   */
  vtkSetClampMacro(InterpolationNeighbours, int, 1, 64);
  vtkGetMacro(InterpolationNeighbours, int);
  ///@}

  ///@{
  /**
   * OpenMP threads; 0 = the OpenMP default. Range [0, 1024]; default 0.
   */
  vtkSetClampMacro(NumberOfThreads, int, 0, 1024);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /**
   * Ray-casting backend: 0 = Embree (default), 1 = vtkStaticCellLocator.
   */
  vtkSetClampMacro(RayCastingBackend, int, 0, 1);
  vtkGetMacro(RayCastingBackend, int);
  void SetRayCastingBackendToEmbree() { this->SetRayCastingBackend(0); }
  void SetRayCastingBackendToVTKLocator() { this->SetRayCastingBackend(1); }
  ///@}

  ///@{
  /**
   * Face whose VSI rays go to output port 1; -1 (default) for none.
   */
  vtkSetMacro(ProbeFace, vtkIdType);
  vtkGetMacro(ProbeFace, vtkIdType);
  ///@}

  ///@{
  /**
   * Input reference point array (default "ReferencePoint") and output VSI array (default
   * "VolumetricShapeImage").
   */
  vtkSetStringMacro(ReferencePointArrayName);
  vtkGetStringMacro(ReferencePointArrayName);
  vtkSetStringMacro(VolumetricShapeImageArrayName);
  vtkGetStringMacro(VolumetricShapeImageArrayName);
  ///@}

  /** Reference points found outside the shape, after the last update. */
  vtkGetMacro(NumberOfOutsidePoints, vtkIdType);
  /** Missing (NaN) reaches, after the last update. */
  vtkGetMacro(NumberOfMissingReaches, vtkIdType);

protected:
  vtkPartAwareVolumetricShapeImage();
  ~vtkPartAwareVolumetricShapeImage() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int NumberOfDirections = 100;
  double SubsetCellSize = 0.0;
  int InterpolationNeighbours = 4;
  int NumberOfThreads = 0;
  int RayCastingBackend = 0;
  vtkIdType ProbeFace = -1;
  char* ReferencePointArrayName = nullptr;
  char* VolumetricShapeImageArrayName = nullptr;
  vtkIdType NumberOfOutsidePoints = 0;
  vtkIdType NumberOfMissingReaches = 0;

private:
  vtkPartAwareVolumetricShapeImage(const vtkPartAwareVolumetricShapeImage&) = delete;
  void operator=(const vtkPartAwareVolumetricShapeImage&) = delete;
};

#endif
