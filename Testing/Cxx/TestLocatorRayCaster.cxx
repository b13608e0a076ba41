// Tests of partaware::LocatorRayCaster (the vtkStaticCellLocator backend): analytic hits, misses,
// ignoreFace, thread safety, a brute-force comparison, input validation, and its agreement with
// the Embree backend on a generated sphere and on PSB meshes (same face and distance within
// 1e-4 relative on >= 99.9% of the rays).
#include "PartAwareLocatorRayCaster.h"
#include "RayCaster.h"

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <gtest/gtest.h>

#include <omp.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{
using partaware::LocatorRayCaster;
using partaware::Ray;
using partaware::RayCaster;
using partaware::RayHit;
using partaware::TriangleMesh;
using Vec = Eigen::Vector3d;

constexpr float kInf = std::numeric_limits<float>::infinity();

TriangleMesh UnitCube()
{
  TriangleMesh m;
  m.vertices.resize(8, 3);
  for (int i = 0; i < 8; ++i)
  {
    m.vertices.row(i) << (i & 1), (i >> 1) & 1, (i >> 2) & 1;
  }
  m.faces.resize(12, 3);
  m.faces << 0, 2, 3, 0, 3, 1, 4, 5, 7, 4, 7, 6, 0, 1, 5, 0, 5, 4, 2, 6, 7, 2, 7, 3, 0, 4, 6, 0,
    6, 2, 1, 3, 7, 1, 7, 5;
  return m;
}

/// Icosahedron subdivided `levels` times, vertices on the unit sphere.
TriangleMesh Icosphere(int levels)
{
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec> v = { { -1, t, 0 }, { 1, t, 0 }, { -1, -t, 0 }, { 1, -t, 0 }, { 0, -1, t },
    { 0, 1, t }, { 0, -1, -t }, { 0, 1, -t }, { t, 0, -1 }, { t, 0, 1 }, { -t, 0, -1 },
    { -t, 0, 1 } };
  std::vector<std::array<int, 3>> f = { { 0, 11, 5 }, { 0, 5, 1 }, { 0, 1, 7 }, { 0, 7, 10 },
    { 0, 10, 11 }, { 1, 5, 9 }, { 5, 11, 4 }, { 11, 10, 2 }, { 10, 7, 6 }, { 7, 1, 8 },
    { 3, 9, 4 }, { 3, 4, 2 }, { 3, 2, 6 }, { 3, 6, 8 }, { 3, 8, 9 }, { 4, 9, 5 }, { 2, 4, 11 },
    { 6, 2, 10 }, { 8, 6, 7 }, { 9, 8, 1 } };
  for (Vec& p : v)
  {
    p.normalize();
  }
  for (int level = 0; level < levels; ++level)
  {
    std::map<std::pair<int, int>, int> midpoint;
    auto mid = [&](int a, int b) {
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      const auto it = midpoint.find(key);
      if (it != midpoint.end())
      {
        return it->second;
      }
      v.push_back((v[a] + v[b]).normalized());
      return midpoint[key] = static_cast<int>(v.size()) - 1;
    };
    std::vector<std::array<int, 3>> next;
    for (const auto& tri : f)
    {
      const int ab = mid(tri[0], tri[1]), bc = mid(tri[1], tri[2]), ca = mid(tri[2], tri[0]);
      next.push_back({ tri[0], ab, ca });
      next.push_back({ tri[1], bc, ab });
      next.push_back({ tri[2], ca, bc });
      next.push_back({ ab, bc, ca });
    }
    f.swap(next);
  }
  TriangleMesh m;
  m.vertices.resize(static_cast<int>(v.size()), 3);
  for (int i = 0; i < static_cast<int>(v.size()); ++i)
  {
    m.vertices.row(i) = v[i];
  }
  m.faces.resize(static_cast<int>(f.size()), 3);
  for (int i = 0; i < static_cast<int>(f.size()); ++i)
  {
    m.faces.row(i) << f[i][0], f[i][1], f[i][2];
  }
  return m;
}

/// Tiny OFF reader for the PSB files ("OFF", "V F E", vertices, "3 a b c" faces).
bool ReadOff(const std::string& path, TriangleMesh& mesh)
{
  std::ifstream in(path);
  std::string magic;
  long nv = 0, nf = 0, ne = 0;
  if (!(in >> magic >> nv >> nf >> ne) || magic != "OFF")
  {
    return false;
  }
  mesh.vertices.resize(nv, 3);
  for (long v = 0; v < nv; ++v)
  {
    in >> mesh.vertices(v, 0) >> mesh.vertices(v, 1) >> mesh.vertices(v, 2);
  }
  mesh.faces.resize(nf, 3);
  for (long f = 0; f < nf; ++f)
  {
    int n = 0;
    in >> n >> mesh.faces(f, 0) >> mesh.faces(f, 1) >> mesh.faces(f, 2);
    if (n != 3)
    {
      return false;
    }
  }
  return static_cast<bool>(in);
}

