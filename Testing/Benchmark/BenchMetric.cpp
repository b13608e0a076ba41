// Benchmark of the volumetric stages of the part-aware metric (paper §4.2-4.3): reference
// points (SDF cone rays + smoothing) and volumetric shape images, on PSB meshes.
//
// Usage: BenchMetric [--threads N] [--repeat N] [--subset CELL] [--sensitivity] [--contrast]
//                    [--embree-mode single|packet4|packet8|packet16|stream] [mesh.off ...]
//   default        timing table: mesh, faces, reference-point time, VSI time, rays/s, and the
//                  "bare" Intersect() throughput on the same ray batches (no ray generation,
//                  no reduction, no smoothing) for comparison. Meshes default to PSB 281, 284.
//   --subset CELL  also time the VSI subset mode with this cell size (fraction of the diagonal)
//   --sensitivity  shape-diameter change against 121 rays for 7..61 rays per face
//   --contrast     part-boundary contrast of the VSI weights against the first human
//                  segmentation (PSB seg/N/N_0.seg): ROC AUC and mean ratio of the weights of
//                  edges between segments vs. inside segments, for several settings. Meshes
//                  default to one per category family (1 21 81 121 181 201 281 381).
// PSB files come from $PARTAWARE_PSB_DIR (default /work/shared/psb).
#include "DualGraph.h"
#include "Mesh.h"
#include "OffIO.h"
#include "PartAwareMetric.h"
#include "RayCaster.h"
#include "ReferencePoints.h"
#include "SegIO.h"
#include "ShortestPaths.h"
#include "VolumetricShapeImage.h"
#include "VsiWeightsInternal.h"

