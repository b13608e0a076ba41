// Tests of partaware::LocatorRayCaster (the vtkStaticCellLocator backend): analytic hits, misses,
// ignoreFace, thread safety, a brute-force comparison, input validation, and its agreement with
// the Embree backend on a generated sphere and on PSB meshes (same face and distance within
// 1e-4 relative on >= 99.9% of the rays).
#include "PartAwareLocatorRayCaster.h"
#include "PartAwareMeshAdapter.h"
#include "RayCaster.h"

#include "Core/TestMeshes.h"
#include "Core/TestRayHelpers.h"

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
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
using partaware::vtk::ToPolyData;
using namespace partaware::test; // TestMeshes.h, TestRayHelpers.h
using Vec = Eigen::Vector3d;

constexpr float kInf = std::numeric_limits<float>::infinity();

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

std::vector<RayHit> CastAll(const RayCaster& caster, const std::vector<Ray>& rays, int threads)
{
  return partaware::test::CastAll(caster, rays, threads, 50);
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

  vtkSmartPointer<vtkPolyData> withLine = ToPolyData(MakeUnitCube());
  vtkNew<vtkCellArray> lines;
  const vtkIdType line[2] = { 0, 1 };
  lines->InsertNextCell(2, line);
  withLine->SetLines(lines);
  EXPECT_THROW(LocatorRayCaster(withLine.Get()), std::invalid_argument);

  vtkSmartPointer<vtkPolyData> withQuad = ToPolyData(MakeUnitCube());
  const vtkIdType quad[4] = { 0, 1, 3, 2 };
  withQuad->GetPolys()->InsertNextCell(4, quad);
  EXPECT_THROW(LocatorRayCaster(withQuad.Get()), std::invalid_argument);

  vtkSmartPointer<vtkPolyData> withNaN = ToPolyData(MakeUnitCube());
  withNaN->GetPoints()->SetPoint(3, std::nan(""), 0.0, 0.0);
  EXPECT_THROW(LocatorRayCaster(withNaN.Get()), std::invalid_argument);
}

TEST(LocatorRayCaster, CubeDistancesMissesAndIgnoreFace)
{
  const TriangleMesh cube = MakeUnitCube();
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
  const TriangleMesh sphere = MakeIcosphere(3); // 1280 faces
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
      const double rel = std::abs(a[i].distance - b[i].distance) / std::max(1e-30, b[i].distance);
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
  ExpectBackendsAgree(MakeIcosphere(4), 20000, "Sphere");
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
