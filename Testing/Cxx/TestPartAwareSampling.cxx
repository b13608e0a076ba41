// vtkPartAwareSampling and vtkPartAwareSampleTessellation: arrays and ports, regions against
// vtkPartAwareDistance from the samples, count and rate, the sampling preset, determinism on 1
// and 2 threads through the full pipeline, the tessellation's output, and bad input.
#include "vtkPartAwareDistance.h"
#include "vtkPartAwareOFFReader.h"
#include "vtkPartAwareReferencePoints.h"
#include "vtkPartAwareSampleTessellation.h"
#include "vtkPartAwareSampling.h"
#include "vtkPartAwareVolumetricShapeImage.h"

#include "PartAwareCacheWatcher.h"
#include "PartAwareTestUtilities.h"

#include <vtkAppendPolyData.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSphereSource.h>
#include <vtkVersionMacros.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <vector>

using partaware::test::CacheWatcher;
using partaware::test::EventCatcher;
using partaware::test::ExpectUpdateError;
using partaware::test::ExpectUpdateWithoutError;
using partaware::test::ProgressWatch;

namespace
{
vtkSmartPointer<vtkPolyData> Sphere(double cx = 0.0)
{
  vtkNew<vtkSphereSource> s;
  s->SetCenter(cx, 0, 0);
  s->SetThetaResolution(40);
  s->SetPhiResolution(30);
  s->Update();
  return s->GetOutput();
}

/// Edges of a triangle mesh used by one triangle (boundary) and by more than two (non-manifold).
std::pair<int, int> DefectEdges(vtkPolyData* mesh)
{
  std::map<std::pair<vtkIdType, vtkIdType>, int> use;
  vtkIdType npts;
  const vtkIdType* ids;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    mesh->GetCellPoints(c, npts, ids);
    for (vtkIdType k = 0; k < npts; ++k)
    {
      const vtkIdType a = ids[k], b = ids[(k + 1) % npts];
      ++use[{ std::min(a, b), std::max(a, b) }];
    }
  }
  int boundary = 0, nonManifold = 0;
  for (const auto& [edge, n] : use)
  {
    boundary += n == 1 ? 1 : 0;
    nonManifold += n > 2 ? 1 : 0;
  }
  return { boundary, nonManifold };
}

std::vector<double> CellValues(vtkPolyData* pd, const char* name)
{
  std::vector<double> v;
  vtkDataArray* a = pd->GetCellData()->GetArray(name);
  if (!a)
    a = pd->GetPointData()->GetArray(name);
  if (a)
    for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
      v.push_back(a->GetTuple1(i));
  return v;
}
} // namespace

namespace
{
/// reader -> reference points -> VSI -> sampling (defaults) -> tessellation, ray casting on
/// `threads` threads (0 = all); nothing updated yet.
struct Pipeline
{
  explicit Pipeline(const std::string& path, int threads = 0)
  {
    reader->SetFileName(path.c_str());
    refs->SetInputConnection(reader->GetOutputPort());
    refs->SetNumberOfThreads(threads);
    vsi->SetInputConnection(refs->GetOutputPort(0));
    vsi->SetNumberOfThreads(threads);
    sampling->SetInputConnection(vsi->GetOutputPort(0));
    tessellation->SetInputConnection(sampling->GetOutputPort(0));
  }
  vtkNew<vtkPartAwareOFFReader> reader;
  vtkNew<vtkPartAwareReferencePoints> refs;
  vtkNew<vtkPartAwareVolumetricShapeImage> vsi;
  vtkNew<vtkPartAwareSampling> sampling;
  vtkNew<vtkPartAwareSampleTessellation> tessellation;
};
} // namespace

