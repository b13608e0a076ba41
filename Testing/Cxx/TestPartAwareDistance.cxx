// vtkPartAwareDistance: metric invariants through the pipeline, caching, and bad input.
#include "vtkPartAwareDistance.h"
#include "vtkPartAwareReferencePoints.h"
#include "vtkPartAwareVolumetricShapeImage.h"

#include "PartAwareTestUtilities.h"

#include <vtkAppendPolyData.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSphereSource.h>

#include <gtest/gtest.h>

#include <cmath>

using partaware::test::EventCatcher;
using partaware::test::ExpectUpdateError;

namespace
{
vtkSmartPointer<vtkPolyData> Sphere(double radius = 1.0, double cx = 0.0)
{
  vtkNew<vtkSphereSource> s;
  s->SetRadius(radius);
  s->SetCenter(cx, 0, 0);
  s->SetThetaResolution(40);
  s->SetPhiResolution(30);
  s->Update();
  return s->GetOutput();
}

std::vector<double> Distances(vtkPartAwareDistance* f)
{
  f->Update();
  vtkDataArray* a = f->GetOutput()->GetCellData()->GetArray("PartAwareDistance");
  std::vector<double> d;
  if (!a)
    return d;
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
    d.push_back(a->GetTuple1(i));
  return d;
}
} // namespace

TEST(PartAwareDistance, GeodesicMetricInvariantsOnSphere)
{
  vtkNew<vtkPartAwareDistance> f;
  f->SetInputData(Sphere());
  f->SetMetricToGeodesic();
  const int faces[] = { 0, 100, 555, 1200, 2000 };
  std::vector<std::vector<double>> d;
  for (int s : faces)
  {
    f->SetSourceFace(s);
    d.push_back(Distances(f));
    ASSERT_FALSE(d.back().empty());
    EXPECT_EQ(d.back()[s], 0.0);
  }
  for (size_t a = 0; a < d.size(); ++a)
    for (size_t b = 0; b < d.size(); ++b)
    {
      EXPECT_NEAR(d[a][faces[b]], d[b][faces[a]], 1e-12);
      for (size_t c = 0; c < d.size(); ++c)
        EXPECT_LE(d[a][faces[c]], d[a][faces[b]] + d[b][faces[c]] + 1e-12);
    }
  // the point array exists and interpolates the cell values
  vtkDataArray* p = f->GetOutput()->GetPointData()->GetArray("PartAwareDistance");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->GetNumberOfTuples(), f->GetOutput()->GetNumberOfPoints());
}

TEST(PartAwareDistance, MultipleSourcesGiveTheMinimum)
{
  vtkNew<vtkPartAwareDistance> f;
  f->SetInputData(Sphere());
  f->SetMetricToGeodesic();
  f->SetSourceFace(10);
  const std::vector<double> a = Distances(f);
  f->SetSourceFace(900);
  const std::vector<double> b = Distances(f);
  f->SetSourceFace(10);
  f->AddSourceFace(900);
  const std::vector<double> both = Distances(f);
  for (size_t i = 0; i < a.size(); ++i)
    EXPECT_DOUBLE_EQ(both[i], std::min(a[i], b[i]));
}

TEST(PartAwareDistance, BadParametersAndMissingArraysAreErrors)
{
  vtkNew<vtkPartAwareDistance> f;
  f->SetInputData(Sphere());
  {
    // default weights are the paper's segmentation setting: gamma > 0 needs the VSI array
    ExpectUpdateError(f, "VolumetricShapeImage");
  }
  {
    f->SetWeights(0.5, 0.4, 0.0, 0.0);
    EventCatcher events(f);
    f->Update();
    EXPECT_NE(events.errors.find("Weights (0.5, 0.4, 0, 0) must each lie in [0, 1] and sum to 1"),
      std::string::npos)
      << events.errors;
    EXPECT_EQ(f->GetOutput()->GetNumberOfCells(), 0) << "no output for an invalid blend";
  }
  {
    f->SetMetricToGeodesic();
    f->SetSourceFace(1000000);
    ExpectUpdateError(f, "outside");
  }
  {
    vtkNew<vtkPartAwareDistance> g;
    g->SetInputData(vtkNew<vtkPolyData>().GetPointer());
    EventCatcher events(g);
    g->Update();
    EXPECT_TRUE(events.HasError());
  }
  {
    // out-of-range weights are an error at update time, never clamped into a valid blend
    f->SetWeights(1.5, -0.5, 0.0, 0.0);
    EventCatcher events(f);
    f->Update();
    EXPECT_NE(events.errors.find("Weights (1.5, -0.5, 0, 0)"), std::string::npos)
      << events.errors;
  }
}

