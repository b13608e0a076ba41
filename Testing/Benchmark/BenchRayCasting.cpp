// Benchmark of the ray-casting backends on the two workloads of the part-aware metric:
//   sdf: 30 rays per face from its centroid in a cone around -n (paper §4.2, reference points),
//        ignoreFace = the face;
//   vsi: 100 rays in fixed global directions from an interior point (paper §4.3).
// Origins come in chunks of 64, ray k of every origin of a chunk one coherent run
// (RayCaster::IntersectCoherent), the origins either in file order or in Morton order.
// Prints one table row per (mesh, backend, mode, order, threads): rays per second of wall-clock
// time and per second of process CPU time (the per-core speed; it stays meaningful when other
// jobs share the machine), best of 3 runs.
//
// Usage: BenchRayCasting [--rays N] [--vtk-rays N] [--cone-degrees A] [--quick]
//                        [--device-config "frequency_level=simd512"] mesh.off...
// (--quick: only the default Embree configuration, Morton order)
// With no mesh argument it runs PSB 1, 281 and 284 from $PARTAWARE_PSB_DIR.
// Built with PARTAWARE_BENCH_WITH_VTK it also times partaware::LocatorRayCaster.
#include "Mesh.h"
#include "RayCaster.h"
#include "RayCasterInternal.h"
#include "RayLoops.h"
#include "ReferencePoints.h" // TangentFrame

#ifdef PARTAWARE_BENCH_WITH_VTK
#include "PartAwareLocatorRayCaster.h"
#include "PartAwareMeshAdapter.h"

#include <vtkPolyData.h>
#endif

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <functional>
#include <memory>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{
using partaware::Ray;
using partaware::RayCaster;
using partaware::RayHit;
using partaware::TriangleMesh;

/// Minimal OFF reader: "OFF", "V F E", V lines "x y z", F lines "n i0 .. in-1" (polygons are
/// fan-triangulated). '#' comments are skipped.
TriangleMesh ReadOff(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
  {
    throw std::runtime_error("cannot open " + path);
  }
  std::stringstream text;
  std::string line;
  while (std::getline(in, line))
  {
    text << line.substr(0, line.find('#')) << '\n';
  }
  std::string magic;
  text >> magic;
  if (magic != "OFF")
  {
    throw std::runtime_error(path + ": not an OFF file");
  }
  long nv = 0, nf = 0, ne = 0;
  text >> nv >> nf >> ne;
  TriangleMesh mesh;
  mesh.vertices.resize(nv, 3);
  for (long v = 0; v < nv; ++v)
  {
    text >> mesh.vertices(v, 0) >> mesh.vertices(v, 1) >> mesh.vertices(v, 2);
  }
  std::vector<int> tri;
  for (long f = 0; f < nf; ++f)
  {
    int n = 0;
    text >> n;
    std::vector<int> poly(n);
    for (int& i : poly)
    {
      text >> i;
    }
    for (int k = 1; k + 1 < n; ++k)
    {
      tri.insert(tri.end(), { poly[0], poly[k], poly[k + 1] });
    }
  }
  if (!text)
  {
    throw std::runtime_error(path + ": truncated OFF file");
  }
  mesh.faces.resize(static_cast<long>(tri.size() / 3), 3);
  std::copy(tri.begin(), tri.end(), mesh.faces.data());
  return mesh;
}

using Vec = Eigen::Vector3d;

/// n directions spread over the spherical cap of half-angle `halfAngle` around +z (Fibonacci
/// spiral in cos(theta)); the first is +z itself.
std::vector<Vec> CapDirections(int n, double halfAngle)
{
  std::vector<Vec> dirs;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  const double cosMin = std::cos(halfAngle);
  dirs.emplace_back(0, 0, 1);
  for (int k = 1; k < n; ++k)
  {
    const double z = 1.0 - (1.0 - cosMin) * k / (n - 1.0);
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    dirs.emplace_back(r * std::cos(golden * k), r * std::sin(golden * k), z);
  }
  return dirs;
}