TEST(PartAwareSampling, ArraysPortsAndRegionsOnSphere)
{
  vtkNew<vtkPartAwareSampling> sampling;
  sampling->SetInputData(Sphere());
  sampling->SetMetricToGeodesic();
  sampling->SetNumberOfSamples(50);
  sampling->Update();
  vtkPolyData* mesh = sampling->GetOutput(0);
  vtkPolyData* points = sampling->GetOutput(1);
  const std::vector<double> isSample = CellValues(mesh, "PartAwareSample");
  const std::vector<double> region = CellValues(mesh, "PartAwareSampleRegion");
  const std::vector<double> distance = CellValues(mesh, "PartAwareSampleDistance");
  const vtkIdType nf = mesh->GetNumberOfCells();
  ASSERT_EQ(static_cast<vtkIdType>(isSample.size()), nf);
  ASSERT_EQ(static_cast<vtkIdType>(region.size()), nf);
  ASSERT_EQ(static_cast<vtkIdType>(distance.size()), nf);
  EXPECT_EQ(sampling->GetNumberOfSamplesTaken(), 50);
  ASSERT_EQ(points->GetNumberOfPoints(), 50);
  EXPECT_EQ(points->GetNumberOfVerts(), 50);
  const std::vector<double> faceId = CellValues(points, "FaceId");
  const std::vector<double> order = CellValues(points, "SampleOrder");
  ASSERT_EQ(faceId.size(), 50u);
  EXPECT_EQ(std::set<double>(faceId.begin(), faceId.end()).size(), 50u); // no repeats
  int flagged = 0;
  for (double s : isSample)
    flagged += s == 1 ? 1 : 0;
  EXPECT_EQ(flagged, 50);
  vtkNew<vtkPartAwareDistance> check; // distance from all samples: the same field
  check->SetInputData(Sphere());
  check->SetMetricToGeodesic();
  check->RemoveAllSourceFaces();
  for (int k = 0; k < 50; ++k)
  {
    const vtkIdType f = static_cast<vtkIdType>(faceId[k]);
    EXPECT_EQ(order[k], k);
    EXPECT_EQ(isSample[f], 1);
    EXPECT_EQ(region[f], k);
    double c[3], p[3];
    points->GetPoint(k, p);
    vtkIdType npts;
    const vtkIdType* ids;
    mesh->GetCellPoints(f, npts, ids);
    c[0] = c[1] = c[2] = 0;
    for (vtkIdType j = 0; j < npts; ++j)
      for (int d = 0; d < 3; ++d)
        c[d] += mesh->GetPoint(ids[j])[d] / npts;
    for (int d = 0; d < 3; ++d)
      EXPECT_NEAR(p[d], c[d], 1e-12); // the point is the face centroid
    check->AddSourceFace(f);
  }
  check->Update();
  const std::vector<double> reference = CellValues(check->GetOutput(), "PartAwareDistance");
  for (vtkIdType f = 0; f < nf; ++f)
    EXPECT_NEAR(distance[f], reference[f], 1e-12) << "face " << f;
}

TEST(PartAwareSampling, RateAndPresetDefaults)
{
  vtkNew<vtkPartAwareSampling> sampling;
  EXPECT_EQ(sampling->GetMetric(), vtkPartAwareMetricFilter::SAMPLING); // §5.3
  EXPECT_DOUBLE_EQ(sampling->GetWeights()[0], 0.01);
  EXPECT_DOUBLE_EQ(sampling->GetWeights()[1], 0.0);
  EXPECT_DOUBLE_EQ(sampling->GetWeights()[2], 0.99);
  EXPECT_DOUBLE_EQ(sampling->GetSamplingRate(), 0.1);
  EXPECT_EQ(sampling->GetNumberOfSamples(), 0);
  const vtkSmartPointer<vtkPolyData> sphere = Sphere();
  sampling->SetInputData(sphere);
  {
    EventCatcher events(sampling); // the preset needs the VSI array
    sampling->Update();
    EXPECT_TRUE(events.HasError());
  }
  sampling->SetMetricToGeodesic();
  sampling->Update();
  const vtkIdType nf = sphere->GetNumberOfCells();
  EXPECT_EQ(sampling->GetNumberOfSamplesTaken(), std::lround(0.1 * nf));
  sampling->SetSamplingRate(0.25);
  sampling->Update();
  EXPECT_EQ(sampling->GetNumberOfSamplesTaken(), std::lround(0.25 * nf));
  sampling->SetFirstSample(123);
  sampling->Update();
  EXPECT_EQ(CellValues(sampling->GetOutput(1), "FaceId").at(0), 123);
}