#include <omp.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace
{
using namespace partaware;

/// CPU time of the whole process (all threads), seconds.
double ProcessCpuSeconds()
{
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

/// Best wall-clock time of `repeat` runs; *cpu (optional) gets the process CPU time of that run.
/// On a machine shared with other jobs the wall time grows with the load, the CPU time much less.
double Seconds(const std::function<void()>& work, int repeat, double* cpu = nullptr)
{
  double best = std::numeric_limits<double>::infinity();
  for (int r = 0; r < repeat; ++r)
  {
    const double cpuStart = ProcessCpuSeconds();
    const auto start = std::chrono::steady_clock::now();
    work();
    const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (wall < best)
    {
      best = wall;
      if (cpu)
      {
        *cpu = ProcessCpuSeconds() - cpuStart;
      }
    }
  }
  return best;
}

std::string PsbDir()
{
  const char* dir = std::getenv("PARTAWARE_PSB_DIR");
  return dir && *dir ? dir : "/work/shared/psb";
}

std::string MeshPath(const std::string& name)
{
  if (name.find('/') != std::string::npos || name.find(".off") != std::string::npos)
  {
    return name;
  }
  return PsbDir() + "/off/" + name + ".off";
}

std::string BaseName(const std::string& path)
{
  std::string s = path.substr(path.find_last_of('/') + 1);
  const auto dot = s.find(".off");
  return dot == std::string::npos ? s : s.substr(0, dot);
}

struct Scene
{
  TriangleMesh mesh;
  FaceGeometry geometry;
  DualGraph graph;
  std::unique_ptr<RayCaster> caster;
};

/// Embree query mode for the benchmark (--embree-mode; default: the backend's default).
EmbreeRayCasterParameters gEmbree;

Scene Load(const std::string& path)
{
  Scene s;
  s.mesh = TriangulatePolygons(ReadOffFile(path)).mesh;
  s.geometry = ComputeFaceGeometry(s.mesh);
  s.graph = BuildDualGraph(s.mesh);
  s.caster = CreateEmbreeRayCaster(s.mesh, gEmbree);
  if (!s.caster)
  {
    throw std::runtime_error("BenchMetric needs the Embree backend");
  }
  return s;
}

/// The ray batches of ComputeReferencePoints' cone stage (chunks of 64 faces, ray-major).
std::vector<std::vector<Ray>> ConeBatches(const Scene& s, int raysPerFace)
{
  const Points cone = ConeDirections(raysPerFace, 80.0);
  const float tNear = static_cast<float>(1e-5 * BoundingBoxDiagonal(s.mesh));
  std::vector<std::vector<Ray>> batches;
  for (int begin = 0; begin < s.mesh.NumberOfFaces(); begin += 64)
  {
    const int end = std::min(s.mesh.NumberOfFaces(), begin + 64);
    std::vector<Ray> rays;
    for (int k = 0; k < raysPerFace; ++k)
    {
      for (int f = begin; f < end; ++f)
      {
        const Eigen::Vector3d n = s.geometry.normals.row(f).transpose();
        if (n.squaredNorm() < 0.25)
        {
          continue;
        }
        Eigen::Vector3d b1, b2;
        TangentFrame(n, b1, b2);
        const Eigen::Vector3d d = cone(k, 0) * b1 + cone(k, 1) * b2 - cone(k, 2) * n;
        Ray ray;
        for (int c = 0; c < 3; ++c)
        {
          ray.origin[c] = static_cast<float>(s.geometry.centroids(f, c));
          ray.direction[c] = static_cast<float>(d[c]);
        }
        ray.tNear = tNear;
        ray.ignoreFace = f;
        rays.push_back(ray);
      }
    }
    batches.push_back(std::move(rays));
  }
  return batches;
}

/// The ray batches of ComputeVolumetricShapeImages (chunks of 32 points, direction-major).
std::vector<std::vector<Ray>> VsiBatches(const Points& points, int m)
{
  const Points directions = SphereDirections(m);
  std::vector<std::vector<Ray>> batches;
  for (int begin = 0; begin < points.rows(); begin += 32)
  {
    const int end = std::min(static_cast<int>(points.rows()), begin + 32);
    std::vector<Ray> rays;
    for (int j = 0; j < m; ++j)
    {
      for (int p = begin; p < end; ++p)
      {
        Ray ray;
        for (int c = 0; c < 3; ++c)
        {
          ray.origin[c] = static_cast<float>(points(p, c));
          ray.direction[c] = static_cast<float>(directions(j, c));
        }
        rays.push_back(ray);
      }
    }
    batches.push_back(std::move(rays));
  }
  return batches;
}

/// Time of Intersect() alone over the batches, same scheduling as the core.
double BareSeconds(const RayCaster& caster, const std::vector<std::vector<Ray>>& batches,
  int threads, int repeat, long long* rayCount, double* cpu)
{
  long long count = 0;
  for (const auto& b : batches)
  {
    count += static_cast<long long>(b.size());
  }
  *rayCount = count;
  return Seconds(
    [&]
    {
#pragma omp parallel num_threads(threads)
      {
        std::vector<RayHit> hits;
#pragma omp for schedule(dynamic, 1)
        for (int i = 0; i < static_cast<int>(batches.size()); ++i)
        {
          hits.assign(batches[i].size(), RayHit());
          caster.Intersect(batches[i].data(), hits.data(), batches[i].size());
        }
      }
    },
    repeat, cpu);
}

void Timing(const std::vector<std::string>& meshes, int threads, int repeat, double subset)
{
  std::printf("Reference points (%d rays/face + 1 visibility ray) and VSIs (m = %d) on %d "
              "threads, best of %d\n\n",
    ReferencePointParameters().numberOfRays, VolumetricShapeImageParameters().numberOfDirections,
    threads, repeat);
  std::printf("Times in seconds, wall (process CPU); rays/s from the wall time. \"bare\": the "
              "same ray batches through RayCaster::Intersect alone. Efficiency: bare CPU / our "
              "CPU per stage (reference points: with the smoothing and the visibility ray; cone "
              "loop: the same stage without them, i.e. the ray-casting loop over the faces and "
              "the diameters). Graph: the four edge-weight terms (geodesic, angular, VSI, SDF "
              "not used), normalised and blended with the segmentation preset, and the Boost CSR "
              "graph; Dijkstra: one single-source run from face 0 on it. Peak MB: the process's "
              "maximum resident set so far (meshes are listed smallest first, so it is the "
              "largest mesh's).%s\n\n",
    subset > 0 ? " Subset VSIs: one ray-cast point per grid cell of SubsetCellSize x the "
                 "bounding-box diagonal, the others interpolated; error: mean |l_subset - l| / "
                 "mean l over the interpolated points' reaches" : "");
  std::printf("| mesh | faces | BVH | reference points | bare cone rays | VSIs | bare VSI rays | "
              "ref rays/s | VSI rays/s | efficiency ref / cone loop / VSI | total | missed cone "
              "rays | missing reaches | graph | one Dijkstra | peak MB |%s\n",
    subset > 0 ? " subset VSIs | cast | subset error |" : "");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|%s\n",
    subset > 0 ? "---|---|---|" : "");
  for (const std::string& name : meshes)
  {
    Scene s;
    const double setup = Seconds([&] { s = Load(MeshPath(name)); }, 1);
    Scene timed;
    const double bvh = Seconds([&] { timed.caster = CreateEmbreeRayCaster(s.mesh, gEmbree); }, 1);
    (void)setup;
    const int faces = s.mesh.NumberOfFaces();
    ReferencePointParameters rp;
    rp.numberOfThreads = threads;
    ReferencePoints refs;
    double refCpu = 0.0, vsiCpu = 0.0;
    const double refTime =
      Seconds([&] { refs = ComputeReferencePoints(s.mesh, s.geometry, s.graph, *s.caster, rp); },
        repeat, &refCpu);
    ReferencePointParameters loopOnly = rp;
    loopOnly.smoothingIterations = 0;
    loopOnly.keepVisible = false;
    double loopCpu = 0.0;
    Seconds([&] { ComputeReferencePoints(s.mesh, s.geometry, s.graph, *s.caster, loopOnly); },
      repeat, &loopCpu);
    VolumetricShapeImageParameters vp;
    vp.numberOfThreads = threads;
    VolumetricShapeImages vsi;
    const double vsiTime =
      Seconds([&] { vsi = ComputeVolumetricShapeImages(s.mesh, refs.points, *s.caster, vp); },
        repeat, &vsiCpu);
    long long coneRays = 0, vsiRays = 0;
    double bareConeCpu = 0.0, bareVsiCpu = 0.0;
    const double bareCone = BareSeconds(
      *s.caster, ConeBatches(s, rp.numberOfRays), threads, repeat, &coneRays, &bareConeCpu);
    const double bareVsi = BareSeconds(*s.caster, VsiBatches(refs.points, vp.numberOfDirections),
      threads, repeat, &vsiRays, &bareVsiCpu);
    const double refRays = double(coneRays + faces);
    std::printf(
      "| %s | %d | %.3f | %.3f (%.3f) | %.3f (%.3f) | %.3f (%.3f) | %.3f (%.3f) | %.2fM | "
      "%.2fM | %.0f %% / %.0f %% / %.0f %% | %.3f (%.3f) | %.2f %% | %.2f %% |",
      BaseName(name).c_str(), faces, bvh, refTime, refCpu, bareCone, bareConeCpu, vsiTime, vsiCpu,
      bareVsi, bareVsiCpu, refRays / refTime * 1e-6, vsiRays / vsiTime * 1e-6,
      100.0 * bareConeCpu / refCpu, 100.0 * bareConeCpu / loopCpu, 100.0 * bareVsiCpu / vsiCpu,
      refTime + vsiTime, refCpu + vsiCpu,
      100.0 * refs.missedRays.sum() / double(coneRays),
      100.0 * vsi.numberOfMissingReaches / double(vsi.reaches.size()));
    Eigen::VectorXd blended;
    const double graphTime = Seconds(
      [&]
      {
        EdgeWeightSet terms = SurfaceEdgeWeights(s.mesh, s.geometry, s.graph);
        terms.vsi = NormalizeWeights(VsiWeights(vsi.reaches, s.graph, VsiWeightParameters()));
        blended = BlendEdgeWeights(terms, MetricWeights::Preset("segmentation"));
        const ShortestPaths built(s.graph, blended);
      },
      repeat);
    const ShortestPaths paths(s.graph, blended);
    const double dijkstra = Seconds([&] { paths.Distances({ 0 }); }, repeat);
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    std::printf(" %.3f | %.4f | %ld |", graphTime, dijkstra, usage.ru_maxrss / 1024);
    if (subset > 0)
    {
      VolumetricShapeImageParameters sp = vp;
      sp.subsetCellSize = subset;
      VolumetricShapeImages sparse;
      double cpu = 0.0;
      const double t =
        Seconds([&] { sparse = ComputeVolumetricShapeImages(s.mesh, refs.points, *s.caster, sp); },
          repeat, &cpu);
      const long long cast = std::count(sparse.rayCast.begin(), sparse.rayCast.end(), 1);
      double error = 0.0, total = 0.0;
      for (int f = 0; f < faces; ++f)
      {
        if (sparse.rayCast[f])
          continue;
        for (int k = 0; k < vsi.reaches.cols(); ++k)
        {
          const float a = vsi.reaches(f, k), b = sparse.reaches(f, k);
          if (!std::isnan(a) && !std::isnan(b))
          {
            error += std::abs(double(b) - a);
            total += a;
          }
        }
      }
      std::printf(" %.3f (%.3f) | %lld | %.1f %% |", t, cpu, cast, total > 0 ? 100.0 * error / total : 0.0);
    }
    std::printf("\n");
    std::fflush(stdout);
  }
}

void Sensitivity(const std::vector<std::string>& meshes, int threads)
{
  std::printf("Shape diameter vs. rays per face (reference: 121 rays): median and 90th percentile "
              "of |d - d_121| / d_121 over faces, and the cone-stage time\n\n");
  std::printf("| mesh | faces | rays | median rel. change | p90 rel. change | ref-point s |\n");
  std::printf("|---|---|---|---|---|---|\n");
  for (const std::string& name : meshes)
  {
    const Scene s = Load(MeshPath(name));
    ReferencePointParameters p;
    p.numberOfThreads = threads;
    p.numberOfRays = 121;
    const ReferencePoints reference =
      ComputeReferencePoints(s.mesh, s.geometry, s.graph, *s.caster, p);
    for (const int rays : { 7, 19, 31, 61 })
    {
      p.numberOfRays = rays;
      ReferencePoints r;
      const double t =
        Seconds([&] { r = ComputeReferencePoints(s.mesh, s.geometry, s.graph, *s.caster, p); }, 1);
      std::vector<double> change;
      for (int f = 0; f < s.mesh.NumberOfFaces(); ++f)
      {
        if (reference.diameters[f] > 0)
        {
          change.push_back(
            std::abs(r.diameters[f] - reference.diameters[f]) / reference.diameters[f]);
        }
      }
      std::sort(change.begin(), change.end());
      std::printf("| %s | %d | %d | %.4f | %.4f | %.3f |\n", BaseName(name).c_str(),
        s.mesh.NumberOfFaces(), rays, change[change.size() / 2], change[change.size() * 9 / 10], t);
      std::fflush(stdout);
    }
  }
}

/// ROC AUC: probability that a boundary edge outweighs an interior edge (ties count 1/2).
double Auc(const Eigen::VectorXd& w, const std::vector<char>& boundary)
{
  std::vector<std::pair<double, char>> all;
  for (int e = 0; e < w.size(); ++e)
  {
    all.emplace_back(w[e], boundary[e]);
  }
  std::sort(all.begin(), all.end());
  double rankSum = 0.0;
  long long positives = 0, negatives = 0;
  for (std::size_t i = 0; i < all.size();)
  {
    std::size_t j = i;
    while (j < all.size() && all[j].first == all[i].first)
    {
      ++j;
    }
    const double rank = 0.5 * (i + j - 1) + 1.0;
    for (std::size_t k = i; k < j; ++k)
    {
      if (all[k].second)
      {
        rankSum += rank;
        ++positives;
      }
      else
      {
        ++negatives;
      }
    }
    i = j;
  }
  if (positives == 0 || negatives == 0)
  {
    return 0.5;
  }
  return (rankSum - 0.5 * positives * (positives + 1)) / (double(positives) * negatives);
}

double MeanRatio(const Eigen::VectorXd& w, const std::vector<char>& boundary)
{
  double in = 0.0, out = 0.0;
  long long nIn = 0, nOut = 0;
  for (int e = 0; e < w.size(); ++e)
  {
    (boundary[e] ? out : in) += w[e];
    (boundary[e] ? nOut : nIn) += 1;
  }
  return (out / std::max(1LL, nOut)) / std::max(1e-300, in / std::max(1LL, nIn));
}

void Contrast(const std::vector<std::string>& meshes, int threads)
{
  std::printf("Part-boundary contrast against the first human segmentation: ROC AUC / mean "
              "ratio (boundary edges vs. edges inside segments)\n\n");
  struct Setting
  {
    const char* name;
    int iterations;
    VsiGaussianFit fit;
    bool plain;
    int knn = 8;
    int rays = 31;
    double radius = 0.0;
    double subset = 0.0;
  };
  const char* only = std::getenv("BENCH_CONTRAST_SET");
  std::vector<Setting> settings;
  if (only && std::string(only) == "g")
  {
    settings = { { "defaults", 20, VsiGaussianFit::PerEdge, false, 0 },
      { "subset 0.005", 20, VsiGaussianFit::PerEdge, false, 0, 31, 0.0, 0.005 },
      { "subset 0.01", 20, VsiGaussianFit::PerEdge, false, 0, 31, 0.0, 0.01 },
      { "subset 0.02", 20, VsiGaussianFit::PerEdge, false, 0, 31, 0.0, 0.02 } };
  }
  else if (only && std::string(only) == "e")
  {
    settings = { { "VSI it40 k0", 40, VsiGaussianFit::PerEdge, false, 0 },
      { "VSI it80 k0", 80, VsiGaussianFit::PerEdge, false, 0 } };
  }
  else if (only && std::string(only) == "f")
  {
    settings = { { "VSI it3 k8", 3, VsiGaussianFit::PerEdge, false, 8 },
      { "VSI it10 k0", 10, VsiGaussianFit::PerEdge, false, 0 },
      { "VSI it20 k0", 20, VsiGaussianFit::PerEdge, false, 0 },
      { "VSI it20 k0 global", 20, VsiGaussianFit::Global, false, 0 },
      { "VSI it20 k0 unweighted", 20, VsiGaussianFit::None, false, 0 } };
  }
  else if (only && std::string(only) == "d")
  {
    settings = { { "VSI it10 k8 r0.1", 10, VsiGaussianFit::PerEdge, false, 8, 31, 0.1 },
      { "VSI it10 k8 r0.25", 10, VsiGaussianFit::PerEdge, false, 8, 31, 0.25 },
      { "VSI it10 k0 19 rays", 10, VsiGaussianFit::PerEdge, false, 0, 19 },
      { "VSI it20 k0", 20, VsiGaussianFit::PerEdge, false, 0 },
      { "VSI it5 k0", 5, VsiGaussianFit::PerEdge, false, 0 } };
  }
  else if (only && std::string(only) == "c")
  {
    settings = { { "VSI it10 k0", 10, VsiGaussianFit::PerEdge, false, 0 },
      { "VSI it10 k16", 10, VsiGaussianFit::PerEdge, false, 16 },
      { "VSI it10 19 rays", 10, VsiGaussianFit::PerEdge, false, 8, 19 },
      { "VSI it10 61 rays", 10, VsiGaussianFit::PerEdge, false, 8, 61 } };
  }
  else if (only && std::string(only) == "b")
  {
    settings = { { "VSI it5 per-edge", 5, VsiGaussianFit::PerEdge, false },
      { "VSI it10 per-edge", 10, VsiGaussianFit::PerEdge, false },
      { "VSI it20 per-edge", 20, VsiGaussianFit::PerEdge, false },
      { "VSI it10 global", 10, VsiGaussianFit::Global, false },
      { "VSI it10 unweighted", 10, VsiGaussianFit::None, false } };
  }
  else
  {
    settings = { { "VSI it0 per-edge", 0, VsiGaussianFit::PerEdge, false },
      { "VSI it3 per-edge", 3, VsiGaussianFit::PerEdge, false },
      { "VSI it5 per-edge", 5, VsiGaussianFit::PerEdge, false },
      { "VSI it10 per-edge", 10, VsiGaussianFit::PerEdge, false },
      { "VSI it3 global", 3, VsiGaussianFit::Global, false },
      { "VSI it3 no-cut", 3, VsiGaussianFit::PerEdge, true } };
  }
  std::printf("| mesh | faces | angular | SDF |");
  for (const auto& s : settings)
  {
    std::printf(" %s |", s.name);
  }
  std::printf("\n|---|---|---|---|");
  for (std::size_t i = 0; i < settings.size(); ++i)
  {
    std::printf("---|");
  }
  std::printf("\n");
  std::vector<double> sums(settings.size() + 2, 0.0);
  int count = 0;
  for (const std::string& name : meshes)
  {
    const Scene s = Load(MeshPath(name));
    std::vector<int> labels;
    try
    {
      const std::string base = BaseName(name);
      labels =
        ReadSegFile(PsbDir() + "/seg/" + base + "/" + base + "_0.seg", s.mesh.NumberOfFaces());
    }
    catch (const std::exception& e)
    {
      std::printf("| %s | skipped: %s |\n", name.c_str(), e.what());
      continue;
    }
    std::vector<char> boundary(s.graph.NumberOfEdges());
    for (int e = 0; e < s.graph.NumberOfEdges(); ++e)
    {
      boundary[e] = labels[s.graph.edges[e][0]] != labels[s.graph.edges[e][1]];
    }
    std::printf("| %s | %d |", BaseName(name).c_str(), s.mesh.NumberOfFaces());
    const Eigen::VectorXd angular = AngularWeights(s.geometry, s.graph);
    std::printf(" %.3f / %.1f |", Auc(angular, boundary), MeanRatio(angular, boundary));
    sums[0] += Auc(angular, boundary);
    ReferencePointParameters rp;
    rp.numberOfThreads = threads;
    const ReferencePoints base = ComputeReferencePoints(s.mesh, s.geometry, s.graph, *s.caster, rp);
    const Eigen::VectorXd sdf = SdfWeights(base.diameters, s.graph);
    std::printf(" %.3f / %.1f |", Auc(sdf, boundary), MeanRatio(sdf, boundary));
    sums[1] += Auc(sdf, boundary);
    for (std::size_t i = 0; i < settings.size(); ++i)
    {
      rp.smoothingIterations = settings[i].iterations;
      rp.euclideanNeighbours = settings[i].knn;
      rp.numberOfRays = settings[i].rays;
      rp.euclideanRadius = settings[i].radius;
      const ReferencePoints refs =
        ComputeReferencePoints(s.mesh, s.geometry, s.graph, *s.caster, rp);
      VolumetricShapeImageParameters vp;
      vp.numberOfThreads = threads;
      vp.subsetCellSize = settings[i].subset;
      const VolumetricShapeImages vsi =
        ComputeVolumetricShapeImages(s.mesh, refs.points, *s.caster, vp);
      VsiWeightTuning wp;
      wp.numberOfThreads = threads;
      wp.fit = settings[i].fit;
      if (settings[i].plain)
      {
        wp.outlierDeviations = std::numeric_limits<double>::infinity();
      }
      const Eigen::VectorXd w = VsiWeights(vsi.reaches, s.graph, wp);
      const double auc = Auc(w, boundary);
      sums[i + 2] += auc;
      std::printf(" %.3f / %.1f |", auc, MeanRatio(w, boundary));
      std::fflush(stdout);
    }
    std::printf("\n");
    ++count;
  }
  if (count > 0)
  {
    std::printf("| mean AUC | |");
    for (const double s : sums)
    {
      std::printf(" %.3f |", s / count);
    }
    std::printf("\n");
  }
}

} // namespace

