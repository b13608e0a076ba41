// Private glue (not wrapped): the VTK ray-casting backend, a partaware::RayCaster over
// vtkStaticCellLocator. Always available (no Embree needed), and much slower than Embree (see
// docs/results-speed.md).
#pragma once

#include "PartAwareFiltersModule.h" // PARTAWAREFILTERS_EXPORT
#include "RayCaster.h"
#include "RayCasterInternal.h" // UnitBoxFrame

#include <vtkSmartPointer.h>

#include <array>
#include <string>
#include <vector>

class vtkPolyData;
class vtkStaticCellLocator;

namespace partaware
{

/**
 * @class LocatorRayCaster
 * @brief partaware::RayCaster answered by vtkStaticCellLocator::IntersectWithLine.
 *
 * The locator is built once in the constructor (before any parallel loop, as VTK's SMPTools
 * guide asks for locators), on a copy of the mesh mapped into its unit box (centred and scaled
 * in double), so VTK's tolerances see the same numbers at any position and
 * scale; rays are mapped in and distances back. Intersect() is then thread-safe: every call
 * uses its own vtkGenericCell, and vtkStaticCellLocator::IntersectWithLine keeps its scratch
 * state local. (vtkCellLocator is *not* thread-safe this way, which is why the static locator
 * is used.) IntersectCoherent() is the RayCaster default: a loop of single rays.
 *
 * Face f of the caster is cell f of the polydata, i.e. face f of the TriangleMesh built from
 * the same polydata (PartAwareMeshAdapter), so results are interchangeable with the Embree
 * backend's (TestLocatorRayCaster compares them ray by ray). Embree finds the face in single
 * precision and recomputes the distance in double; this backend works in double throughout.
 *
 * Choices the interface leaves open:
 * - A ray is cast as the segment [o + tNear d, o + tEnd d], tEnd = min(tFar, the parameter past
 *   which the ray has left the mesh's bounding sphere around the box centre); RayHit::distance is
 *   the ray parameter t (the distance for a unit direction), like the Embree backend.
 * - ignoreFace: when the locator returns it, the ray is cast again from just past the hit
 *   (t + 2e-9 diagonal / |d|, the step growing 4x per attempt, at most 5 casts); a different
 *   face at exactly the same t (a ray through an edge of ignoreFace) may then be skipped too.
 * - Triangle tolerance: 1e-9 x the bounding-box diagonal, so a ray through a shared edge cannot
 *   slip between two triangles by rounding.
 */
class PARTAWAREFILTERS_EXPORT LocatorRayCaster : public RayCaster
{
public:
  /// @pre `triangles` holds only triangles in its polys (no verts, lines or strips) and has at
  ///      least one, with finite coordinates; std::invalid_argument otherwise. The caster keeps
  ///      its own copy of the points (mapped into the unit box) and shares the cells.
  explicit LocatorRayCaster(vtkPolyData* triangles);
  ~LocatorRayCaster() override;
  LocatorRayCaster(const LocatorRayCaster&) = delete;
  LocatorRayCaster& operator=(const LocatorRayCaster&) = delete;

  void Intersect(const Ray* rays, RayHit* hits, std::size_t count) const override;
  std::string Name() const override { return "vtk-static-cell-locator"; }

private:
  vtkSmartPointer<vtkPolyData> Mesh; ///< the input's cells on points in the unit-box frame
  vtkSmartPointer<vtkStaticCellLocator> Locator;
  internal::UnitBoxFrame Frame;
  double Center[3] = { 0.0, 0.0, 0.0 };      ///< in the frame, like the rest
  double Radius = 0.0;                       ///< half the bounding-box diagonal
  double Tolerance = 0.0;                    ///< triangle tolerance passed to IntersectWithLine
  std::vector<std::array<float, 3>> Normals; ///< unit normal of each face, for RayHit::cosine
};

} // namespace partaware