TEST(PartAwareSampling, BadParametersAreErrors)
{
  const vtkSmartPointer<vtkPolyData> sphere = Sphere();
  vtkNew<vtkPartAwareSampling> sampling;
  sampling->SetInputData(sphere);
  sampling->SetMetricToGeodesic();
  auto fails = [&](const char* what) {
    EventCatcher events(sampling);
    sampling->Update();
    EXPECT_TRUE(events.HasError()) << what;
    EXPECT_EQ(sampling->GetOutput(0)->GetNumberOfCells(), 0) << what;
    EXPECT_EQ(sampling->GetOutput(1)->GetNumberOfPoints(), 0) << what;
    return events.errors;
  };
  sampling->SetNumberOfSamples(static_cast<int>(sphere->GetNumberOfCells()) + 1);
  EXPECT_NE(fails("too many samples").find("cannot take"), std::string::npos);
  sampling->SetNumberOfSamples(0);
  sampling->SetSamplingRate(0.0);
  fails("rate 0");
  sampling->SetSamplingRate(0.1);
  sampling->SetFirstSample(sphere->GetNumberOfCells());
  fails("first sample out of range");
  sampling->SetFirstSample(-1);
  sampling->SetInputData(vtkSmartPointer<vtkPolyData>::New());
  fails("empty input");
  sampling->SetWeights(0.5, 0.2, 0.0, 0.0);
  sampling->SetInputData(sphere);
  fails("weights not summing to 1");
}

TEST(PartAwareSampling, EveryComponentIsSeeded)
{
  vtkNew<vtkAppendPolyData> append;
  append->AddInputData(Sphere(0.0));
  append->AddInputData(Sphere(5.0));
  append->Update();
  vtkNew<vtkPartAwareSampling> sampling;
  sampling->SetInputConnection(append->GetOutputPort());
  sampling->SetMetricToGeodesic();
  sampling->SetNumberOfSamples(1);
  ExpectUpdateError(sampling, "component");
  sampling->SetNumberOfSamples(10);
  EventCatcher events(sampling); // the "several components" warning of the metric
  sampling->Update();
  EXPECT_EQ(sampling->GetNumberOfComponents(), 2);
  const std::vector<double> faceId = CellValues(sampling->GetOutput(1), "FaceId");
  const double half = append->GetOutput()->GetNumberOfCells() / 2;
  ASSERT_EQ(faceId.size(), 10u);
  EXPECT_LT(faceId[0], half);
  EXPECT_GE(faceId[1], half);
  for (double d : CellValues(sampling->GetOutput(0), "PartAwareSampleDistance"))
    ASSERT_TRUE(std::isfinite(d));
}

namespace
{
struct PipelineRun
{
  std::vector<double> faceId, region, distance;
  vtkSmartPointer<vtkPolyData> tessellation;
  int skipped = 0;
};

/// T shape -> reference points -> VSI -> sampling (preset, 10 %) -> tessellation, with the ray
/// casting on `threads` threads; fresh filters every time.
PipelineRun RunTShape(int threads)
{
  Pipeline p(PARTAWARE_DATA_DIR "/t_shape.off", threads);
  vtkPartAwareSampling* sampling = p.sampling;
  vtkPartAwareSampleTessellation* tessellation = p.tessellation;
  tessellation->Update();
  PipelineRun run;
  run.faceId = CellValues(sampling->GetOutput(1), "FaceId");
  run.region = CellValues(sampling->GetOutput(0), "PartAwareSampleRegion");
  run.distance = CellValues(sampling->GetOutput(0), "PartAwareSampleDistance");
  run.tessellation = tessellation->GetOutput();
  run.skipped = tessellation->GetNumberOfSkippedVertices();
  return run;
}
} // namespace

