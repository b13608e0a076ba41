// PartAware core: shape diameter and reference points (paper §4.2).
#include "ReferencePoints.h"

#include "KdTree.h"
#include "Parallel.h"

#include <omp.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <numeric>
#include <queue>
#include <stdexcept>
#include <string>
#include <utility>

namespace partaware
{
namespace
{

constexpr double kPi = 3.14159265358979323846;

/// Faces per unit of parallel work: 64 faces x 31 rays = ~2000 rays per Intersect() call, large
/// enough for the backend to batch and small enough to balance two threads.
constexpr int kFacesPerChunk = 64;

using internal::ParallelChunks;
using internal::ThreadCount;

void CheckParameters(const ReferencePointParameters& p)
{
  auto fail = [](const std::string& what)
  { throw std::invalid_argument("ComputeReferencePoints: " + what); };
  if (!(p.coneOpeningAngleDegrees > 0.0 && p.coneOpeningAngleDegrees < 180.0))
  {
    fail("coneOpeningAngleDegrees must lie in (0, 180), got " +
      std::to_string(p.coneOpeningAngleDegrees));
  }
  if (p.numberOfRays < 1)
  {
    fail("numberOfRays must be >= 1, got " + std::to_string(p.numberOfRays));
  }
  if (p.smoothingIterations < 0)
  {
    fail("smoothingIterations must be >= 0, got " + std::to_string(p.smoothingIterations));
  }
  if (!(p.smoothingWeight >= 0.0 && p.smoothingWeight <= 1.0))
  {
    fail("smoothingWeight must lie in [0, 1], got " + std::to_string(p.smoothingWeight));
  }
  if (p.euclideanNeighbours < 0)
  {
    fail("euclideanNeighbours must be >= 0, got " + std::to_string(p.euclideanNeighbours));
  }
  if (!(p.euclideanRadius >= 0.0) || !std::isfinite(p.euclideanRadius))
  {
    fail("euclideanRadius must be finite and >= 0, got " + std::to_string(p.euclideanRadius));
  }
  if (!(p.relativeRayOffset > 0.0 && p.relativeRayOffset < 0.1))
  {
    fail("relativeRayOffset must lie in (0, 0.1), got " + std::to_string(p.relativeRayOffset));
  }
  if (p.numberOfThreads < 0)
  {
    fail("numberOfThreads must be >= 0, got " + std::to_string(p.numberOfThreads));
  }
}


// ---- steps of ComputeReferencePoints -----------------------------------------------------------

/// Fills the diameters of faces without a valid hit: in rounds, each such face adjacent to
/// faces that have a diameter takes the median of those (values of the previous round only,
/// so the result does not depend on the face order). Returns the faces still without one.
std::vector<std::uint8_t> FillMissingDiameters(
  const DualGraph& graph, const std::vector<std::uint8_t>& missed, Eigen::VectorXd& diameters)
{
  std::vector<std::uint8_t> unknown = missed;
  std::vector<int> pending;
  for (int f = 0; f < graph.numberOfFaces; ++f)
  {
    if (unknown[f])
    {
      pending.push_back(f);
    }
  }
  std::vector<double> values;
  std::vector<std::pair<int, double>> filled;
  while (!pending.empty())
  {
    filled.clear();
    for (const int f : pending)
    {
      values.clear();
      for (int a = graph.offsets[f]; a < graph.offsets[f + 1]; ++a)
      {
        const int g = graph.Opposite(graph.adjacentEdges[a], f);
        if (!unknown[g])
        {
          values.push_back(diameters[g]);
        }
      }
      if (!values.empty())
      {
        std::sort(values.begin(), values.end());
        const std::size_t n = values.size();
        const double median =
          n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
        filled.emplace_back(f, median);
      }
    }
    if (filled.empty())
    {
      break;
    }
    for (const auto& fv : filled)
    {
      diameters[fv.first] = fv.second;
      unknown[fv.first] = 0;
    }
    pending.erase(
      std::remove_if(pending.begin(), pending.end(), [&](int f) { return !unknown[f]; }),
      pending.end());
  }
  return unknown;
}

/// CSR neighbourhood used for smoothing: dual-graph neighbours plus the k nearest raw points,
/// without duplicates, faces in `excluded` neither smoothed nor used as neighbours.
void SmoothingGraph(const DualGraph& graph, const Points& rawPoints,
  const Eigen::VectorXd& diameters, const std::vector<std::uint8_t>& excluded, int k, double radius,
  int threads, std::vector<int>& offsets, std::vector<int>& neighbours)
{
  const int faces = graph.numberOfFaces;
  std::vector<int> used;
  for (int f = 0; f < faces; ++f)
  {
    if (!excluded[f])
    {
      used.push_back(f);
    }
  }
  // kNN over the included points only (indices into `used`).
  Points subset(used.size(), 3);
  for (std::size_t i = 0; i < used.size(); ++i)
  {
    subset.row(i) = rawPoints.row(used[i]);
  }
  Eigen::Matrix<int, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> knn;
  if (k > 0 && !used.empty())
  {
    knn = NearestNeighbours(subset, subset, k, true, threads);
  }
  std::vector<std::vector<int>> lists(faces);
#pragma omp parallel for schedule(static) num_threads(threads)
  for (int i = 0; i < static_cast<int>(used.size()); ++i)
  {
    const int f = used[i];
    std::vector<int>& list = lists[f];
    for (int a = graph.offsets[f]; a < graph.offsets[f + 1]; ++a)
    {
      const int g = graph.Opposite(graph.adjacentEdges[a], f);
      if (!excluded[g])
      {
        list.push_back(g);
      }
    }
    const double limit = radius * diameters[f];
    for (int j = 0; j < knn.cols(); ++j)
    {
      if (knn(i, j) >= 0 &&
        (radius <= 0.0 || (rawPoints.row(used[knn(i, j)]) - rawPoints.row(f)).norm() <= limit))
      {
        list.push_back(used[knn(i, j)]);
      }
    }
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  offsets.assign(faces + 1, 0);
  for (int f = 0; f < faces; ++f)
  {
    offsets[f + 1] = offsets[f] + static_cast<int>(lists[f].size());
  }
  neighbours.resize(offsets[faces]);
  for (int f = 0; f < faces; ++f)
  {
    std::copy(lists[f].begin(), lists[f].end(), neighbours.begin() + offsets[f]);
  }
}

} // namespace

void TangentFrame(const Eigen::Vector3d& n, Eigen::Vector3d& b1, Eigen::Vector3d& b2)
{
  const double sign = std::copysign(1.0, n.z());
  const double a = -1.0 / (sign + n.z());
  const double b = n.x() * n.y() * a;
  b1 = Eigen::Vector3d(1.0 + sign * n.x() * n.x() * a, sign * b, -sign * n.x());
  b2 = Eigen::Vector3d(b, sign + n.y() * n.y() * a, -n.y());
}

Points ConeDirections(int numberOfRays, double coneOpeningAngleDegrees)
{
  if (numberOfRays < 1)
  {
    throw std::invalid_argument("ConeDirections: numberOfRays must be >= 1");
  }
  if (!(coneOpeningAngleDegrees > 0.0 && coneOpeningAngleDegrees < 180.0))
  {
    throw std::invalid_argument("ConeDirections: the opening angle must lie in (0, 180)");
  }
  Points directions(numberOfRays, 3);
  directions.row(0) << 0.0, 0.0, 1.0;
  const int ringRays = numberOfRays - 1;
  if (ringRays == 0)
  {
    return directions;
  }
  int rings = 1;
  while (3 * rings * (rings + 1) < ringRays)
  {
    ++rings;
  }
  // Share ringRays among rings in proportion to j (largest remainder, ties to the outer ring).
  const double total = 0.5 * rings * (rings + 1);
  std::vector<int> counts(rings);
  std::vector<std::pair<double, int>> remainders;
  int assigned = 0;
  for (int j = 1; j <= rings; ++j)
  {
    const double exact = ringRays * j / total;
    counts[j - 1] = static_cast<int>(std::floor(exact));
    assigned += counts[j - 1];
    remainders.emplace_back(-(exact - counts[j - 1]), -j);
  }
  std::sort(remainders.begin(), remainders.end());
  for (int i = 0; assigned < ringRays; ++i, ++assigned)
  {
    ++counts[-remainders[i % rings].second - 1];
  }
  const double halfAngle = 0.5 * coneOpeningAngleDegrees * kPi / 180.0;
  int row = 1;
  double phase = 0.0;
  for (int j = 1; j <= rings; ++j)
  {
    const double theta = halfAngle * j / rings;
    const int n = counts[j - 1];
    for (int i = 0; i < n; ++i)
    {
      const double phi = phase + 2.0 * kPi * i / n;
      directions.row(row++) << std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
        std::cos(theta);
    }
    if (n > 0)
    {
      phase += kPi / n; // stagger the next ring by half a step of this one
    }
  }
  return directions;
}

Eigen::Matrix<int, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> NearestNeighbours(
  const Points& data, const Points& queries, int k, bool skipSameIndex, int numberOfThreads)
{
  if (k < 0)
  {
    throw std::invalid_argument("NearestNeighbours: k must be >= 0");
  }
  if (numberOfThreads < 0)
  {
    throw std::invalid_argument("NearestNeighbours: numberOfThreads must be >= 0");
  }
  Eigen::Matrix<int, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> result(queries.rows(), k);
  result.setConstant(-1);
  if (k == 0 || data.rows() == 0)
  {
    return result;
  }
  const KdTree<3> tree(data);
  const int threads = ThreadCount(numberOfThreads);
  const bool sameRows = queries.rows() == data.rows();
#pragma omp parallel num_threads(threads)
  {
    std::vector<std::pair<double, int>> best;
    best.reserve(k + 1);
#pragma omp for schedule(static)
    for (int i = 0; i < static_cast<int>(queries.rows()); ++i)
    {
      // With queries == data (same row count), visiting them in tree order keeps consecutive
      // queries close in space; each result row depends on its query only.
      const int q = sameRows ? tree.TreeOrder()[i] : i;
      tree.Query(queries.row(q).transpose(), k, skipSameIndex ? q : -1, best);
      for (std::size_t j = 0; j < best.size(); ++j)
      {
        result(q, static_cast<int>(j)) = best[j].second;
      }
    }
  }
  return result;
}

ReferencePoints ComputeReferencePoints(const TriangleMesh& mesh, const FaceGeometry& geometry,
  const DualGraph& graph, const RayCaster& caster, const ReferencePointParameters& parameters,
  const ProgressCallback& progress)
{
  CheckParameters(parameters);
  const std::string invalid = ValidateMesh(mesh);
  if (!invalid.empty())
  {
    throw std::invalid_argument("ComputeReferencePoints: invalid mesh: " + invalid);
  }
  const int faces = mesh.NumberOfFaces();
  if (geometry.centroids.rows() != faces || geometry.normals.rows() != faces)
  {
    throw std::invalid_argument(
      "ComputeReferencePoints: the face geometry does not match the mesh (#F = " +
      std::to_string(faces) + ")");
  }
  if (graph.numberOfFaces != faces || static_cast<int>(graph.offsets.size()) != faces + 1)
  {
    throw std::invalid_argument("ComputeReferencePoints: the dual graph does not match the mesh");
  }

  const int threads = ThreadCount(parameters.numberOfThreads);
  const Points cone = ConeDirections(parameters.numberOfRays, parameters.coneOpeningAngleDegrees);
  const int raysPerFace = static_cast<int>(cone.rows());
  const float tNear = static_cast<float>(parameters.relativeRayOffset * BoundingBoxDiagonal(mesh));

  ReferencePoints result;
  result.diameters = Eigen::VectorXd::Zero(faces);
  result.missedRays = Eigen::VectorXi::Constant(faces, raysPerFace);
  std::vector<std::uint8_t> missed(faces, 1);

  // 1. Shape diameter: rays from the centroid into the cone around -n (paper §4.2).
  //    Rays are ordered ray-major within a chunk (ray k of every face, then ray k+1), so
  //    consecutive rays start at neighbouring faces in nearly the same direction.
  const bool smooth = parameters.smoothingIterations > 0 && parameters.smoothingWeight > 0.0;
  const double castShare = parameters.keepVisible ? 0.85 : 0.95;
  ReportProgress(progress, 0.0);
  {
    ParallelChunks(faces, kFacesPerChunk, threads, progress, 0.0, castShare,
      [&](int begin, int end)
      {
        thread_local std::vector<Ray> rays;
        thread_local std::vector<RayHit> hits;
        thread_local std::vector<std::pair<int, int>> rayOf;             // (face, cone ray)
        thread_local std::vector<std::array<Eigen::Vector3d, 3>> frames; // (b1, b2, n)
        rays.clear();
        rayOf.clear();
        frames.resize(end - begin);
        for (int f = begin; f < end; ++f)
        {
          auto& frame = frames[f - begin];
          frame[2] = geometry.normals.row(f).transpose();
          TangentFrame(frame[2], frame[0], frame[1]);
        }
        for (int k = 0; k < raysPerFace; ++k)
        {
          for (int f = begin; f < end; ++f)
          {
            const auto& frame = frames[f - begin];
            if (frame[2].squaredNorm() < 0.25)
            {
              continue; // degenerate face: no direction to cast along
            }
            const Eigen::Vector3d d =
              cone(k, 0) * frame[0] + cone(k, 1) * frame[1] - cone(k, 2) * frame[2];
            Ray ray;
            for (int c = 0; c < 3; ++c)
            {
              ray.origin[c] = static_cast<float>(geometry.centroids(f, c));
              ray.direction[c] = static_cast<float>(d[c]);
            }
            ray.tNear = tNear;
            ray.ignoreFace = f;
            rays.push_back(ray);
            rayOf.emplace_back(f, k);
          }
        }
        hits.assign(rays.size(), RayHit());
        caster.Intersect(rays.data(), hits.data(), rays.size());
        for (std::size_t r = 0; r < rays.size(); ++r)
        {
          const int f = rayOf[r].first;
          const int k = rayOf[r].second;
          const RayHit& hit = hits[r];
          if (hit.face < 0 || hit.face >= faces || !std::isfinite(hit.distance))
          {
            continue;
          }
          const Ray& ray = rays[r];
          const double facing = ray.direction[0] * geometry.normals(hit.face, 0) +
            ray.direction[1] * geometry.normals(hit.face, 1) +
            ray.direction[2] * geometry.normals(hit.face, 2);
          if (!(facing > 0.0))
          {
            continue; // entered a face from outside: the ray did not run inside the shape
          }
          const double length = hit.distance / cone(k, 2);
          if (missed[f])
          {
            missed[f] = 0;
            result.diameters[f] = length;
          }
          else
          {
            result.diameters[f] = std::min(result.diameters[f], length);
          }
          --result.missedRays[f];
        }
      });
  }

  // 2. Faces without any valid ray: median of their neighbours (see ReferencePoints docs).
  result.allRaysMissed = missed;
  const std::vector<std::uint8_t> unknown = FillMissingDiameters(graph, missed, result.diameters);

  // 3. Raw reference points r_i = c_i - 0.5 d_i n_i.
  result.rawPoints = geometry.centroids -
    0.5 * (geometry.normals.array().colwise() * result.diameters.array()).matrix();

  // 4. Laplacian smoothing over dual-graph + Euclidean neighbours (Jacobi passes: every point
  //    moves from the previous pass's positions, so the face order does not matter).
  result.points = result.rawPoints;
  if (smooth)
  {
    std::vector<int> offsets, neighbours;
    SmoothingGraph(graph, result.rawPoints, result.diameters, unknown,
      parameters.euclideanNeighbours, parameters.euclideanRadius, threads, offsets, neighbours);
    Points next = result.points;
    const double lambda = parameters.smoothingWeight;
    // A pass costs ~#F * 4 multiply-adds: not worth a barrier per pass on small meshes.
    const bool parallelPasses = faces >= 200000;
    for (int iteration = 0; iteration < parameters.smoothingIterations; ++iteration)
    {
#pragma omp parallel for schedule(static) num_threads(threads) if (parallelPasses)
      for (int f = 0; f < faces; ++f)
      {
        const int count = offsets[f + 1] - offsets[f];
        if (count == 0)
        {
          next.row(f) = result.points.row(f);
          continue;
        }
        Eigen::RowVector3d mean = Eigen::RowVector3d::Zero();
        for (int a = offsets[f]; a < offsets[f + 1]; ++a)
        {
          mean += result.points.row(neighbours[a]);
        }
        mean /= count;
        next.row(f) = (1.0 - lambda) * result.points.row(f) + lambda * mean;
      }
      result.points.swap(next);
    }
  }
  ReportProgress(progress, castShare + 0.05);

  // 5. Visibility clamp: one ray from c_i towards r_i.
  if (parameters.keepVisible && smooth)
  {
    std::vector<std::uint8_t> clamped(faces, 0);
    ParallelChunks(faces, 4 * kFacesPerChunk, threads, progress, castShare + 0.05, 1.0,
      [&](int begin, int end)
      {
        thread_local std::vector<Ray> rays;
        thread_local std::vector<RayHit> hits;
        thread_local std::vector<int> rayFace;
        thread_local std::vector<double> rayLength;
        rays.clear();
        rayFace.clear();
        rayLength.clear();
        for (int f = begin; f < end; ++f)
        {
          if (unknown[f])
          {
            continue;
          }
          const Eigen::Vector3d c = geometry.centroids.row(f).transpose();
          const Eigen::Vector3d offset = result.points.row(f).transpose() - c;
          const double length = offset.norm();
          if (!(length > tNear))
          {
            continue;
          }
          const Eigen::Vector3d u = offset / length;
          if (u.dot(geometry.normals.row(f).transpose()) >= 0.0)
          {
            // r_i is on the outer side of face i: fall back to the raw point.
            result.points.row(f) = result.rawPoints.row(f);
            clamped[f] = 1;
            continue;
          }
          Ray ray;
          for (int c3 = 0; c3 < 3; ++c3)
          {
            ray.origin[c3] = static_cast<float>(c[c3]);
            ray.direction[c3] = static_cast<float>(u[c3]);
          }
          ray.tNear = tNear;
          ray.tFar = static_cast<float>(length);
          ray.ignoreFace = f;
          rays.push_back(ray);
          rayFace.push_back(f);
          rayLength.push_back(length);
        }
        hits.assign(rays.size(), RayHit());
        caster.Intersect(rays.data(), hits.data(), rays.size());
        for (std::size_t r = 0; r < rays.size(); ++r)
        {
          const RayHit& hit = hits[r];
          if (hit.face >= 0 && std::isfinite(hit.distance) && hit.distance < rayLength[r])
          {
            const int f = rayFace[r];
            const Eigen::Vector3d u(
              rays[r].direction[0], rays[r].direction[1], rays[r].direction[2]);
            result.points.row(f) =
              geometry.centroids.row(f) + 0.5 * hit.distance * u.normalized().transpose();
            clamped[f] = 1;
          }
        }
      });
    result.numberOfClampedPoints =
      static_cast<int>(std::count(clamped.begin(), clamped.end(), std::uint8_t(1)));
  }
  ReportProgress(progress, 1.0);
  return result;
}

} // namespace partaware
