// PartAware core: the ray-casting interface every volumetric computation goes through. VTK-free.
#pragma once

#include "Mesh.h"

#include <cstddef>
#include <limits>
#include <memory>
#include <string>

namespace partaware
{

/// One ray: origin, unit direction, the parametric interval [tNear, tFar] searched, and a face
/// that may not be hit (the face the ray leaves from, -1 for none).
struct Ray
{
  float origin[3];
  float direction[3];
  float tNear = 0.0f;
  float tFar = std::numeric_limits<float>::infinity();
  int ignoreFace = -1;
};

/// Result of one ray: distance along the (unit) direction and the face hit; face == -1 is a miss.
struct RayHit
{
  float distance = std::numeric_limits<float>::infinity();
  int face = -1;
};

/// First-hit ray queries against one triangle mesh. Implementations build their acceleration
/// structure in the constructor (before any parallel loop) and Intersect() is thread-safe.
class RayCaster
{
public:
  virtual ~RayCaster() = default;

  /// First hit of each of rays[0..count) in [tNear, tFar], skipping ray.ignoreFace.
  virtual void Intersect(const Ray* rays, RayHit* hits, std::size_t count) const = 0;

  /// Short name of the backend ("embree", "vtk-static-cell-locator", ...).
  virtual std::string Name() const = 0;
};

/// Factory for the backends the core itself provides (those that need no VTK).
/// Known names: "embree" (when built with Embree): the Embree backend with the default
/// EmbreeRayCasterParameters. Returns nullptr for an unknown or unavailable backend.
/// Throws std::invalid_argument for a mesh ValidateMesh() rejects (or whose coordinates overflow
/// single precision) and std::runtime_error when Embree reports an error.
std::unique_ptr<RayCaster> CreateRayCaster(const std::string& backend, const TriangleMesh& mesh);

/// True when the core was built with Embree.
bool HasEmbree();

/// How the Embree backend hands a batch of rays to Embree. All modes give the same hits up to
/// Embree's single-precision rounding (packet and single-ray kernels may differ in the last ulp).
enum class EmbreeQueryMode
{
  Single,   ///< rtcIntersect1 per ray
  Packet4,  ///< rtcIntersect4 on consecutive groups of 4 rays
  Packet8,  ///< rtcIntersect8 on consecutive groups of 8 rays
  Packet16, ///< rtcIntersect16 on consecutive groups of 16 rays
  Stream    ///< rtcIntersect1M on chunks of 64 rays (Embree regroups the rays itself)
};

/// How the Embree backend keeps Ray::ignoreFace out of the results.
enum class EmbreeSelfHitPolicy
{
  /// Cast; when the hit is ignoreFace, cast that ray again from just past the hit (tNear moved
  /// to the next float above the hit distance). Costs one extra ray per self-hit only.
  Recast,
  /// An Embree intersection filter, passed in the intersection context
  /// (RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION) for rays that have an ignoreFace only, rejects that
  /// face during traversal: exact, no second ray, and rays without an ignoreFace pay nothing.
  Filter
};

/// Options of the Embree backend. The defaults are the fastest watertight combination measured
/// on the SDF-cone and VSI workloads (Testing/Benchmark/BenchRayCasting.cpp, PSB 1/281/284):
/// single rays beat 4/8/16-wide packets and rtcIntersect1M streams by 20-115% on both workloads
/// (the VSI directions diverge, and the 30 cone rays of a face are not coherent enough), and
/// Filter beats Recast by ~20% on SDF rays (half of them see their own face at t ~ 0 when
/// tNear = 0) at equal VSI speed.
struct EmbreeRayCasterParameters
{
  EmbreeQueryMode mode = EmbreeQueryMode::Single;
  EmbreeSelfHitPolicy selfHit = EmbreeSelfHitPolicy::Filter;
  /// RTC_SCENE_FLAG_ROBUST: watertight triangle tests (Embree's triangle4v/Pluecker kernels) and
  /// conservative box tests, so no ray slips between triangles sharing an edge or vertex. Off,
  /// Embree uses faster Moeller tests and a spatial-split BVH: ~20% more rays/s but a ~5x slower
  /// build (52 ms instead of 10 ms on 50K faces), and rays leak: 30 of 642 rays aimed
  /// at the vertices of an icosphere (95 with packets), 1 VSI ray per million on PSB 281 with
  /// packets. A leaked ray ruins an SDF or VSI sample, so it is on by default.
  bool robust = true;
  /// Recompute short hits in double precision against the plane of the hit face (from the
  /// double-precision mesh). Embree's own t carries the rounding of the vertices to float, an
  /// absolute error of ~1e-7 x the largest coordinate M, which dominates for short hits (an SDF
  /// ray across a thin part or a fold: 0.3% off at t = 2e-6 on PSB 284). Hits closer than
  /// 0.01 M are refined, so every distance is within ~1.2e-5 relative of the double-precision
  /// answer for the (float) ray, at almost no cost (only short hits pay).
  bool refineDistances = true;
  /// Extra rtcNewDevice configuration string (e.g. "threads=2"); empty for Embree's defaults.
  std::string deviceConfig;
};

/// The Embree backend with explicit options (CreateRayCaster("embree", mesh) uses the defaults).
/// Returns nullptr when the core was built without Embree. The BVH (RTC_BUILD_QUALITY_HIGH) is
/// built here, once; Intersect() is then thread-safe and reports RayHit::distance as the ray
/// parameter t of the hit (the distance when the direction is unit), in single precision.
/// Throws like CreateRayCaster.
std::unique_ptr<RayCaster> CreateEmbreeRayCaster(
  const TriangleMesh& mesh, const EmbreeRayCasterParameters& parameters = {});

} // namespace partaware