vtkSmartPointer<vtkPolyData> ToPolyData(const TriangleMesh& mesh)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(mesh.NumberOfVertices());
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
  {
    points->SetPoint(v, mesh.vertices(v, 0), mesh.vertices(v, 1), mesh.vertices(v, 2));
  }
  vtkNew<vtkCellArray> polys;
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    const vtkIdType ids[3] = { mesh.faces(f, 0), mesh.faces(f, 1), mesh.faces(f, 2) };
    polys->InsertNextCell(3, ids);
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetPolys(polys);
  return pd;
}

Ray MakeRay(const Vec& origin, const Vec& direction, int ignoreFace = -1, float tNear = 0.0f,
  float tFar = kInf)
{
  const Vec d = direction.normalized();
  Ray r;
  for (int k = 0; k < 3; ++k)
  {
    r.origin[k] = static_cast<float>(origin[k]);
    r.direction[k] = static_cast<float>(d[k]);
  }
  r.ignoreFace = ignoreFace;
  r.tNear = tNear;
  r.tFar = tFar;
  return r;
}

Vec Centroid(const TriangleMesh& m, int f)
{
  return (Vec(m.vertices.row(m.faces(f, 0))) + Vec(m.vertices.row(m.faces(f, 1))) +
           Vec(m.vertices.row(m.faces(f, 2)))) /
    3.0;
}

Vec Normal(const TriangleMesh& m, int f)
{
  const Vec a = m.vertices.row(m.faces(f, 0)), b = m.vertices.row(m.faces(f, 1)),
            c = m.vertices.row(m.faces(f, 2));
  return (b - a).cross(c - a).normalized();
}

Vec RandomUnit(std::mt19937& rng)
{
  std::normal_distribution<double> g;
  Vec v;
  do
  {
    v = Vec(g(rng), g(rng), g(rng));
  } while (v.norm() < 1e-6);
  return v.normalized();
}

/// Möller–Trumbore in double: ray parameter of the hit with triangle f, or +inf.
double TriangleHit(const TriangleMesh& m, int f, const Ray& ray)
{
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
  if (u < 0.0 || v < 0.0 || u + v > 1.0)
  {
    return std::numeric_limits<double>::infinity();
  }
  return e2.dot(q) / det;
}

RayHit BruteForce(const TriangleMesh& m, const Ray& ray)
{
  RayHit h;
  double best = std::numeric_limits<double>::infinity();
  for (int f = 0; f < m.NumberOfFaces(); ++f)
  {
    const double t = TriangleHit(m, f, ray);
    if (f != ray.ignoreFace && t >= ray.tNear && t <= ray.tFar && t < best)
    {
      best = t;
      h.face = f;
    }
  }
  h.distance = h.face < 0 ? kInf : static_cast<float>(best);
  return h;
}

std::vector<RayHit> CastAll(const RayCaster& caster, const std::vector<Ray>& rays, int threads)
{
  std::vector<RayHit> hits(rays.size());
  const long batch = 50;
  const long batches = (static_cast<long>(rays.size()) + batch - 1) / batch;
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
  for (long b = 0; b < batches; ++b)
  {
    const long begin = b * batch;
    const long n = std::min(batch, static_cast<long>(rays.size()) - begin);
    caster.Intersect(rays.data() + begin, hits.data() + begin, static_cast<std::size_t>(n));
  }
  return hits;
}

/// The two workloads of the metric: SDF-like rays (from each face centroid into a cone around
/// -n, ignoring the face) and VSI-like rays (from points inside, fixed random directions).
std::vector<Ray> MixedRays(const TriangleMesh& mesh, const RayCaster& inwardCaster, int count)
{
  std::mt19937 rng(2024);
  std::vector<Ray> rays;
  const int nf = mesh.NumberOfFaces();
  while (static_cast<int>(rays.size()) < count)
  {
    const int f = static_cast<int>(rng() % nf);
    const Vec c = Centroid(mesh, f), n = Normal(mesh, f);
    Ray sdf = MakeRay(c, -n + 0.55 * RandomUnit(rng), f);
    rays.push_back(sdf);
    // An interior point: halfway along the -n ray of the face (when it hits anything).
    RayHit inward;
    const Ray down = MakeRay(c, -n, f);
    inwardCaster.Intersect(&down, &inward, 1);
    if (inward.face >= 0)
    {
      rays.push_back(MakeRay(c - 0.5 * static_cast<double>(inward.distance) * n, RandomUnit(rng)));
    }
  }
  rays.resize(count);
  return rays;
}

