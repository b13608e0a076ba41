// PartAware core: ray-casting backends that need no VTK (Embree 3).
#include "RayCaster.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#ifdef PARTAWARE_HAS_EMBREE
#include <embree3/rtcore.h>
#include <xmmintrin.h>
#endif

namespace partaware
{

bool HasEmbree()
{
#ifdef PARTAWARE_HAS_EMBREE
  return true;
#else
  return false;
#endif
}

#ifdef PARTAWARE_HAS_EMBREE
namespace
{

/// Releases our reference to an Embree geometry.
struct GeometryReleaser
{
  void operator()(RTCGeometryTy* geometry) const { rtcReleaseGeometry(geometry); }
};

/// Readable name of an Embree error code.
const char* EmbreeErrorName(RTCError code)
{
  switch (code)
  {
    case RTC_ERROR_NONE:
      return "no error";
    case RTC_ERROR_UNKNOWN:
      return "unknown error";
    case RTC_ERROR_INVALID_ARGUMENT:
      return "invalid argument";
    case RTC_ERROR_INVALID_OPERATION:
      return "invalid operation";
    case RTC_ERROR_OUT_OF_MEMORY:
      return "out of memory";
    case RTC_ERROR_UNSUPPORTED_CPU:
      return "unsupported CPU";
    case RTC_ERROR_CANCELLED:
      return "cancelled";
  }
  return "unrecognised error code";
}

/// First error Embree reported on a device, with its message. Embree calls the error function on
/// the thread that caused the error and never aborts; we record the error there and throw from
/// our own code after the call returns (throwing through Embree's C ABI would be undefined).
struct EmbreeErrorLog
{
  std::mutex Lock;
  RTCError Code = RTC_ERROR_NONE;
  std::string Message;
};

void RecordEmbreeError(void* userPtr, RTCError code, const char* message)
{
  auto* log = static_cast<EmbreeErrorLog*>(userPtr);
  std::lock_guard<std::mutex> guard(log->Lock);
  if (log->Code == RTC_ERROR_NONE)
  {
    log->Code = code;
    log->Message = message ? message : "";
  }
}

/// Sets the SSE "flush to zero" and "denormals are zero" modes for the lifetime of the object
/// and restores the caller's MXCSR afterwards. Embree asks for both modes (denormal operands
/// slow its SIMD kernels down); restoring keeps the caller's floating-point environment intact.
class DenormalsAreZeroScope
{
public:
  DenormalsAreZeroScope()
    : Saved(_mm_getcsr())
  {
    _mm_setcsr(Saved | 0x8040u); // FTZ (bit 15) | DAZ (bit 6)
  }
  ~DenormalsAreZeroScope() { _mm_setcsr(Saved); }
  DenormalsAreZeroScope(const DenormalsAreZeroScope&) = delete;
  DenormalsAreZeroScope& operator=(const DenormalsAreZeroScope&) = delete;

private:
  unsigned int Saved;
};

/// Context filter of EmbreeSelfHitPolicy::Filter: rejects a candidate hit whose primitive is the
/// ray's ignoreFace, stored in the ray id (RTCRay::id; ~0u for "none").
void RejectIgnoredFace(const RTCFilterFunctionNArguments* args)
{
  for (unsigned int i = 0; i < args->N; ++i)
  {
    if (args->valid[i] != -1)
    {
      continue;
    }
    if (RTCHitN_primID(args->hit, args->N, i) == RTCRayN_id(args->ray, args->N, i))
    {
      args->valid[i] = 0;
    }
  }
}

/// Embree's ray-packet types and entry points by packet width.
template <int N>
struct EmbreePacket;
template <>
struct EmbreePacket<4>
{
  using Type = RTCRayHit4;
  static void Intersect(const int* valid, RTCScene scene, RTCIntersectContext* context, Type* rh)
  {
    rtcIntersect4(valid, scene, context, rh);
  }
};
template <>
struct EmbreePacket<8>
{
  using Type = RTCRayHit8;
  static void Intersect(const int* valid, RTCScene scene, RTCIntersectContext* context, Type* rh)
  {
    rtcIntersect8(valid, scene, context, rh);
  }
};
template <>
struct EmbreePacket<16>
{
  using Type = RTCRayHit16;
  static void Intersect(const int* valid, RTCScene scene, RTCIntersectContext* context, Type* rh)
  {
    rtcIntersect16(valid, scene, context, rh);
  }
};

/// ignoreFace as Embree's ray id: -1 (none) maps to ~0u, which no primitive id reaches.
inline unsigned int RayId(const Ray& ray)
{
  return static_cast<unsigned int>(ray.ignoreFace);
}

void FillRay(const Ray& ray, RTCRayHit& rh)
{
  rh.ray.org_x = ray.origin[0];
  rh.ray.org_y = ray.origin[1];
  rh.ray.org_z = ray.origin[2];
  rh.ray.dir_x = ray.direction[0];
  rh.ray.dir_y = ray.direction[1];
  rh.ray.dir_z = ray.direction[2];
  rh.ray.tnear = ray.tNear;
  rh.ray.tfar = ray.tFar;
  rh.ray.time = 0.0f;
  rh.ray.mask = ~0u;
  rh.ray.id = RayId(ray);
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
}

/// The Embree 3 backend: one triangle geometry, BVH built once in the constructor.
class EmbreeRayCaster final : public RayCaster
{
public:
  EmbreeRayCaster(const TriangleMesh& mesh, const EmbreeRayCasterParameters& parameters);
  ~EmbreeRayCaster() override;
  EmbreeRayCaster(const EmbreeRayCaster&) = delete;
  EmbreeRayCaster& operator=(const EmbreeRayCaster&) = delete;

