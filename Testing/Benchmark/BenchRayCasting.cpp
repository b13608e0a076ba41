// Benchmark of the ray-casting backends on the two workloads of the part-aware metric:
//   sdf: 30 rays per face from its centroid in a cone around -n (paper §4.2, reference points),
//        ignoreFace = the face, one Intersect() call per face;
//   vsi: 100 rays in fixed global directions from an interior point (paper §4.3),
//        one Intersect() call per point.
// Prints one table row per (mesh, backend, mode, threads): rays per second of wall-clock time
// and per second of process CPU time (the per-core speed; it stays meaningful when other jobs
// share the machine), best of 3 runs.
//
// Usage: BenchRayCasting [--rays N] [--vtk-rays N] [--cone-degrees A] [--quick] [--mode S]
//                        [--device-config "frequency_level=simd512"] mesh.off...
// (--quick: only the default Embree configuration; --mode S: only configurations whose mode
// name contains S, e.g. "single" or "ctxfilter")
// With no mesh argument it runs PSB 1, 281 and 284 from $PARTAWARE_PSB_DIR.
// Built with PARTAWARE_BENCH_WITH_VTK it also times partaware::LocatorRayCaster.
#include "Mesh.h"
#include "RayCaster.h"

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

/// The workload: rays grouped into batches, one Intersect() call per batch.
struct Workload
{
  std::string name;
  std::vector<Ray> rays;
  std::size_t batch = 1;
};

Workload MakeSdfWorkload(const TriangleMesh& mesh, const partaware::FaceGeometry& geometry,
  std::size_t totalRays, double coneDegrees)
{
  const int raysPerFace = 30;
  const std::vector<Vec> cap = CapDirections(raysPerFace, 0.5 * coneDegrees * M_PI / 180.0);
  Workload w{ "sdf", {}, static_cast<std::size_t>(raysPerFace) };
  w.rays.reserve(totalRays);
  for (std::size_t f = 0; w.rays.size() < totalRays; f = (f + 1) % mesh.NumberOfFaces())
  {
    const Vec axis = -Vec(geometry.normals.row(f));
    const Vec helper = std::abs(axis.x()) < 0.9 ? Vec(1, 0, 0) : Vec(0, 1, 0);
    const Vec u = axis.cross(helper).normalized();
    const Vec v = axis.cross(u);
    for (const Vec& c : cap)
    {
      const Vec d = (c.x() * u + c.y() * v + c.z() * axis).normalized();
      Ray r;
      for (int k = 0; k < 3; ++k)
      {
        r.origin[k] = static_cast<float>(geometry.centroids(f, k));
        r.direction[k] = static_cast<float>(d[k]);
      }
      r.ignoreFace = static_cast<int>(f);
      w.rays.push_back(r);
    }
  }
  w.rays.resize(totalRays);
  return w;
}

/// Interior points: the midpoint of the -n ray of each face (a crude reference point), then 100
/// rays in fixed global directions (50 antipodal pairs, paper §4.3) from each.
Workload MakeVsiWorkload(const TriangleMesh& mesh, const partaware::FaceGeometry& geometry,
  const RayCaster& caster, std::size_t totalRays)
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
      inward[f].origin[k] = static_cast<float>(geometry.centroids(f, k));
      inward[f].direction[k] = static_cast<float>(-geometry.normals(f, k));
    }
    inward[f].ignoreFace = f;
  }
  std::vector<RayHit> hit(nf);
  caster.Intersect(inward.data(), hit.data(), inward.size());
  Workload w{ "vsi", {}, static_cast<std::size_t>(raysPerPoint) };
  w.rays.reserve(totalRays);
  for (int f = 0; w.rays.size() < totalRays; f = (f + 1) % nf)
  {
    if (hit[f].face < 0)
    {
      continue;
    }
    const Vec p = Vec(geometry.centroids.row(f)) -
      0.5 * static_cast<double>(hit[f].distance) * Vec(geometry.normals.row(f));
    for (const Vec& d : dirs)
    {
      Ray r;
      for (int k = 0; k < 3; ++k)
      {
        r.origin[k] = static_cast<float>(p[k]);
        r.direction[k] = static_cast<float>(d[k]);
      }
      w.rays.push_back(r);
    }
  }
  w.rays.resize(totalRays);
  return w;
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