TEST(PartAwareSampling, SameResultOnOneAndTwoThreads)
{
  const PipelineRun one = RunTShape(1), two = RunTShape(2);
  ASSERT_EQ(one.faceId.size(), 440u); // 10 % of 4400 faces
  EXPECT_EQ(one.faceId, two.faceId);
  EXPECT_EQ(one.region, two.region);
  ASSERT_EQ(one.region.size(), 4400u);
  ASSERT_EQ(one.distance.size(), 4400u);
  ASSERT_EQ(two.distance.size(), 4400u);
  for (size_t f = 0; f < one.distance.size(); ++f)
    EXPECT_NEAR(one.distance[f], two.distance[f], 1e-12);

  // the tessellation: one point per sample (at its face), triangles only, indices in range,
  // no degenerate or repeated triangle
  vtkPolyData* t = one.tessellation;
  ASSERT_EQ(t->GetNumberOfPoints(), 440);
  EXPECT_EQ(CellValues(t, "FaceId"), one.faceId);
  EXPECT_EQ(t->GetNumberOfPolys(), t->GetNumberOfCells());
  EXPECT_GT(t->GetNumberOfPolys(), 440); // a closed surface over V points has about 2V triangles
  std::set<std::array<vtkIdType, 3>> keys;
  vtkIdType npts;
  const vtkIdType* ids;
  for (vtkIdType c = 0; c < t->GetNumberOfCells(); ++c)
  {
    t->GetCellPoints(c, npts, ids);
    ASSERT_EQ(npts, 3);
    std::array<vtkIdType, 3> key = { ids[0], ids[1], ids[2] };
    for (vtkIdType id : key)
      EXPECT_TRUE(id >= 0 && id < 440);
    std::sort(key.begin(), key.end());
    EXPECT_TRUE(key[0] != key[1] && key[1] != key[2]);
    EXPECT_TRUE(keys.insert(key).second);
  }
  const auto [boundary, nonManifold] = DefectEdges(t);
  std::printf("T shape tessellation: %lld triangles, %d skipped vertices, %d boundary and %d "
              "non-manifold edges\n",
    static_cast<long long>(t->GetNumberOfCells()), one.skipped, boundary, nonManifold);
  EXPECT_EQ(one.skipped, 0); // measured: a closed manifold with 2V - 4 triangles
  EXPECT_EQ(boundary, 0);
  EXPECT_EQ(nonManifold, 0);
  EXPECT_EQ(t->GetNumberOfCells(), 2 * 440 - 4);
}

TEST(PartAwareSampleTessellation, FewDefectsOnAPsbMesh)
{
  const std::string psb = partaware::test::PsbDir();
  if (psb.empty())
    GTEST_SKIP() << "the Princeton Segmentation Benchmark folder (PARTAWARE_PSB_DIR) is absent";
  ASSERT_TRUE(std::ifstream(psb + "/off/1.off")) << psb << " has no off/1.off";
  Pipeline p(psb + "/off/1.off");
  vtkPartAwareSampleTessellation* tessellation = p.tessellation;
  tessellation->Update();
  const auto [boundary, nonManifold] = DefectEdges(tessellation->GetOutput());
  // measured on PSB 1 (941 samples, 2796 edges): 24 defect edges with the default (clipped)
  // VSI weighting, 17 (9 boundary, 8 non-manifold) with the global one, against 40 (25 and 15)
  // when 4+-region polygons were fan-triangulated from their lowest index
  EXPECT_LE(boundary + nonManifold, 30) << boundary << " boundary, " << nonManifold
                                        << " non-manifold edges";
  EXPECT_EQ(tessellation->GetOutput()->GetNumberOfPoints(), 941);
}