  void Intersect(const Ray* rays, RayHit* hits, std::size_t count) const override;
  std::string Name() const override { return "embree"; }

private:
  void ThrowIfError(const char* step);
  void IntersectSingle(const Ray* rays, RayHit* hits, std::size_t count) const;
  void IntersectStream(const Ray* rays, RayHit* hits, std::size_t count) const;
  template <int N>
  void IntersectPackets(const Ray* rays, RayHit* hits, std::size_t count) const;
  /// Stores the result of `ray` in `hit`; under EmbreeSelfHitPolicy::Recast, first re-casts the
  /// ray past its ignoreFace when Embree returned that face.
  void Finish(const Ray& ray, unsigned int primID, float t, RayHit& hit) const;
  /// The ray parameter of the hit with the plane of face primID, in double; Embree's t when the
  /// face is degenerate or the ray grazes its plane (|n.d| < 1e-6 |d|).
  float RefinedDistance(const Ray& ray, unsigned int primID, float t) const;

  EmbreeRayCasterParameters Parameters;
  EmbreeErrorLog Errors; // address must stay fixed: Embree holds a pointer to it
  /// Per face: unit normal (x, y, z) and plane offset n . a, in double (refineDistances only).
  std::vector<std::array<double, 4>> Planes;
  /// Hits closer than this are refined in double (0 when refineDistances is off): 1% of the
  /// largest |coordinate| M. Embree's t carries an absolute error of about FLT_EPSILON * M from
  /// the float vertices, so farther hits are already within ~1.2e-5 relative, and the refinement
  /// (a random access into Planes, ~15% of the ray time on 50K faces when done for every hit)
  /// is paid only by the few short hits.
  float RefineBelow = 0.0f;
  RTCDevice Device = nullptr;
  RTCScene Scene = nullptr;
};

EmbreeRayCaster::EmbreeRayCaster(
  const TriangleMesh& mesh, const EmbreeRayCasterParameters& parameters)
  : Parameters(parameters)
{
  const std::string invalid = ValidateMesh(mesh);
  if (!invalid.empty())
  {
    throw std::invalid_argument("Embree ray caster: " + invalid);
  }

  Device =
    rtcNewDevice(Parameters.deviceConfig.empty() ? nullptr : Parameters.deviceConfig.c_str());
  if (!Device)
  {
    throw std::runtime_error(std::string("Embree: rtcNewDevice(\"") + Parameters.deviceConfig +
      "\") failed: " + EmbreeErrorName(rtcGetDeviceError(nullptr)));
  }
  rtcSetDeviceErrorFunction(Device, RecordEmbreeError, &Errors);

  try
  {
    Scene = rtcNewScene(Device);
    rtcSetSceneBuildQuality(Scene, RTC_BUILD_QUALITY_HIGH);
    int flags = Parameters.robust ? RTC_SCENE_FLAG_ROBUST : RTC_SCENE_FLAG_NONE;
    if (Parameters.selfHit == EmbreeSelfHitPolicy::Filter)
    {
      flags |= RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION;
    }
    rtcSetSceneFlags(Scene, static_cast<RTCSceneFlags>(flags));
    ThrowIfError("creating the scene");

    // The scene keeps its own reference once the geometry is attached; ours goes with `owner`.
    std::unique_ptr<RTCGeometryTy, GeometryReleaser> owner(
      rtcNewGeometry(Device, RTC_GEOMETRY_TYPE_TRIANGLE));
    ThrowIfError("creating the triangle geometry");
    RTCGeometry geometry = owner.get();
    rtcSetGeometryBuildQuality(geometry, RTC_BUILD_QUALITY_HIGH);
    const int nv = mesh.NumberOfVertices();
    const int nf = mesh.NumberOfFaces();
    // Embree allocates the buffers itself (with the padding its SIMD loads need).
    auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry,
      RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), static_cast<size_t>(nv)));
    auto* indices = static_cast<unsigned int*>(rtcSetNewGeometryBuffer(geometry,
      RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned int),
      static_cast<size_t>(nf)));
    if (!vertices || !indices)
    {
      ThrowIfError("allocating the geometry buffers");
      throw std::runtime_error("Embree: could not allocate the geometry buffers");
    }
    for (int v = 0; v < nv; ++v)
    {
      for (int k = 0; k < 3; ++k)
      {
        const float x = static_cast<float>(mesh.vertices(v, k));
        if (!std::isfinite(x))
        {
          throw std::invalid_argument("Embree ray caster: vertex " + std::to_string(v) +
            " does not fit in single precision (Embree works in float)");
        }
        vertices[3 * v + k] = x;
      }
    }
    for (int f = 0; f < nf; ++f)
    {
      for (int k = 0; k < 3; ++k)
      {
        indices[3 * f + k] = static_cast<unsigned int>(mesh.faces(f, k));
      }
    }
    if (Parameters.refineDistances)
    {
      Planes.resize(static_cast<std::size_t>(nf));
      for (int f = 0; f < nf; ++f)
      {
        const Eigen::Vector3d a = mesh.vertices.row(mesh.faces(f, 0));
        const Eigen::Vector3d b = mesh.vertices.row(mesh.faces(f, 1));
        const Eigen::Vector3d c = mesh.vertices.row(mesh.faces(f, 2));
        Eigen::Vector3d n = (b - a).cross(c - a);
        const double length = n.norm();
        n = length > 0.0 ? Eigen::Vector3d(n / length) : Eigen::Vector3d::Zero();
        Planes[f] = { n.x(), n.y(), n.z(), n.dot(a) };
      }
      RefineBelow = static_cast<float>(0.01 * mesh.vertices.cwiseAbs().maxCoeff());
    }
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(Scene, geometry); // geometry id 0
    ThrowIfError("committing the triangle geometry");

    rtcCommitScene(Scene);
    ThrowIfError("building the BVH");
  }
  catch (...)
  {
    if (Scene)
    {
      rtcReleaseScene(Scene);
    }
    rtcReleaseDevice(Device);
    throw;
  }
}

