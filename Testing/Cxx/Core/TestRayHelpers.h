// Ray-casting helpers shared by the core and VTK ray-caster tests and the tests that need a
// reference backend: ray construction, face centroids / normals, random directions, a
// brute-force (Möller–Trumbore in double precision over every triangle) hit, a brute-force
// RayCaster, a failing RayCaster, and batched casting on several OpenMP threads.
#pragma once

#include "Mesh.h"
#include "RayCaster.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace partaware
{
namespace test
{

/// A ray from `origin` along `direction` (normalised, then rounded to float like every cast
/// direction).
inline Ray MakeRay(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
  int ignoreFace = -1, double tNear = 0.0, double tFar = std::numeric_limits<double>::infinity())
{
  const Eigen::Vector3d d = direction.normalized();
  Ray r;
  for (int k = 0; k < 3; ++k)
  {
    r.origin[k] = origin[k];
    r.direction[k] = static_cast<float>(d[k]);
  }
  r.ignoreFace = ignoreFace;
  r.tNear = tNear;
  r.tFar = tFar;
  return r;
}

inline Eigen::Vector3d Centroid(const TriangleMesh& m, int f)
{
  return (Eigen::Vector3d(m.vertices.row(m.faces(f, 0))) +
           Eigen::Vector3d(m.vertices.row(m.faces(f, 1))) +
           Eigen::Vector3d(m.vertices.row(m.faces(f, 2)))) /
    3.0;
}

/// Unit normal of face f (counter-clockwise orientation).
inline Eigen::Vector3d Normal(const TriangleMesh& m, int f)
{
  const Eigen::Vector3d a = m.vertices.row(m.faces(f, 0)), b = m.vertices.row(m.faces(f, 1)),
                        c = m.vertices.row(m.faces(f, 2));
  return (b - a).cross(c - a).normalized();
}

/// A uniformly distributed unit vector.
inline Eigen::Vector3d RandomUnit(std::mt19937& rng)
{
  std::normal_distribution<double> g;
  Eigen::Vector3d v;
  do
  {
    v = Eigen::Vector3d(g(rng), g(rng), g(rng));
  } while (v.norm() < 1e-6);
  return v.normalized();
}

/// Möller–Trumbore in double: parameter t of the hit of the ray with triangle f, or +inf when
/// the ray's line misses the triangle (or is parallel to it).
inline double TriangleHit(const TriangleMesh& m, int f, const Ray& ray)
{
  using Vec = Eigen::Vector3d;
  const Vec o(ray.origin[0], ray.origin[1], ray.origin[2]);
  const Vec d(ray.direction[0], ray.direction[1], ray.direction[2]);
  const Vec a = m.vertices.row(m.faces(f, 0)), b = m.vertices.row(m.faces(f, 1)),
            c = m.vertices.row(m.faces(f, 2));
  const Vec e1 = b - a, e2 = c - a, p = d.cross(e2);
  const double det = e1.dot(p);
  if (std::abs(det) < 1e-300)
  {
    return std::numeric_limits<double>::infinity();
  }
  const Vec s = o - a;
  const double u = s.dot(p) / det;
  const Vec q = s.cross(e1);
  const double v = d.dot(q) / det;
  if (!(u >= 0.0 && v >= 0.0 && u + v <= 1.0))
  {
    return std::numeric_limits<double>::infinity();
  }
  return e2.dot(q) / det;
}

/// n . d / |d| for the unit normal n of face f and the ray's direction d.
inline double Cosine(const TriangleMesh& m, int f, const Ray& ray)
{
  const Eigen::Vector3d d(ray.direction[0], ray.direction[1], ray.direction[2]);
  return Normal(m, f).dot(d) / d.norm();
}

/// Nearest hit over all triangles in [tNear, tFar], skipping ignoreFace (the first face wins
/// a tie).
inline RayHit BruteForce(const TriangleMesh& m, const Ray& ray)
{
  double best = std::numeric_limits<double>::infinity();
  int face = -1;
  for (int f = 0; f < m.NumberOfFaces(); ++f)
  {
    if (f == ray.ignoreFace)
    {
      continue;
    }
    const double t = TriangleHit(m, f, ray);
    if (t >= ray.tNear && t <= ray.tFar && t < best)
    {
      best = t;
      face = f;
    }
  }
  RayHit h;
  h.face = face;
  h.distance = face < 0 ? std::numeric_limits<double>::infinity() : best;
  h.cosine = face < 0 ? 0.0f : static_cast<float>(Cosine(m, face, ray));
  return h;
}

/// Reference backend: every ray against every triangle (TriangleHit); of equally distant
/// faces the last one wins.
class BruteForceCaster final : public RayCaster
{
public:
  explicit BruteForceCaster(const TriangleMesh& mesh)
    : Mesh(mesh)
  {
  }
  void Intersect(const Ray* rays, RayHit* hits, std::size_t count) const override
  {
    for (std::size_t r = 0; r < count; ++r)
    {
      double best = rays[r].tFar;
      int face = -1;
      for (int f = 0; f < Mesh.NumberOfFaces(); ++f)
      {
        if (f == rays[r].ignoreFace)
        {
          continue;
        }
        const double t = TriangleHit(Mesh, f, rays[r]);
        if (std::isfinite(t) && t >= rays[r].tNear && t <= best)
        {
          best = t;
          face = f;
        }
      }
      hits[r].face = face;
      hits[r].distance = face >= 0 ? best : std::numeric_limits<double>::infinity();
      hits[r].cosine = face >= 0 ? static_cast<float>(Cosine(Mesh, face, rays[r])) : 0.0f;
    }
  }
  std::string Name() const override { return "brute-force"; }

private:
  const TriangleMesh& Mesh;
};

/// A backend that fails: its exception must reach the caller (not terminate in OpenMP).
class FailingCaster final : public RayCaster
{
public:
  void Intersect(const Ray*, RayHit*, std::size_t) const override
  {
    throw std::runtime_error("backend failure");
  }
  std::string Name() const override { return "failing"; }
};

/// Embree when the core has it, else the brute-force caster.
inline std::unique_ptr<RayCaster> MakeCaster(const TriangleMesh& mesh)
{
  if (auto caster = CreateRayCaster("embree", mesh))
  {
    return caster;
  }
  return std::make_unique<BruteForceCaster>(mesh);
}

/// Casts all rays on `threads` OpenMP threads, in batches of `batch` rays, with Intersect() or,
/// when `coherent`, with IntersectCoherent() for interior or surface origins (alternately by
/// batch) and each batch one run.
inline std::vector<RayHit> CastAll(const RayCaster& caster, const std::vector<Ray>& rays,
  int threads, long batch, bool coherent = false)
{
  std::vector<RayHit> hits(rays.size());
  const long batches = (static_cast<long>(rays.size()) + batch - 1) / batch;
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
  for (long b = 0; b < batches; ++b)
  {
    const long begin = b * batch;
    const long n = std::min(batch, static_cast<long>(rays.size()) - begin);
    if (coherent)
    {
      caster.IntersectCoherent(rays.data() + begin, hits.data() + begin,
        static_cast<std::size_t>(n), static_cast<std::size_t>(n),
        b % 2 ? RayOrigins::Surface : RayOrigins::Interior);
    }
    else
    {
      caster.Intersect(rays.data() + begin, hits.data() + begin, static_cast<std::size_t>(n));
    }
  }
  return hits;
}

} // namespace test
} // namespace partaware