TEST(PartAwareSampleTessellation, InputWithoutSampleArraysIsAnError)
{
  vtkNew<vtkPartAwareSampleTessellation> tessellation;
  tessellation->SetInputData(Sphere());
  ExpectUpdateError(tessellation, "PartAwareSample");
  vtkNew<vtkPartAwareSampling> sampling;
  sampling->SetInputData(Sphere());
  sampling->SetMetricToGeodesic();
  sampling->Update();
  vtkNew<vtkPolyData> broken;
  broken->DeepCopy(sampling->GetOutput(0));
  broken->GetCellData()->GetArray("PartAwareSampleRegion")->SetTuple1(5, 1e6);
  tessellation->SetInputData(broken);
  EventCatcher events(tessellation);
  tessellation->Update();
  EXPECT_NE(events.errors.find("outside"), std::string::npos) << events.errors;
  EXPECT_EQ(tessellation->GetOutput()->GetNumberOfPoints(), 0);
}

TEST(PartAwareSampling, ProgressEventsAndAbort)
{
  vtkNew<vtkPartAwareSampling> sampling;
  sampling->SetInputData(Sphere());
  sampling->SetMetricToGeodesic();
  sampling->SetSamplingRate(0.5);
  ProgressWatch watch(sampling);
  sampling->Update();
  EXPECT_GT(watch.events, 50); // one per 1 % of the samples, plus the start and the end
  EXPECT_TRUE(watch.increasing);
  EXPECT_DOUBLE_EQ(watch.last, 1.0);
  // stopping half-way: a warning, no output
  watch.Reset(0.5);
  sampling->SetSamplingRate(0.4);
  EventCatcher events(sampling);
  sampling->Update();
  EXPECT_NE(events.warnings.find("Aborted"), std::string::npos) << events.warnings;
  EXPECT_LT(watch.highestBelowEnd, 0.6);
  EXPECT_EQ(sampling->GetOutput(1)->GetNumberOfPoints(), 0);
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 2, 20220817)
  EXPECT_TRUE(sampling->GetAbortOutput()); // the glue went through vtkAlgorithm::CheckAbort()
#endif
}

TEST(PartAwareSampling, ChangingTheCountDoesNotRebuildTheGraph)
{
  Pipeline p(PARTAWARE_DATA_DIR "/t_shape.off");
  vtkNew<CacheWatcher<vtkPartAwareSampling>> sampling;
  sampling->SetInputConnection(p.vsi->GetOutputPort(0));
  sampling->SetNumberOfSamples(30);
  sampling->Update();
  const std::vector<double> first30 = CellValues(sampling->GetOutput(1), "FaceId");
  ASSERT_EQ(first30.size(), 30u);
  ASSERT_EQ(sampling->Builds().mesh, 1);
  ASSERT_EQ(sampling->Builds().blend, 1);
  sampling->SetNumberOfSamples(60);
  sampling->Update();
  // the cached graph (mesh, VSI weights, blend) is reused
  EXPECT_EQ(sampling->Builds().mesh, 1);
  EXPECT_EQ(sampling->Builds().vsi, 1);
  EXPECT_EQ(sampling->Builds().blend, 1);
  const std::vector<double> first60 = CellValues(sampling->GetOutput(1), "FaceId");
  ASSERT_EQ(first60.size(), 60u);
  // max-min is greedy: the first 30 of 60 samples are the 30 samples
  EXPECT_EQ(std::vector<double>(first60.begin(), first60.begin() + 30), first30);
}

// The tessellation is one core call with no abort point inside: progress is reported after it
// and at the end.
TEST(PartAwareSampleTessellation, ProgressEvents)
{
  vtkNew<vtkPartAwareSampling> sampling;
  sampling->SetInputData(Sphere());
  sampling->SetMetricToGeodesic();
  sampling->SetNumberOfSamples(40);
  vtkNew<vtkPartAwareSampleTessellation> tessellation;
  tessellation->SetInputConnection(sampling->GetOutputPort(0));
  ProgressWatch watch(tessellation);
  tessellation->Update();
  partaware::test::ExpectProgressToTheEnd(watch);
  EXPECT_EQ(tessellation->GetOutput()->GetNumberOfPoints(), 40);
}