/// The workload: rays grouped into batches of `batch` rays (one chunk of origins), one
/// IntersectCoherent() call per batch with runs of `run` rays.
struct Workload
{
  std::string name;
  std::vector<Ray> rays;
  std::size_t batch = 1;
  std::size_t run = 1;
  partaware::RayOrigins origins = partaware::RayOrigins::Interior;
};

constexpr int kOriginsPerChunk = 64;

/// Rays [origin][k] (origins in the given order) laid out chunk by chunk, ray k of every origin
/// of a chunk one run.
Workload Coherent(const std::string& name, const std::vector<std::vector<Ray>>& perOrigin,
  const std::vector<int>& order, std::size_t totalRays)
{
  Workload w{ name, {}, 0, 0,
    name == "sdf" ? partaware::RayOrigins::Surface : partaware::RayOrigins::Interior };
  const std::size_t k = perOrigin.front().size();
  w.batch = k * kOriginsPerChunk;
  w.run = kOriginsPerChunk;
  for (std::size_t begin = 0; w.rays.size() < totalRays; begin += kOriginsPerChunk)
  {
    for (std::size_t j = 0; j < k; ++j)
    {
      for (std::size_t p = 0; p < kOriginsPerChunk; ++p)
      {
        w.rays.push_back(perOrigin[order[(begin + p) % order.size()]][j]);
      }
    }
  }
  w.rays.resize(totalRays - totalRays % w.batch);
  return w;
}

/// Per face: 30 rays from its centroid into the cone around -n.
std::vector<std::vector<Ray>> SdfRays(
  const TriangleMesh& mesh, const partaware::FaceGeometry& geometry, double coneDegrees)
{
  const int raysPerFace = 30;
  const std::vector<Vec> cap = CapDirections(raysPerFace, 0.5 * coneDegrees * M_PI / 180.0);
  std::vector<std::vector<Ray>> rays(mesh.NumberOfFaces());
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    const Vec axis = -Vec(geometry.normals.row(f));
    Vec u, v;
    partaware::TangentFrame(-axis, u, v);
    for (const Vec& c : cap)
    {
      const Vec d = (c.x() * u + c.y() * v + c.z() * axis).normalized();
      Ray r;
      for (int k = 0; k < 3; ++k)
      {
        r.origin[k] = geometry.centroids(f, k);
        r.direction[k] = static_cast<float>(d[k]);
      }
      r.ignoreFace = f;
      rays[f].push_back(r);
    }
  }
  return rays;
}

/// Interior points: the midpoint of the -n ray of each face (a crude reference point), then 100
/// rays in fixed global directions (50 antipodal pairs, paper §4.3) from each. Returns the rays
/// per point and the points.
std::vector<std::vector<Ray>> VsiRays(const TriangleMesh& mesh,
  const partaware::FaceGeometry& geometry, const RayCaster& caster, partaware::Points& points)
{
  const int raysPerPoint = 100;
  std::vector<Vec> dirs;
  for (const Vec& d : CapDirections(raysPerPoint / 2, M_PI))
  {
    dirs.push_back(d);
    dirs.push_back(-d);
  }
  const int nf = mesh.NumberOfFaces();
  std::vector<Ray> inward(nf);
  for (int f = 0; f < nf; ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      inward[f].origin[k] = geometry.centroids(f, k);
      inward[f].direction[k] = static_cast<float>(-geometry.normals(f, k));
    }
    inward[f].ignoreFace = f;
  }
  std::vector<RayHit> hit(nf);
  caster.Intersect(inward.data(), hit.data(), inward.size());
  std::vector<std::vector<Ray>> rays;
  std::vector<Vec> found;
  for (int f = 0; f < nf; ++f)
  {
    if (hit[f].face < 0)
    {
      continue;
    }
    const Vec p =
      Vec(geometry.centroids.row(f)) - 0.5 * hit[f].distance * Vec(geometry.normals.row(f));
    found.push_back(p);
    rays.emplace_back();
    for (const Vec& d : dirs)
    {
      Ray r;
      for (int k = 0; k < 3; ++k)
      {
        r.origin[k] = p[k];
        r.direction[k] = static_cast<float>(d[k]);
      }
      rays.back().push_back(r);
    }
  }
  points.resize(static_cast<Eigen::Index>(found.size()), 3);
  for (std::size_t i = 0; i < found.size(); ++i)
  {
    points.row(static_cast<Eigen::Index>(i)) = found[i].transpose();
  }
  return rays;
}