int main(int argc, char** argv)
{
  int threads = omp_get_max_threads();
  int repeat = 3;
  double subset = 0.0;
  bool sensitivity = false, contrast = false;
  std::vector<std::string> meshes;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--threads" && i + 1 < argc)
    {
      threads = std::atoi(argv[++i]);
    }
    else if (a == "--repeat" && i + 1 < argc)
    {
      repeat = std::max(1, std::atoi(argv[++i]));
    }
    else if (a == "--subset" && i + 1 < argc)
    {
      subset = std::atof(argv[++i]);
    }
    else if (a == "--embree-mode" && i + 1 < argc)
    {
      const std::string m = argv[++i];
      gEmbree.mode = m == "packet4" ? EmbreeQueryMode::Packet4
        : m == "packet8"            ? EmbreeQueryMode::Packet8
        : m == "packet16"           ? EmbreeQueryMode::Packet16
        : m == "stream"             ? EmbreeQueryMode::Stream
                                    : EmbreeQueryMode::Single;
    }
    else if (a == "--sensitivity")
    {
      sensitivity = true;
    }
    else if (a == "--contrast")
    {
      contrast = true;
    }
    else
    {
      meshes.push_back(a);
    }
  }
  try
  {
    if (contrast)
    {
      if (meshes.empty())
      {
        meshes = { "1", "21", "81", "121", "181", "201", "281", "381" };
      }
      Contrast(meshes, threads);
      return 0;
    }
    if (meshes.empty())
    {
      meshes = { "281", "284" };
    }
    if (sensitivity)
    {
      Sensitivity(meshes, threads);
      return 0;
    }
    Timing(meshes, threads, repeat, subset);
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "BenchMetric: %s\n", e.what());
    return 1;
  }
  return 0;
}