/// Best of `repeats` runs of the whole workload on `threads` OpenMP threads, one Intersect()
/// call per batch.
Timing Time(const RayCaster& caster, const Workload& w, int threads, int repeats)
{
  std::vector<RayHit> hits(w.rays.size());
  const long batches = static_cast<long>((w.rays.size() + w.batch - 1) / w.batch);
  double best = 1e300, bestCpu = 1e300;
  for (int rep = 0; rep < repeats; ++rep)
  {
    const double cpuStart = ProcessCpuSeconds();
    const auto start = std::chrono::steady_clock::now();
#pragma omp parallel for num_threads(threads) schedule(dynamic, 64)
    for (long b = 0; b < batches; ++b)
    {
      const std::size_t begin = static_cast<std::size_t>(b) * w.batch;
      const std::size_t n = std::min(w.batch, w.rays.size() - begin);
      caster.Intersect(w.rays.data() + begin, hits.data() + begin, n);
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

const char* ModeName(partaware::EmbreeQueryMode m)
{
  switch (m)
  {
    case partaware::EmbreeQueryMode::Single:
      return "single";
    case partaware::EmbreeQueryMode::Packet4:
      return "packet4";
    case partaware::EmbreeQueryMode::Packet8:
      return "packet8";
    case partaware::EmbreeQueryMode::Packet16:
      return "packet16";
    case partaware::EmbreeQueryMode::Stream:
      return "stream1M";
  }
  return "?";
}


} // namespace

int main(int argc, char** argv)
{
  std::size_t totalRays = 1000000;
  std::size_t vtkRays = 50000;
  double coneDegrees = 60.0;
  bool quick = false;     // only the default Embree configuration
  std::string modeFilter; // only Embree configurations whose mode name contains this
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
    else if (a == "--mode" && i + 1 < argc)
    {
      modeFilter = argv[++i];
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

  std::printf("# %zu rays per workload (VTK: %zu, one run), SDF cone %.0f deg, best of 3 runs\n",
    totalRays, vtkRays, coneDegrees);
  std::printf("%-6s %6s %-18s %-30s %-4s %7s %10s %12s %7s %8s\n", "mesh", "faces", "backend",
    "mode", "work", "threads", "rays/s", "rays/cpu-s", "misses", "build ms");
  for (const std::string& path : paths)
  {
    const TriangleMesh mesh = ReadOff(path);
    const partaware::FaceGeometry geometry = partaware::ComputeFaceGeometry(mesh);
    std::string meshName = path.substr(path.find_last_of('/') + 1);
    meshName = meshName.substr(0, meshName.find('.'));

    std::vector<Backend> backends;
    if (partaware::HasEmbree())
    {
      using partaware::EmbreeQueryMode;
      using partaware::EmbreeSelfHitPolicy;
      std::vector<partaware::EmbreeRayCasterParameters> configs;
      configs.emplace_back(); // the defaults
      if (!quick)
      {
        for (EmbreeQueryMode m : { EmbreeQueryMode::Single, EmbreeQueryMode::Packet4,
               EmbreeQueryMode::Packet8, EmbreeQueryMode::Packet16, EmbreeQueryMode::Stream })
        {
          for (EmbreeSelfHitPolicy s : { EmbreeSelfHitPolicy::Recast, EmbreeSelfHitPolicy::Filter })
          {
            for (bool robust : { true, false })
            {
              partaware::EmbreeRayCasterParameters p;
              p.mode = m;
              p.selfHit = s;
              p.robust = robust;
              configs.push_back(p);
            }
          }
        }
      }
      if (!quick)
      {
        partaware::EmbreeRayCasterParameters p; // the defaults without the double refinement
        p.refineDistances = false;
        configs.push_back(p);
      }
      for (std::size_t c = 0; c < configs.size(); ++c)
      {
        auto p = configs[c];
        p.deviceConfig = deviceConfig;
        const std::string mode = std::string(ModeName(p.mode)) +
          (p.selfHit == EmbreeSelfHitPolicy::Recast ? "/recast" : "/filter") +
          (p.robust ? "/robust" : "") + (p.refineDistances ? "" : "/norefine");
        if (c > 0 && mode.find(modeFilter) == std::string::npos)
        {
          continue;
        }
        backends.push_back({ c == 0 ? "embree (default)" : "embree", mode,
          [&mesh, p] { return partaware::CreateEmbreeRayCaster(mesh, p); } });
      }
    }
#ifdef PARTAWARE_BENCH_WITH_VTK
    const vtkSmartPointer<vtkPolyData> polyData = partaware::vtk::ToPolyData(mesh);
    backends.push_back({ "vtk-locator", "vtkStaticCellLocator",
      [&polyData] { return std::unique_ptr<RayCaster>(new partaware::LocatorRayCaster(polyData)); },
      true });
#endif
    if (backends.empty())
    {
      continue;
    }

    // The VSI interior points come from the default Embree caster (or the first backend).
    const std::unique_ptr<RayCaster> reference = backends.front().create();
    const Workload sdf = MakeSdfWorkload(mesh, geometry, totalRays, coneDegrees);
    const Workload vsi = MakeVsiWorkload(mesh, geometry, *reference, totalRays);

    for (const Backend& backend : backends)
    {
      const auto start = std::chrono::steady_clock::now();
      const std::unique_ptr<RayCaster> caster = backend.create();
      const double buildMs =
        1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      for (const Workload* full : { &sdf, &vsi })
      {
        Workload subset;
        const Workload* w = full;
        if (backend.slow && vtkRays < full->rays.size())
        {
          subset = *full;
          subset.rays.resize(vtkRays);
          w = &subset;
        }
        for (int threads : { 1, 2 })
        {
          const Timing t = Time(*caster, *w, threads, backend.slow ? 1 : 3);
          std::printf("%-6s %6d %-18s %-30s %-4s %7d %10.0f %12.0f %7ld %8.1f\n",
            meshName.c_str(), mesh.NumberOfFaces(), backend.name.c_str(), backend.mode.c_str(),
            w->name.c_str(), threads, t.raysPerSecond, t.raysPerCpuSecond, t.misses, buildMs);
          std::fflush(stdout);
        }
      }
    }
  }
  return 0;
}