struct Timing
{
  double raysPerSecond = 0.0;
  /// rays / process CPU time: the per-core speed, meaningful even on a busy machine
  double raysPerCpuSecond = 0.0;
  long misses = 0;
};

double ProcessCpuSeconds()
{
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// Best of `repeats` runs of the whole workload on `threads` OpenMP threads, one
/// IntersectCoherent() call per batch.
Timing Time(const RayCaster& caster, const Workload& w, int threads, int repeats)
{
  std::vector<RayHit> hits(w.rays.size());
  const long batches = static_cast<long>((w.rays.size() + w.batch - 1) / w.batch);
  double best = 1e300, bestCpu = 1e300;
  for (int rep = 0; rep < repeats; ++rep)
  {
    const double cpuStart = ProcessCpuSeconds();
    const auto start = std::chrono::steady_clock::now();
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
    for (long b = 0; b < batches; ++b)
    {
      const std::size_t begin = static_cast<std::size_t>(b) * w.batch;
      const std::size_t n = std::min(w.batch, w.rays.size() - begin);
      caster.IntersectCoherent(w.rays.data() + begin, hits.data() + begin, n, w.run, w.origins);
    }
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    best = std::min(best, seconds);
    bestCpu = std::min(bestCpu, ProcessCpuSeconds() - cpuStart);
  }
  Timing t;
  t.raysPerSecond = static_cast<double>(w.rays.size()) / best;
  t.raysPerCpuSecond = static_cast<double>(w.rays.size()) / bestCpu;
  t.misses = static_cast<long>(
    std::count_if(hits.begin(), hits.end(), [](const RayHit& h) { return h.face < 0; }));
  return t;
}

struct Backend
{
  std::string name;
  std::string mode;
  std::function<std::unique_ptr<RayCaster>()> create;
  bool slow = false; // time on a subset of the rays
};

} // namespace

