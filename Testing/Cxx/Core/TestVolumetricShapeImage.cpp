// Unit tests of VolumetricShapeImage.h: sampling directions and VSI reaches.
#include "Mesh.h"
#include "RayCaster.h"
#include "VolumetricShapeImage.h"

#include <array>

#include "TestMeshes.h"
#include "TestProgress.h"
#include "TestRayHelpers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <stdexcept>
#include <vector>

namespace
{
using namespace partaware;
using test::BruteForceCaster;
using test::FailingCaster;
using test::MakeCaster;

constexpr double kPi = 3.14159265358979323846;

/// Axis-aligned box [0,a] x [0,b] x [0,c] with cells of size h (integers a/h, ...), two
/// triangles per cell, outward normals; withoutTop drops the faces of the plane z = c.
TriangleMesh MakeBox(int nx, int ny, int nz, double h, bool withoutTop = false)
{
  test::LatticeSquares squares(h);
  const std::array<int, 3> n{ nx, ny, nz };
  for (int axis = 0; axis < 3; ++axis)
  {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    for (int side = 0; side < 2; ++side)
    {
      if (withoutTop && axis == 2 && side == 1)
      {
        continue;
      }
      for (int i = 0; i < n[u]; ++i)
      {
        for (int j = 0; j < n[v]; ++j)
        {
          std::array<int, 3> p{};
          p[axis] = side * n[axis];
          p[u] = i;
          p[v] = j;
          squares.AddSquare(p, axis, side == 1);
        }
      }
    }
  }
  return squares.Mesh();
}

/// Exit distance from p (inside the box [0,size]) along unit d, and the axis of the exit plane.
double BoxExit(const Eigen::Vector3d& p, const Eigen::Vector3d& d, const Eigen::Vector3d& size,
  int* axis, int* side)
{
  double best = std::numeric_limits<double>::infinity();
  for (int c = 0; c < 3; ++c)
  {
    if (d[c] != 0.0)
    {
      const double t = d[c] > 0 ? (size[c] - p[c]) / d[c] : -p[c] / d[c];
      if (t < best)
      {
        best = t;
        *axis = c;
        *side = d[c] > 0 ? 1 : 0;
      }
    }
  }
  return best;
}

double MinimumAngle(const Points& d)
{
  double best = kPi;
  for (int i = 0; i < d.rows(); ++i)
  {
    for (int j = i + 1; j < d.rows(); ++j)
    {
      best = std::min(best, std::acos(std::clamp(d.row(i).dot(d.row(j)), -1.0, 1.0)));
    }
  }
  return best;
}

// ---- directions ------------------------------------------------------------------------------

TEST(SphereDirections, AntipodalUnitAndNearUniform)
{
  for (const int m : { 2, 10, 50, 100, 200 })
  {
    const Points d = SphereDirections(m);
    ASSERT_EQ(d.rows(), m);
    for (int k = 0; k < m / 2; ++k)
    {
      EXPECT_NEAR(d.row(2 * k).norm(), 1.0, 1e-12);
      // exactly opposite, bit for bit
      EXPECT_EQ(d.row(2 * k + 1), (-d.row(2 * k)).eval()) << "m " << m << " pair " << k;
    }
    EXPECT_EQ(d, SphereDirections(m)); // deterministic
    if (m < 50)
    {
      continue; // a handful of directions cannot be uniform in these senses
    }
    // Near-uniform: no two directions closer than 0.9 of the typical spacing sqrt(4 pi/m)
    // (the unrelaxed Fibonacci spiral + negation gets 0.57 at m = 100), ...
    const double spacing = std::sqrt(4.0 * kPi / m);
    const double closest = MinimumAngle(d);
    EXPECT_GT(closest, 0.9 * spacing) << "m " << m;
    // ... no direction farther than 0.8 spacing from the set (covering radius), ...
    std::mt19937 rng(3);
    std::normal_distribution<double> g;
    double covering = 0.0;
    for (int s = 0; s < 4000; ++s)
    {
      const Eigen::Vector3d q = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
      covering = std::max(covering, std::acos(std::min(1.0, (d * q).maxCoeff())));
    }
    EXPECT_LT(covering, 0.8 * spacing) << "m " << m;
    // ... and isotropic second moment: sum d d^T = (m/3) I.
    const Eigen::Matrix3d moment = d.transpose() * d / m;
    EXPECT_LT((moment - Eigen::Matrix3d::Identity() / 3.0).norm(), 0.02) << "m " << m;
    std::printf("m = %d: closest %.3f, covering %.3f of the spacing, moment error %.2e\n", m,
      closest / spacing, covering / spacing, (moment - Eigen::Matrix3d::Identity() / 3.0).norm());
  }
  EXPECT_THROW(SphereDirections(0), std::invalid_argument);
  EXPECT_THROW(SphereDirections(7), std::invalid_argument);
}

// ---- reaches -----------------------------------------------------------------------------------

TEST(VolumetricShapeImages, SphereCentreSeesTheDiameterEverywhere)
{
  const double r = 1.5;
  const TriangleMesh mesh = test::MakeIcosphere(4, r);
  const auto caster = MakeCaster(mesh);
  const Points centre = Points::Zero(mesh.NumberOfFaces(), 3);
  const VolumetricShapeImages vsi = ComputeVolumetricShapeImages(mesh, centre, *caster, {});
  ASSERT_EQ(vsi.reaches.rows(), mesh.NumberOfFaces());
  ASSERT_EQ(vsi.reaches.cols(), 50);
  EXPECT_EQ(vsi.numberOfMissingReaches, 0);
  // the inscribed icosphere (level 4) lies between 0.995 R and R from the centre
  EXPECT_GT(vsi.reaches.minCoeff(), 0.995 * 2.0 * r);
  EXPECT_LE(vsi.reaches.maxCoeff(), 2.0 * r * (1.0 + 1e-6));
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    EXPECT_EQ(vsi.outside[f], 0);
    EXPECT_EQ(vsi.rayCast[f], 1);
  }
}

