// vtkPartAwareReferencePoints and vtkPartAwareVolumetricShapeImage as filters: progress events
// and abort, and the VTK-locator ray backend against Embree through the pipeline.
#include "vtkPartAwareOFFReader.h"
#include "vtkPartAwareReferencePoints.h"
#include "vtkPartAwareVolumetricShapeImage.h"

#include "PartAwareTestUtilities.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

using partaware::test::EventCatcher;
using partaware::test::ProgressWatch;

namespace
{
/// Runs `filter` with progress watched: many increasing events ending at 1; then again aborting
/// past `abortAt` after `change` made it re-run: an "Aborted" warning and an empty output.
template <class Filter, class Change>
void ExpectProgressAndAbort(Filter* filter, double abortAt, Change change)
{
  ProgressWatch watch(filter);
  filter->Update();
  EXPECT_GT(watch.events, 10);
  EXPECT_TRUE(watch.increasing);
  EXPECT_DOUBLE_EQ(watch.last, 1.0);
  EXPECT_GT(filter->GetOutput(0)->GetNumberOfCells(), 0);
  watch.Reset(abortAt);
  change();
  EventCatcher events(filter);
  filter->Update();
  EXPECT_NE(events.warnings.find("Aborted"), std::string::npos) << events.warnings;
  EXPECT_FALSE(events.HasError()) << events.errors;
  EXPECT_LT(watch.highestBelowEnd, abortAt + 0.2);
  EXPECT_EQ(filter->GetOutput(0)->GetNumberOfCells(), 0);
}

/// Largest absolute difference of two cell arrays of the same shape (infinity if they differ).
double LargestDifference(vtkDataArray* a, vtkDataArray* b)
{
  if (!a || !b || a->GetNumberOfTuples() != b->GetNumberOfTuples() ||
    a->GetNumberOfComponents() != b->GetNumberOfComponents() || a->GetNumberOfTuples() == 0)
    return INFINITY;
  double worst = 0.0;
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
    for (int c = 0; c < a->GetNumberOfComponents(); ++c)
      worst = std::max(worst, std::abs(a->GetComponent(i, c) - b->GetComponent(i, c)));
  return worst;
}
} // namespace

TEST(PartAwareReferencePoints, ProgressEventsAndAbort)
{
  vtkNew<vtkPartAwareOFFReader> reader;
  reader->SetFileName(PARTAWARE_DATA_DIR "/t_shape.off");
  vtkNew<vtkPartAwareReferencePoints> refs;
  refs->SetInputConnection(reader->GetOutputPort());
  ExpectProgressAndAbort(refs.Get(), 0.4, [&] { refs->SetNumberOfRays(15); });
}

TEST(PartAwareVolumetricShapeImage, ProgressEventsAndAbort)
{
  vtkNew<vtkPartAwareOFFReader> reader;
  reader->SetFileName(PARTAWARE_DATA_DIR "/t_shape.off");
  vtkNew<vtkPartAwareReferencePoints> refs;
  refs->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkPartAwareVolumetricShapeImage> vsi;
  vsi->SetInputConnection(refs->GetOutputPort(0));
  refs->Update();
  ExpectProgressAndAbort(vsi.Get(), 0.4, [&] { vsi->SetNumberOfDirections(50); });
}

// The same pipeline with each ray caster: both find the same first hits, so the shape diameters,
// reference points and VSIs agree closely (the backends differ only in rounding at the hits).
TEST(PartAwareRayFilters, VtkLocatorBackendMatchesEmbree)
{
  vtkNew<vtkPartAwareOFFReader> reader;
  reader->SetFileName(PARTAWARE_DATA_DIR "/t_shape.off");
  vtkNew<vtkPartAwareReferencePoints> refs[2];
  vtkNew<vtkPartAwareVolumetricShapeImage> vsi[2];
  for (int b = 0; b < 2; ++b)
  {
    refs[b]->SetInputConnection(reader->GetOutputPort());
    refs[b]->SetNumberOfRays(7);
    vsi[b]->SetInputConnection(refs[b]->GetOutputPort(0));
    vsi[b]->SetNumberOfDirections(20);
  }
  refs[1]->SetRayCastingBackendToVTKLocator();
  vsi[1]->SetRayCastingBackendToVTKLocator();
  EXPECT_EQ(refs[1]->GetRayCastingBackend(), vtkPartAwareAlgorithm::VTK_LOCATOR);
  for (int b = 0; b < 2; ++b)
  {
    EventCatcher events(vsi[b]);
    vsi[b]->Update();
    EXPECT_FALSE(events.HasError()) << events.errors;
  }
  vtkCellData* embree = vsi[0]->GetOutput(0)->GetCellData();
  vtkCellData* locator = vsi[1]->GetOutput(0)->GetCellData();
  ASSERT_NE(embree->GetArray("ShapeDiameter"), nullptr);
  ASSERT_EQ(embree->GetArray("ShapeDiameter")->GetNumberOfTuples(), 4400);
  const double sdf =
    LargestDifference(embree->GetArray("ShapeDiameter"), locator->GetArray("ShapeDiameter"));
  const double points =
    LargestDifference(embree->GetArray("ReferencePoint"), locator->GetArray("ReferencePoint"));
  const double images = LargestDifference(
    embree->GetArray("VolumetricShapeImage"), locator->GetArray("VolumetricShapeImage"));
  std::printf("  largest differences, locator vs Embree: diameter %g, reference point %g, VSI %g\n",
    sdf, points, images);
  // the T is 3 x 1 x 3 with mesh edges of 0.1: a different hit would differ by 0.1 or more.
  // Measured 7.8e-8, 1.5e-8 and 2.3e-6 (the VSI holds squared reaches in floats).
  EXPECT_LT(sdf, 1e-6);
  EXPECT_LT(points, 1e-6);
  EXPECT_LT(images, 1e-4);
}