EmbreeRayCaster::~EmbreeRayCaster()
{
  rtcReleaseScene(Scene);
  rtcReleaseDevice(Device);
}

void EmbreeRayCaster::ThrowIfError(const char* step)
{
  const RTCError code = rtcGetDeviceError(Device);
  std::string message;
  {
    std::lock_guard<std::mutex> guard(Errors.Lock);
    if (Errors.Code == RTC_ERROR_NONE && code == RTC_ERROR_NONE)
    {
      return;
    }
    message = Errors.Code != RTC_ERROR_NONE ? Errors.Message : std::string();
    const RTCError reported = Errors.Code != RTC_ERROR_NONE ? Errors.Code : code;
    message = std::string("Embree error while ") + step + ": " + EmbreeErrorName(reported) +
      (message.empty() ? std::string() : " (" + message + ")");
  }
  throw std::runtime_error(message);
}

void EmbreeRayCaster::Finish(const Ray& ray, unsigned int primID, float t, RayHit& hit) const
{
  if (Parameters.selfHit == EmbreeSelfHitPolicy::Recast && ray.ignoreFace >= 0)
  {
    // Re-cast from just past the ignored face. Embree accepts hits with tnear <= t and its
    // intersection of one ray with one triangle is deterministic, so moving tnear above t skips
    // exactly that face. The first re-cast starts at the next float above t, but at least at
    // FLT_MIN: a self-hit at t = -0 is common, and a denormal tnear would be flushed back to 0
    // by the FTZ/DAZ mode set in Intersect(). The step then grows, in case a later attempt lands
    // on the same face again (it cannot for a planar triangle; the guard only bounds the loop).
    // Consequence: a different face at *exactly* the same t (the ray through a shared edge of
    // ignoreFace) is skipped too; the Filter policy does not have this edge case.
    float step = std::numeric_limits<float>::min();
    for (int attempt = 0; attempt < 4 && primID == static_cast<unsigned int>(ray.ignoreFace);
         ++attempt)
    {
      RTCRayHit rh;
      FillRay(ray, rh);
      rh.ray.tnear = std::max(std::nextafter(t, std::numeric_limits<float>::infinity()), t + step);
      step = std::max(step, std::abs(t) * std::numeric_limits<float>::epsilon()) * 16.0f;
      RTCIntersectContext context;
      rtcInitIntersectContext(&context);
      rtcIntersect1(Scene, &context, &rh);
      primID = rh.hit.geomID == RTC_INVALID_GEOMETRY_ID ? RTC_INVALID_GEOMETRY_ID : rh.hit.primID;
      t = rh.ray.tfar;
    }
    if (primID == static_cast<unsigned int>(ray.ignoreFace))
    {
      primID = RTC_INVALID_GEOMETRY_ID; // never report ignoreFace
    }
  }
  if (primID == RTC_INVALID_GEOMETRY_ID)
  {
    hit.distance = std::numeric_limits<float>::infinity();
    hit.face = -1;
  }
  else
  {
    hit.distance = t < RefineBelow ? RefinedDistance(ray, primID, t) : t;
    hit.face = static_cast<int>(primID);
  }
}