TEST(PartAwareDistance, DisconnectedComponentsAreUnreachable)
{
  vtkNew<vtkAppendPolyData> append;
  append->AddInputData(Sphere(1.0, 0.0));
  append->AddInputData(Sphere(1.0, 5.0));
  append->Update();
  vtkNew<vtkPartAwareDistance> f;
  f->SetInputConnection(append->GetOutputPort());
  f->SetMetricToGeodesic();
  EventCatcher events(f);
  const std::vector<double> d = Distances(f);
  const vtkIdType half = append->GetOutput()->GetNumberOfCells() / 2;
  EXPECT_EQ(f->GetNumberOfUnreachableFaces(), half);
  EXPECT_TRUE(std::isinf(d.back()));
  EXPECT_TRUE(std::isfinite(d.front()));
  EXPECT_NE(events.warnings.find("components"), std::string::npos) << events.warnings;
}

TEST(PartAwareDistance, QuadsAreTriangulatedWithAWarning)
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetResolution(10, 10);
  vtkNew<vtkPartAwareDistance> f;
  f->SetInputConnection(plane->GetOutputPort());
  f->SetMetricToGeodesic();
  EventCatcher events(f);
  const std::vector<double> d = Distances(f);
  EXPECT_FALSE(events.HasError()) << events.errors;
  EXPECT_TRUE(events.HasWarning());
  EXPECT_EQ(d.size(), 200u);
}

/// Sphere -> reference points -> VSIs, the input of the part-aware distance.
struct SphereVsiPipeline
{
  vtkNew<vtkSphereSource> sphere;
  vtkNew<vtkPartAwareReferencePoints> refs;
  vtkNew<vtkPartAwareVolumetricShapeImage> vsi;
  SphereVsiPipeline()
  {
    sphere->SetThetaResolution(40);
    sphere->SetPhiResolution(30);
    refs->SetInputConnection(sphere->GetOutputPort());
    vsi->SetInputConnection(refs->GetOutputPort());
  }
};

TEST(PartAwareDistance, FullPartAwarePipelineOnSphere)
{
  SphereVsiPipeline p;
  vtkPartAwareReferencePoints* refs = p.refs;
  vtkSphereSource* sphere = p.sphere;
  vtkNew<vtkPartAwareDistance> f;
  f->SetInputConnection(p.vsi->GetOutputPort());
  f->SetMetricToSegmentation();
  EventCatcher events(f);
  const std::vector<double> d = Distances(f);
  EXPECT_FALSE(events.HasError()) << events.errors;
  ASSERT_EQ(d.size(), static_cast<size_t>(sphere->GetOutput()->GetNumberOfCells()));
  EXPECT_EQ(d[0], 0.0);
  for (double v : d)
    EXPECT_TRUE(std::isfinite(v) && v >= 0);
  // changing only the source must not re-run the ray casting upstream
  const vtkMTimeType refsTime = refs->GetOutput()->GetMTime();
  f->SetSourceFace(7);
  Distances(f);
  EXPECT_EQ(refs->GetOutput()->GetMTime(), refsTime);
}

TEST(PartAwareDistance, VsiWeightingRules)
{
  vtkNew<vtkPartAwareDistance> f;
  EXPECT_EQ(f->GetVsiWeighting(), vtkPartAwareMetricFilter::CLIPPED);
  f->SetVsiWeighting(9);
  EXPECT_EQ(f->GetVsiWeighting(), vtkPartAwareMetricFilter::MEDIAN) << "clamped";
  f->SetVsiWeightingToGlobal();
  EXPECT_EQ(f->GetVsiWeighting(), vtkPartAwareMetricFilter::GLOBAL);
  f->SetVsiWeightingToMedian();
  EXPECT_EQ(f->GetVsiWeighting(), vtkPartAwareMetricFilter::MEDIAN);
  f->SetVsiWeightingToClipped();

  SphereVsiPipeline p;
  vtkPartAwareReferencePoints* refs = p.refs;
  f->SetInputConnection(p.vsi->GetOutputPort());
  f->SetWeights(0.0, 0.0, 1.0, 0.0);
  f->SetSourceFace(3);
  EventCatcher events(f);
  const std::vector<double> base = Distances(f);
  ASSERT_FALSE(events.HasError()) << events.errors;
  const vtkMTimeType refsTime = refs->GetOutput()->GetMTime();

  // each rule reaches the VSI weights (the cached graph is rebuilt), and going back restores
  // the result exactly
  f->SetVsiWeightingToGlobal();
  const std::vector<double> global = Distances(f);
  f->SetVsiWeightingToMedian();
  const std::vector<double> median = Distances(f);
  EXPECT_NE(global, base);
  EXPECT_NE(median, base);
  EXPECT_NE(median, global);
  f->SetVsiWeightingToClipped();
  EXPECT_EQ(Distances(f), base);
  // none of this re-ran the ray casting upstream
  EXPECT_EQ(refs->GetOutput()->GetMTime(), refsTime);
  EXPECT_FALSE(events.HasError()) << events.errors;
}
