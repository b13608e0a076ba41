// Tests of the coherent ray loops (RayLoops.h, RayCaster::IntersectCoherent): the Morton visit
// order, packet casting against single-ray casting ray by ray on the rays the metric really
// casts (reference-point cones, visibility rays, VSI rays) on the T, a sphere and a PSB mesh, and
// reference points and VSIs that do not depend on the packet width or the visit order.
#include "DualGraph.h"
#include "Mesh.h"
#include "OffIO.h"
#include "RayCaster.h"
#include "RayCasterInternal.h"
#include "RayLoops.h"
#include "ReferencePoints.h"
#include "VolumetricShapeImage.h"

#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

namespace
{
using namespace partaware;
using internal::OriginOrder;

std::unique_ptr<RayCaster> Embree(const TriangleMesh& mesh, int width)
{
  internal::EmbreeOptions options;
  options.packetWidth = width;
  return internal::CreateEmbreeRayCaster(mesh, options);
}

/// The T of the paper's Fig. 1 (Data/t_shape.off), an icosphere, and PSB model 1 when the
/// benchmark folder is there (a message says when it is not).
std::vector<std::pair<std::string, TriangleMesh>> Meshes()
{
  std::vector<std::pair<std::string, TriangleMesh>> meshes;
  meshes.emplace_back(
    "T", TriangulatePolygons(ReadOffFile(std::string(PARTAWARE_DATA_DIR) + "/t_shape.off")).mesh);
  meshes.emplace_back("sphere", test::MakeIcosphere(4, 1.0));
  const char* dir = std::getenv("PARTAWARE_PSB_DIR");
  const std::string path = std::string(dir ? dir : "") + "/off/1.off";
  try
  {
    meshes.emplace_back("PSB 1", TriangulatePolygons(ReadOffFile(path)).mesh);
  }
  catch (const std::exception&)
  {
    std::printf(
      "PSB model 1 not found at '%s': compared on the T and the sphere only\n", path.c_str());
  }
  return meshes;
}

struct Stages
{
  ReferencePoints refs;
  VolumetricShapeImages vsi;
};

Stages RunStages(const TriangleMesh& mesh, const RayCaster& caster, OriginOrder order, int threads)
{
  const FaceGeometry geometry = ComputeFaceGeometry(mesh);
  const DualGraph graph = BuildDualGraph(mesh);
  ReferencePointParameters rp;
  rp.numberOfThreads = threads;
  VolumetricShapeImageParameters vp;
  vp.numberOfThreads = threads;
  Stages s;
  s.refs = internal::ComputeReferencePoints(mesh, geometry, graph, caster, rp, nullptr, order);
  s.vsi = internal::ComputeVolumetricShapeImages(mesh, s.refs.points, caster, vp, nullptr, order);
  return s;
}

TEST(VisitOrder, MortonOrderOfAGridAndInputOrder)
{
  // The 4 x 4 x 4 grid of integer points, listed in x-fastest order: the Morton order is the
  // order of the interleaved bits (x lowest), whatever the listing.
  Points grid(64, 3);
  for (int i = 0; i < 64; ++i)
  {
    grid.row(i) << i % 4, (i / 4) % 4, i / 16;
  }
  std::vector<int> all(64);
  std::iota(all.begin(), all.end(), 0);
  std::reverse(all.begin(), all.end());
  const std::vector<int> order = internal::VisitOrder(grid, all, OriginOrder::Morton);
  ASSERT_EQ(order.size(), 64u);
  for (int code = 0; code < 64; ++code)
  {
    int x = 0, y = 0, z = 0;
    for (int bit = 0; bit < 2; ++bit)
    {
      x |= ((code >> (3 * bit)) & 1) << bit;
      y |= ((code >> (3 * bit + 1)) & 1) << bit;
      z |= ((code >> (3 * bit + 2)) & 1) << bit;
    }
    EXPECT_EQ(order[code], x + 4 * y + 16 * z) << code;
  }
  EXPECT_EQ(internal::VisitOrder(grid, all, OriginOrder::Input), all);
  // A subset keeps only its rows; equal points keep their index order.
  Points same = Points::Zero(5, 3);
  EXPECT_EQ(
    internal::VisitOrder(same, { 4, 1, 3 }, OriginOrder::Morton), (std::vector<int>{ 1, 3, 4 }));
}

TEST(CoherentRays, PacketsAgreeWithSingleRaysRayByRay)
{
  if (!HasEmbree())
  {
    GTEST_SKIP() << "core built without Embree";
  }
  for (const auto& [name, mesh] : Meshes())
  {
    // The rays of the three ray loops, as the loops lay them out.
    const auto packets = Embree(mesh, 0);
    internal::RecordingRayCaster recorder(*packets);
    RunStages(mesh, recorder, OriginOrder::Morton, 1);
    const std::vector<internal::RecordingRayCaster::Batch> batches = recorder.Take();
    const auto single = Embree(mesh, 1);
    long long rays = 0, coherentRuns = 0, differentFace = 0, differentDistance = 0;
    for (const int width : { 4, 8, 16 })
    {
      const auto caster = Embree(mesh, width);
      for (const auto& batch : batches)
      {
        const std::size_t n = batch.rays.size();
        std::vector<RayHit> one(n), many(n);
        single->Intersect(batch.rays.data(), one.data(), n);
        caster->IntersectCoherent(
          batch.rays.data(), many.data(), n, batch.runLength, batch.origins);
        coherentRuns += batch.runLength > 0;
        for (std::size_t i = 0; i < n; ++i)
        {
          ++rays;
          ASSERT_EQ(one[i].face < 0, many[i].face < 0) << name << " width " << width;
          if (one[i].face != many[i].face)
          {
            // Only a ray through an edge or vertex may see two faces at the same distance.
            ++differentFace;
            EXPECT_NEAR(one[i].distance, many[i].distance, 1e-6 * one[i].distance) << name;
          }
          else if (one[i].distance != many[i].distance)
          {
            ++differentDistance;
          }
        }
      }
    }
    std::printf("%s: %lld rays in %zu batches x 3 widths: %lld other faces, %lld other "
                "distances\n",
      name.c_str(), rays, batches.size(), differentFace, differentDistance);
    EXPECT_EQ(coherentRuns, 3 * static_cast<long long>(batches.size())) << name;
    EXPECT_GT(rays, 3LL * 131 * mesh.NumberOfFaces()) << name; // 31 cone + 100 VSI per face
    // every kind of loop was recorded
    EXPECT_TRUE(std::any_of(batches.begin(), batches.end(),
      [](const auto& b) { return b.origins == RayOrigins::Surface; }));
    EXPECT_TRUE(std::any_of(batches.begin(), batches.end(),
      [](const auto& b) { return b.origins == RayOrigins::Interior; }));
    EXPECT_EQ(differentDistance, 0) << name; // the same face gives the same double distance
    EXPECT_LE(differentFace, rays / 100000) << name;
  }
}

TEST(CoherentRays, ResultsDoNotDependOnPacketWidthOrVisitOrder)
{
  if (!HasEmbree())
  {
    GTEST_SKIP() << "core built without Embree";
  }
  for (const auto& [name, mesh] : Meshes())
  {
    if (mesh.NumberOfFaces() > 6000)
    {
      continue; // the T and the sphere suffice here
    }
    const Stages reference = RunStages(mesh, *Embree(mesh, 1), OriginOrder::Input, 1);
    for (const int width : { 1, 4, 8, 16 })
    {
      for (const OriginOrder order : { OriginOrder::Input, OriginOrder::Morton })
      {
        if (order == OriginOrder::Input && width != 16)
        {
          continue; // input order with single rays is the reference; with packets, one width
        }
        const Stages s = RunStages(mesh, *Embree(mesh, width), order, 2);
        const std::string what = name + " width " + std::to_string(width) +
          (order == OriginOrder::Input ? " input" : " morton");
        EXPECT_EQ(s.refs.diameters, reference.refs.diameters) << what;
        EXPECT_EQ(s.refs.points, reference.refs.points) << what;
        EXPECT_EQ(s.refs.missedRays, reference.refs.missedRays) << what;
        EXPECT_EQ(s.refs.numberOfClampedPoints, reference.refs.numberOfClampedPoints) << what;
        // NaN != NaN: compare the missing entries apart
        EXPECT_EQ(
          s.vsi.reaches.array().isNaN().matrix(), reference.vsi.reaches.array().isNaN().matrix())
          << what;
        EXPECT_EQ(s.vsi.reaches.array().isNaN().select(0.0, s.vsi.reaches).matrix(),
          reference.vsi.reaches.array().isNaN().select(0.0, reference.vsi.reaches).matrix())
          << what;
        EXPECT_EQ(s.vsi.outside, reference.vsi.outside) << what;
      }
    }
  }
}

} // namespace