int main(int argc, char** argv)
{
  std::size_t totalRays = 1000000;
  std::size_t vtkRays = 50000;
  double coneDegrees = 60.0;
  bool quick = false;       // only the default Embree configuration
  std::string deviceConfig; // passed to rtcNewDevice
  std::vector<std::string> paths;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--rays" && i + 1 < argc)
    {
      totalRays = std::strtoul(argv[++i], nullptr, 10);
    }
    else if (a == "--vtk-rays" && i + 1 < argc)
    {
      vtkRays = std::strtoul(argv[++i], nullptr, 10);
    }
    else if (a == "--cone-degrees" && i + 1 < argc)
    {
      coneDegrees = std::strtod(argv[++i], nullptr);
    }
    else if (a == "--device-config" && i + 1 < argc)
    {
      deviceConfig = argv[++i];
    }
    else if (a == "--quick")
    {
      quick = true;
    }
    else
    {
      paths.push_back(a);
    }
  }
  if (paths.empty())
  {
    const char* psb = std::getenv("PARTAWARE_PSB_DIR");
    const std::string dir = psb ? psb : "/work/shared/psb";
    for (const char* id : { "1", "281", "284" })
    {
      paths.push_back(dir + "/off/" + id + ".off");
    }
  }
  if (!partaware::HasEmbree())
  {
    std::printf("core built without Embree: nothing to time in the core-only build\n");
  }

  std::printf("# %zu rays per workload (VTK: %zu, one run), SDF cone %.0f deg, best of 3 runs; "
              "packet widths measured fastest here: %d (interior origins), %d (surface)\n",
    totalRays, vtkRays, coneDegrees,
    partaware::internal::MeasuredPacketWidth(partaware::RayOrigins::Interior),
    partaware::internal::MeasuredPacketWidth(partaware::RayOrigins::Surface));
  std::printf("%-7s %6s %-18s %-10s %-6s %-4s %7s %10s %12s %7s %8s\n", "mesh", "faces", "backend",
    "mode", "order", "work", "threads", "rays/s", "rays/cpu-s", "misses", "build ms");
  for (const std::string& path : paths)
  {
    const TriangleMesh mesh = ReadOff(path);
    const partaware::FaceGeometry geometry = partaware::ComputeFaceGeometry(mesh);
    std::string meshName = path.substr(path.find_last_of('/') + 1);
    meshName = meshName.substr(0, meshName.find('.'));

    std::vector<Backend> backends;
    if (partaware::HasEmbree())
    {
      std::vector<int> widths = { 0 };
      if (!quick)
      {
        widths = { 1, 4, 8, 16 };
      }
      for (const int width : widths)
      {
        partaware::internal::EmbreeOptions p;
        p.packetWidth = width;
        p.deviceConfig = deviceConfig;
        const std::string mode = width == 0 ? "measured"
          : width == 1                      ? "single"
                                            : "packet" + std::to_string(width);
        backends.push_back({ width == 0 ? "embree (default)" : "embree", mode,
          [&mesh, p] { return partaware::internal::CreateEmbreeRayCaster(mesh, p); } });
      }
    }
#ifdef PARTAWARE_BENCH_WITH_VTK
    const vtkSmartPointer<vtkPolyData> polyData = partaware::vtk::ToPolyData(mesh);
    backends.push_back({ "vtk-locator", "single",
      [&polyData] { return std::unique_ptr<RayCaster>(new partaware::LocatorRayCaster(polyData)); },
      true });
#endif
    if (backends.empty())
    {
      continue;
    }

    // The VSI interior points come from the default Embree caster (or the first backend).
    const std::unique_ptr<RayCaster> reference = backends.front().create();
    partaware::Points interior;
    const std::vector<std::vector<Ray>> sdfRays = SdfRays(mesh, geometry, coneDegrees);
    const std::vector<std::vector<Ray>> vsiRays = VsiRays(mesh, geometry, *reference, interior);
    std::vector<int> faces(mesh.NumberOfFaces()), points(interior.rows());
    std::iota(faces.begin(), faces.end(), 0);
    std::iota(points.begin(), points.end(), 0);
    using partaware::internal::OriginOrder;
    using partaware::internal::VisitOrder;
    const Workload workloads[2][2] = { { Coherent("sdf", sdfRays, faces, totalRays),
                                         Coherent("vsi", vsiRays, points, totalRays) },
      { Coherent(
          "sdf", sdfRays, VisitOrder(geometry.centroids, faces, OriginOrder::Morton), totalRays),
        Coherent("vsi", vsiRays, VisitOrder(interior, points, OriginOrder::Morton), totalRays) } };

    for (const Backend& backend : backends)
    {
      const auto start = std::chrono::steady_clock::now();
      const std::unique_ptr<RayCaster> caster = backend.create();
      const double buildMs =
        1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      for (int morton = quick ? 1 : 0; morton < 2; ++morton)
      {
        for (const Workload& full : workloads[morton])
        {
          Workload subset;
          const Workload* w = &full;
          if (backend.slow && vtkRays < full.rays.size())
          {
            subset = full;
            subset.rays.resize(vtkRays - vtkRays % full.batch);
            w = &subset;
          }
          for (int threads : { 1, 2 })
          {
            const Timing t = Time(*caster, *w, threads, backend.slow ? 1 : 3);
            std::printf("%-7s %6d %-18s %-10s %-6s %-4s %7d %10.0f %12.0f %7ld %8.1f\n",
              meshName.c_str(), mesh.NumberOfFaces(), backend.name.c_str(), backend.mode.c_str(),
              morton ? "morton" : "file", w->name.c_str(), threads, t.raysPerSecond,
              t.raysPerCpuSecond, t.misses, buildMs);
            std::fflush(stdout);
          }
        }
      }
    }
  }
  return 0;
}