TEST(VolumetricShapeImages, SphereChordsOffCentre)
{
  // From p inside a sphere the reach along +-d is the chord 2 sqrt(R^2 - |p|^2 + (p.d)^2).
  const double r = 1.0;
  const TriangleMesh mesh = test::MakeIcosphere(5, r);
  const auto caster = MakeCaster(mesh);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.55, 0.55);
  Points points(mesh.NumberOfFaces(), 3);
  for (int f = 0; f < points.rows(); ++f)
  {
    points.row(f) << u(rng), u(rng), u(rng);
  }
  const VolumetricShapeImages vsi = ComputeVolumetricShapeImages(mesh, points, *caster, {});
  for (int f = 0; f < 500; ++f)
  {
    const Eigen::Vector3d p = points.row(f).transpose();
    for (int k = 0; k < 50; ++k)
    {
      const Eigen::Vector3d d = vsi.directions.row(2 * k).transpose();
      const double chord = 2.0 * std::sqrt(r * r - p.squaredNorm() + p.dot(d) * p.dot(d));
      EXPECT_NEAR(vsi.reaches(f, k), chord, 0.005 * 2.0 * r) << "point " << f << " pair " << k;
    }
  }
}

TEST(VolumetricShapeImages, BoxReachesMatchTheSlabFormula)
{
  const Eigen::Vector3d size(3.0, 2.0, 1.0);
  const TriangleMesh mesh = MakeBox(30, 20, 10, 0.1);
  const auto caster = MakeCaster(mesh);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.05, 0.95);
  Points points(mesh.NumberOfFaces(), 3);
  for (int f = 0; f < points.rows(); ++f)
  {
    points.row(f) << size[0] * u(rng), size[1] * u(rng), size[2] * u(rng);
  }
  const VolumetricShapeImages vsi = ComputeVolumetricShapeImages(mesh, points, *caster, {});
  EXPECT_EQ(vsi.numberOfMissingReaches, 0);
  for (int f = 0; f < points.rows(); ++f)
  {
    const Eigen::Vector3d p = points.row(f).transpose();
    for (int k = 0; k < 50; ++k)
    {
      const Eigen::Vector3d d = vsi.directions.row(2 * k).transpose();
      int axis, side;
      const double expected =
        BoxExit(p, d, size, &axis, &side) + BoxExit(p, -d, size, &axis, &side);
      ASSERT_NEAR(vsi.reaches(f, k), expected, 2e-5 * expected) << "point " << f << " pair " << k;
    }
    EXPECT_EQ(vsi.outside[f], 0);
  }
}