//------------------------------------------------------------------------------------------------

TEST(LocatorRayCaster, RejectsInvalidInput)
{
  EXPECT_THROW(LocatorRayCaster(nullptr), std::invalid_argument);
  vtkNew<vtkPolyData> empty;
  EXPECT_THROW(LocatorRayCaster(empty.Get()), std::invalid_argument);

  vtkSmartPointer<vtkPolyData> withLine = ToPolyData(UnitCube());
  vtkNew<vtkCellArray> lines;
  const vtkIdType line[2] = { 0, 1 };
  lines->InsertNextCell(2, line);
  withLine->SetLines(lines);
  EXPECT_THROW(LocatorRayCaster(withLine.Get()), std::invalid_argument);

  vtkSmartPointer<vtkPolyData> withQuad = ToPolyData(UnitCube());
  const vtkIdType quad[4] = { 0, 1, 3, 2 };
  withQuad->GetPolys()->InsertNextCell(4, quad);
  EXPECT_THROW(LocatorRayCaster(withQuad.Get()), std::invalid_argument);

  vtkSmartPointer<vtkPolyData> withNaN = ToPolyData(UnitCube());
  withNaN->GetPoints()->SetPoint(3, std::nan(""), 0.0, 0.0);
  EXPECT_THROW(LocatorRayCaster(withNaN.Get()), std::invalid_argument);
}

TEST(LocatorRayCaster, CubeDistancesMissesAndIgnoreFace)
{
  const TriangleMesh cube = UnitCube();
  const vtkSmartPointer<vtkPolyData> pd = ToPolyData(cube);
  const LocatorRayCaster caster(pd);
  EXPECT_EQ(caster.Name(), "vtk-static-cell-locator");

  const Vec oblique = Vec(1.0, 0.5, 0.25).normalized();
  const std::vector<Ray> rays = {
    MakeRay(Vec(0.5, 0.5, 0.5), Vec(1, 0, 0)),              // 0: 0.5 to x = 1
    MakeRay(Vec(0.5, 0.5, 0.5), oblique),                   // 1: 0.5 / d_x to x = 1
    MakeRay(Vec(0.3, 0.6, -2.0), Vec(0, 0, 1)),             // 2: 2 to z = 0
    MakeRay(Vec(0.3, 0.6, -2.0), Vec(0, 0, 1), -1, 2.5f),   // 3: tNear past z = 0: z = 1 at 3
    MakeRay(Vec(0.5, 0.5, -1.0), Vec(0, 0, -1)),            // 4: away: miss
    MakeRay(Vec(0.5, 0.5, -1.0), Vec(0, 0, 1), -1, 0, 0.9f), // 5: tFar short: miss
    MakeRay(Vec(0.5, 0.5, -1.0), Vec(0, 0, 1), -1, 2.1f),    // 6: tNear past the cube: miss
  };
  const std::vector<RayHit> hits = CastAll(caster, rays, 1);
  const double expected[] = { 0.5, 0.5 / oblique.x(), 2.0, 3.0 };
  const int axis[] = { 0, 0, 2, 2 };
  const double value[] = { 1.0, 1.0, 0.0, 1.0 };
  for (int i = 0; i < 4; ++i)
  {
    ASSERT_GE(hits[i].face, 0) << "ray " << i;
    EXPECT_NEAR(hits[i].distance, expected[i], 1e-6 * expected[i]) << "ray " << i;
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_EQ(cube.vertices(cube.faces(hits[i].face, k), axis[i]), value[i]) << "ray " << i;
    }
  }
  for (int i = 4; i < 7; ++i)
  {
    EXPECT_EQ(hits[i].face, -1) << "ray " << i;
    EXPECT_EQ(hits[i].distance, kInf) << "ray " << i;
  }

  // Ignoring the entry triangle of ray 2 gives the top wall at 3.
  Ray skip = rays[2];
  skip.ignoreFace = hits[2].face;
  RayHit exit;
  caster.Intersect(&skip, &exit, 1);
  ASSERT_GE(exit.face, 0);
  EXPECT_NEAR(exit.distance, 3.0, 1e-6);
  // From every face centroid inward, ignoring the face: the opposite wall at 1.
  for (int f = 0; f < cube.NumberOfFaces(); ++f)
  {
    const Ray in = MakeRay(Centroid(cube, f), -Normal(cube, f), f);
    RayHit h;
    caster.Intersect(&in, &h, 1);
    ASSERT_GE(h.face, 0) << "face " << f;
    EXPECT_NE(h.face, f);
    EXPECT_NEAR(h.distance, 1.0, 1e-6) << "face " << f;
    EXPECT_NEAR(Normal(cube, h.face).dot(Normal(cube, f)), -1.0, 1e-12) << "face " << f;
  }
}