float EmbreeRayCaster::RefinedDistance(const Ray& ray, unsigned int primID, float t) const
{
  const std::array<double, 4>& plane = Planes[primID];
  const double nd = plane[0] * ray.direction[0] + plane[1] * ray.direction[1] +
    plane[2] * ray.direction[2];
  const double dd = static_cast<double>(ray.direction[0]) * ray.direction[0] +
    static_cast<double>(ray.direction[1]) * ray.direction[1] +
    static_cast<double>(ray.direction[2]) * ray.direction[2];
  if (!(nd * nd > 1e-12 * dd)) // degenerate face (zero normal) or grazing ray
  {
    return t;
  }
  const double no = plane[0] * ray.origin[0] + plane[1] * ray.origin[1] + plane[2] * ray.origin[2];
  // Embree found the hit inside [tNear, tFar]; keep the refined value there too.
  return std::min(std::max(static_cast<float>((plane[3] - no) / nd), ray.tNear), ray.tFar);
}

void EmbreeRayCaster::IntersectSingle(const Ray* rays, RayHit* hits, std::size_t count) const
{
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCIntersectContext filtered;
  rtcInitIntersectContext(&filtered);
  if (Parameters.selfHit == EmbreeSelfHitPolicy::Filter)
  {
    filtered.filter = RejectIgnoredFace;
  }
  for (std::size_t i = 0; i < count; ++i)
  {
    RTCRayHit rh;
    FillRay(rays[i], rh);
    rtcIntersect1(Scene, rays[i].ignoreFace >= 0 ? &filtered : &context, &rh);
    Finish(rays[i],
      rh.hit.geomID == RTC_INVALID_GEOMETRY_ID ? RTC_INVALID_GEOMETRY_ID : rh.hit.primID,
      rh.ray.tfar, hits[i]);
  }
}