TEST(VolumetricShapeImages, OpenBoxMarksRaysThroughTheHole)
{
  const Eigen::Vector3d size(2.0, 2.0, 1.0);
  const TriangleMesh mesh = MakeBox(20, 20, 10, 0.1, true);
  const auto caster = MakeCaster(mesh);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(0.1, 0.9);
  Points points(mesh.NumberOfFaces(), 3);
  for (int f = 0; f < points.rows(); ++f)
  {
    points.row(f) << size[0] * u(rng), size[1] * u(rng), size[2] * u(rng);
  }
  const VolumetricShapeImages vsi = ComputeVolumetricShapeImages(mesh, points, *caster, {});
  long long expectedMissing = 0;
  int checked = 0;
  for (int f = 0; f < points.rows(); ++f)
  {
    const Eigen::Vector3d p = points.row(f).transpose();
    for (int k = 0; k < 50; ++k)
    {
      const Eigen::Vector3d d = vsi.directions.row(2 * k).transpose();
      int axisPlus, sidePlus, axisMinus, sideMinus;
      const double tPlus = BoxExit(p, d, size, &axisPlus, &sidePlus);
      const double tMinus = BoxExit(p, -d, size, &axisMinus, &sideMinus);
      const bool throughHole =
        (axisPlus == 2 && sidePlus == 1) || (axisMinus == 2 && sideMinus == 1);
      expectedMissing += throughHole;
      // skip rays that leave within 1e-3 of a box edge (either side may be hit in floats)
      const Eigen::Vector3d ePlus = p + tPlus * d, eMinus = p - tMinus * d;
      auto nearEdge = [&](const Eigen::Vector3d& e) { // within 1e-3 of two box planes
        int close = 0;
        for (int c = 0; c < 3; ++c)
        {
          close += std::min(std::abs(e[c]), std::abs(e[c] - size[c])) < 1e-3;
        }
        return close >= 2;
      };
      if (nearEdge(ePlus) || nearEdge(eMinus))
      {
        continue;
      }
      ++checked;
      if (throughHole)
      {
        EXPECT_TRUE(std::isnan(vsi.reaches(f, k))) << "point " << f << " pair " << k;
      }
      else
      {
        EXPECT_NEAR(vsi.reaches(f, k), tPlus + tMinus, 2e-5 * (tPlus + tMinus));
      }
    }
  }
  EXPECT_GT(checked, 0.99 * 50 * points.rows());
  EXPECT_NEAR(double(vsi.numberOfMissingReaches), double(expectedMissing), 0.001 * expectedMissing);
  EXPECT_GT(expectedMissing, 0);
}

TEST(VolumetricShapeImages, FlagsPointsOutsideTheShape)
{
  const TriangleMesh mesh = MakeBox(10, 10, 10, 0.1);
  const auto caster = MakeCaster(mesh);
  Points points(mesh.NumberOfFaces(), 3);
  for (int f = 0; f < points.rows(); ++f)
  {
    if (f % 2 == 0)
    {
      points.row(f) << 0.5, 0.5, 0.5; // inside
    }
    else
    {
      points.row(f) << 0.5, 0.5, 1.0 + 0.01 * (f % 7 + 1); // just above the lid
    }
  }
  const VolumetricShapeImages vsi = ComputeVolumetricShapeImages(mesh, points, *caster, {});
  for (int f = 0; f < points.rows(); ++f)
  {
    EXPECT_EQ(vsi.outside[f], f % 2) << f;
  }
}

TEST(VolumetricShapeImages, SubsetModeInterpolatesNearbyPoints)
{
  const double r = 1.0;
  const TriangleMesh mesh = test::MakeIcosphere(4, r);
  const auto caster = MakeCaster(mesh);
  // reference points: the centroids pulled half-way to the centre (a shell of radius ~0.5)
  const FaceGeometry geometry = ComputeFaceGeometry(mesh);
  const Points points = 0.5 * geometry.centroids;
  const VolumetricShapeImages full = ComputeVolumetricShapeImages(mesh, points, *caster, {});
  VolumetricShapeImageParameters subset;
  subset.subsetCellSize = 0.02; // 0.07 of the radius: ~1 in 7 points ray-cast
  const VolumetricShapeImages sparse = ComputeVolumetricShapeImages(mesh, points, *caster, subset);
  const int cast = static_cast<int>(std::count(sparse.rayCast.begin(), sparse.rayCast.end(), 1));
  std::printf("subset: %d of %d reference points ray-cast\n", cast, mesh.NumberOfFaces());
  EXPECT_LT(cast, mesh.NumberOfFaces() / 3);
  EXPECT_GT(cast, mesh.NumberOfFaces() / 20);
  double worst = 0.0;
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    if (sparse.rayCast[f])
    {
      EXPECT_EQ(sparse.reaches.row(f), full.reaches.row(f)); // the same rays, bit for bit
    }
    else
    {
      worst = std::max(
        worst, double((sparse.reaches.row(f) - full.reaches.row(f)).cwiseAbs().maxCoeff()));
    }
  }
  // a neighbour at most ~2 cells away changes a chord by at most about that distance
  EXPECT_LT(worst, 0.08 * 2.0 * r);
  EXPECT_EQ(sparse.numberOfMissingReaches, 0);
}