TEST(LocatorRayCaster, AgreesWithBruteForceAndIsThreadSafe)
{
  const TriangleMesh sphere = Icosphere(3); // 1280 faces
  const vtkSmartPointer<vtkPolyData> pd = ToPolyData(sphere);
  const LocatorRayCaster caster(pd);
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> radius(0.0, 0.95);
  std::vector<Ray> rays;
  for (int i = 0; i < 3000; ++i)
  {
    if (i % 2 == 0)
    {
      rays.push_back(MakeRay(radius(rng) * RandomUnit(rng), RandomUnit(rng)));
    }
    else
    {
      const int f = static_cast<int>(rng() % sphere.NumberOfFaces());
      rays.push_back(MakeRay(Centroid(sphere, f), -Normal(sphere, f) + 0.7 * RandomUnit(rng), f));
    }
  }
  const std::vector<RayHit> one = CastAll(caster, rays, 1);
  const std::vector<RayHit> two = CastAll(caster, rays, 2);
  int sameFace = 0;
  for (std::size_t i = 0; i < rays.size(); ++i)
  {
    ASSERT_EQ(one[i].face, two[i].face) << "ray " << i;
    ASSERT_EQ(one[i].distance, two[i].distance) << "ray " << i;
    const RayHit expected = BruteForce(sphere, rays[i]);
    ASSERT_GE(one[i].face, 0) << "ray " << i << " leaked out of the closed sphere";
    ASSERT_NE(one[i].face, rays[i].ignoreFace);
    EXPECT_NEAR(one[i].distance, expected.distance, 1e-6 * expected.distance) << "ray " << i;
    sameFace += one[i].face == expected.face;
  }
  EXPECT_GE(sameFace, static_cast<int>(0.999 * rays.size()));
}

/// Embree and the locator on the same rays: same hit face and distance within 1e-4 relative
/// on >= 99.9% of them, and no ray that one backend hits and the other misses beyond that.
void ExpectBackendsAgree(const TriangleMesh& mesh, int count, const std::string& what)
{
  const auto embree = partaware::CreateRayCaster("embree", mesh);
  ASSERT_NE(embree, nullptr);
  const vtkSmartPointer<vtkPolyData> pd = ToPolyData(mesh);
  const LocatorRayCaster locator(pd);
  const std::vector<Ray> rays = MixedRays(mesh, *embree, count);
  const std::vector<RayHit> a = CastAll(*embree, rays, 2);
  const std::vector<RayHit> b = CastAll(locator, rays, 2);
  int agree = 0;
  double worst = 0.0;
  for (std::size_t i = 0; i < rays.size(); ++i)
  {
    if (a[i].face == b[i].face)
    {
      if (a[i].face < 0)
      {
        ++agree;
        continue;
      }
      const double rel = std::abs(a[i].distance - b[i].distance) / std::max(1e-30f, b[i].distance);
      worst = std::max(worst, rel);
      agree += rel <= 1e-4;
    }
  }
  std::ostringstream summary;
  summary << static_cast<double>(agree) / rays.size() << " agree, worst relative distance "
          << worst;
  ::testing::Test::RecordProperty(what, summary.str());
  EXPECT_GE(agree, static_cast<int>(std::ceil(0.999 * rays.size())))
    << what << ": " << rays.size() - agree << " of " << rays.size() << " rays disagree";
}

TEST(LocatorRayCaster, AgreesWithEmbreeOnASphere)
{
  if (!partaware::HasEmbree())
  {
    GTEST_SKIP() << "core built without Embree";
  }
  ExpectBackendsAgree(Icosphere(4), 20000, "Sphere");
}

TEST(LocatorRayCaster, AgreesWithEmbreeOnPsbMeshes)
{
  if (!partaware::HasEmbree())
  {
    GTEST_SKIP() << "core built without Embree";
  }
  const char* dir = std::getenv("PARTAWARE_PSB_DIR");
  if (!dir || !std::ifstream(std::string(dir) + "/off/1.off"))
  {
    GTEST_SKIP() << "PARTAWARE_PSB_DIR does not point at the Princeton Segmentation Benchmark";
  }
  for (const char* id : { "1", "284" })
  {
    TriangleMesh mesh;
    ASSERT_TRUE(ReadOff(std::string(dir) + "/off/" + id + ".off", mesh)) << "PSB " << id;
    ExpectBackendsAgree(mesh, 20000, std::string("Psb") + id);
  }
}

} // namespace