void EmbreeRayCaster::IntersectStream(const Ray* rays, RayHit* hits, std::size_t count) const
{
  // Chunks on the stack keep the call allocation-free; 64 rays are enough for Embree to form
  // its internal packets.
  constexpr std::size_t kChunk = 64;
  RTCRayHit stream[kChunk];
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  if (Parameters.selfHit == EmbreeSelfHitPolicy::Filter)
  {
    context.filter = RejectIgnoredFace;
  }
  for (std::size_t begin = 0; begin < count; begin += kChunk)
  {
    const std::size_t n = std::min(kChunk, count - begin);
    for (std::size_t i = 0; i < n; ++i)
    {
      FillRay(rays[begin + i], stream[i]);
    }
    rtcIntersect1M(Scene, &context, stream, static_cast<unsigned int>(n), sizeof(RTCRayHit));
    for (std::size_t i = 0; i < n; ++i)
    {
      const RTCRayHit& rh = stream[i];
      Finish(rays[begin + i],
        rh.hit.geomID == RTC_INVALID_GEOMETRY_ID ? RTC_INVALID_GEOMETRY_ID : rh.hit.primID,
        rh.ray.tfar, hits[begin + i]);
    }
  }
}

template <int N>
void EmbreeRayCaster::IntersectPackets(const Ray* rays, RayHit* hits, std::size_t count) const
{
  using Packet = typename EmbreePacket<N>::Type;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  if (Parameters.selfHit == EmbreeSelfHitPolicy::Filter)
  {
    context.filter = RejectIgnoredFace;
  }
  for (std::size_t begin = 0; begin < count; begin += N)
  {
    const std::size_t n = std::min<std::size_t>(N, count - begin);
    alignas(64) int valid[N];
    Packet packet;
    for (std::size_t i = 0; i < static_cast<std::size_t>(N); ++i)
    {
      // Lanes past the end repeat the last ray and are masked out.
      const Ray& ray = rays[begin + std::min(i, n - 1)];
      valid[i] = i < n ? -1 : 0;
      packet.ray.org_x[i] = ray.origin[0];
      packet.ray.org_y[i] = ray.origin[1];
      packet.ray.org_z[i] = ray.origin[2];
      packet.ray.dir_x[i] = ray.direction[0];
      packet.ray.dir_y[i] = ray.direction[1];
      packet.ray.dir_z[i] = ray.direction[2];
      packet.ray.tnear[i] = ray.tNear;
      packet.ray.tfar[i] = ray.tFar;
      packet.ray.time[i] = 0.0f;
      packet.ray.mask[i] = ~0u;
      packet.ray.id[i] = RayId(ray);
      packet.ray.flags[i] = 0;
      packet.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
      packet.hit.primID[i] = RTC_INVALID_GEOMETRY_ID;
      packet.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
    }
    EmbreePacket<N>::Intersect(valid, Scene, &context, &packet);
    for (std::size_t i = 0; i < n; ++i)
    {
      Finish(rays[begin + i],
        packet.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID ? RTC_INVALID_GEOMETRY_ID
                                                         : packet.hit.primID[i],
        packet.ray.tfar[i], hits[begin + i]);
    }
  }
}

void EmbreeRayCaster::Intersect(const Ray* rays, RayHit* hits, std::size_t count) const
{
  if (count == 0)
  {
    return;
  }
  DenormalsAreZeroScope denormals;
  switch (Parameters.mode)
  {
    case EmbreeQueryMode::Single:
      IntersectSingle(rays, hits, count);
      break;
    case EmbreeQueryMode::Packet4:
      IntersectPackets<4>(rays, hits, count);
      break;
    case EmbreeQueryMode::Packet8:
      IntersectPackets<8>(rays, hits, count);
      break;
    case EmbreeQueryMode::Packet16:
      IntersectPackets<16>(rays, hits, count);
      break;
    case EmbreeQueryMode::Stream:
      IntersectStream(rays, hits, count);
      break;
  }
}

} // namespace
#endif // PARTAWARE_HAS_EMBREE

std::unique_ptr<RayCaster> CreateEmbreeRayCaster(
  const TriangleMesh& mesh, const EmbreeRayCasterParameters& parameters)
{
#ifdef PARTAWARE_HAS_EMBREE
  return std::unique_ptr<RayCaster>(new EmbreeRayCaster(mesh, parameters));
#else
  (void)mesh;
  (void)parameters;
  return nullptr;
#endif
}

std::unique_ptr<RayCaster> CreateRayCaster(const std::string& backend, const TriangleMesh& mesh)
{
  if (backend == "embree")
  {
    return CreateEmbreeRayCaster(mesh);
  }
  return nullptr;
}

} // namespace partaware