TEST(VolumetricShapeImages, ThreadIndependentAndDeterministic)
{
  const TriangleMesh mesh = test::MakeIcosphere(4, 1.0);
  const auto caster = MakeCaster(mesh);
  const Points points = 0.3 * ComputeFaceGeometry(mesh).centroids;
  for (const double cell : { 0.0, 0.02 })
  {
    VolumetricShapeImageParameters one, two;
    one.numberOfThreads = 1;
    two.numberOfThreads = 2;
    one.subsetCellSize = two.subsetCellSize = cell;
    const VolumetricShapeImages a = ComputeVolumetricShapeImages(mesh, points, *caster, one);
    const VolumetricShapeImages b = ComputeVolumetricShapeImages(mesh, points, *caster, two);
    const VolumetricShapeImages c = ComputeVolumetricShapeImages(mesh, points, *caster, two);
    // bitwise (NaN-free here, so == compares every bit that matters)
    EXPECT_EQ(a.reaches, b.reaches) << cell;
    EXPECT_EQ(b.reaches, c.reaches) << cell;
    EXPECT_EQ(a.rayCast, b.rayCast);
    EXPECT_EQ(a.outside, b.outside);
  }
}

TEST(VolumetricShapeImages, AgreesWithBruteForceCaster)
{
  if (!HasEmbree())
  {
    GTEST_SKIP() << "built without Embree";
  }
  const TriangleMesh mesh = test::MakeIcosphere(2, 1.0);
  const auto embree = CreateRayCaster("embree", mesh);
  const BruteForceCaster brute(mesh);
  const Points points = 0.4 * ComputeFaceGeometry(mesh).centroids;
  const auto a = ComputeVolumetricShapeImages(mesh, points, *embree, {});
  const auto b = ComputeVolumetricShapeImages(mesh, points, brute, {});
  EXPECT_LT((a.reaches - b.reaches).cwiseAbs().maxCoeff(), 1e-5);
}

TEST(VolumetricShapeImages, ProgressAbortAndInvalidInput)
{
  const TriangleMesh mesh = test::MakeIcosphere(3, 1.0);
  const auto caster = MakeCaster(mesh);
  const Points points = Points::Zero(mesh.NumberOfFaces(), 3);
  const FailingCaster failing;
  EXPECT_THROW(ComputeVolumetricShapeImages(mesh, points, failing, {}), std::runtime_error);
  ASSERT_NO_FATAL_FAILURE(test::ExpectProgressFromZeroToOneAndAbort(
    [&](const ProgressCallback& progress)
    { ComputeVolumetricShapeImages(mesh, points, *caster, {}, progress); },
    2));

  VolumetricShapeImageParameters bad;
  bad.numberOfDirections = 99;
  EXPECT_THROW(ComputeVolumetricShapeImages(mesh, points, *caster, bad), std::invalid_argument);
  bad = {};
  bad.subsetCellSize = -1.0;
  EXPECT_THROW(ComputeVolumetricShapeImages(mesh, points, *caster, bad), std::invalid_argument);
  bad = {};
  bad.numberOfThreads = -3;
  EXPECT_THROW(ComputeVolumetricShapeImages(mesh, points, *caster, bad), std::invalid_argument);
  EXPECT_THROW(
    ComputeVolumetricShapeImages(mesh, Points::Zero(3, 3), *caster, {}), std::invalid_argument);
  Points nan = points;
  nan(5, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(ComputeVolumetricShapeImages(mesh, nan, *caster, {}), std::invalid_argument);
}

} // namespace
