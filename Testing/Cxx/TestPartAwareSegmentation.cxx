// vtkPartAwareSegmentation: both methods cut the T shape into its post and bar through the full
// pipeline, the fuzzy method's arrays, the same result on 1 and 2 threads, and progress events
// and abort for both methods.
#include "vtkPartAwareOFFReader.h"
#include "vtkPartAwareReferencePoints.h"
#include "vtkPartAwareSegmentation.h"
#include "vtkPartAwareVolumetricShapeImage.h"

#include "PartAwareTestUtilities.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDataObject.h>
#include <vtkDoubleArray.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <vector>

using partaware::test::EventCatcher;
using partaware::test::ProgressWatch;

namespace
{
/// The T shape (post along z from 0 to 2, bar on top from 2 to 3) -> reference points -> VSI.
struct TShapeVsi
{
  TShapeVsi()
  {
    reader->SetFileName(PARTAWARE_DATA_DIR "/t_shape.off");
    refs->SetInputConnection(reader->GetOutputPort());
    vsi->SetInputConnection(refs->GetOutputPort(0));
  }
  vtkNew<vtkPartAwareOFFReader> reader;
  vtkNew<vtkPartAwareReferencePoints> refs;
  vtkNew<vtkPartAwareVolumetricShapeImage> vsi;
};

std::vector<int> Labels(vtkPolyData* mesh, const char* name = "PartId")
{
  std::vector<int> labels;
  vtkDataArray* a = mesh->GetCellData()->GetArray(name);
  for (vtkIdType i = 0; a && i < a->GetNumberOfTuples(); ++i)
    labels.push_back(static_cast<int>(a->GetTuple1(i)));
  return labels;
}

/// Whether face `f` of the T lies on the post (|x|, |y| <= 0.5, z <= 2), else on the bar.
bool OnPost(vtkPolyData* mesh, vtkIdType f)
{
  double b[6];
  mesh->GetCellBounds(f, b);
  const double e = 1e-9;
  return b[5] <= 2.0 + e && std::abs(b[0]) <= 0.5 + e && std::abs(b[1]) <= 0.5 + e &&
    std::abs(b[2]) <= 0.5 + e && std::abs(b[3]) <= 0.5 + e;
}

/// Labels 0 and 1 on the T's 4400 faces; returns the share of faces whose part is the post's or
/// the bar's, for the better of the two ways to name the parts (1 = exactly post and bar).
double PostAndBarAgreement(vtkPolyData* mesh, const std::vector<int>& labels)
{
  EXPECT_EQ(labels.size(), 4400u);
  EXPECT_EQ(std::set<int>(labels.begin(), labels.end()), (std::set<int>{ 0, 1 }));
  if (labels.size() != static_cast<size_t>(mesh->GetNumberOfCells()))
    return 0.0;
  vtkIdType same = 0;
  for (vtkIdType f = 0; f < mesh->GetNumberOfCells(); ++f)
    same += (labels[f] == 1) == OnPost(mesh, f);
  const double n = static_cast<double>(labels.size());
  return std::max(same / n, 1.0 - same / n);
}
} // namespace

// Measured agreement with the post/bar split (PostAndBarAgreement): spectral with the default
// (segmentation) metric 0.9927, bound 0.98; fuzzy with geodesic-angular weights (0.1, 0.9)
// 0.8605, bound 0.85: it keeps 95 % of the post in one part but puts 20 % of the bar with it
// (with the segmentation metric it agrees on only about 0.7). Re-measure with
//   ctest -R Filters.PartAwareSegmentation.BothMethods -V
TEST(PartAwareSegmentation, BothMethodsSplitTheTIntoPostAndBar)
{
  TShapeVsi p;
  for (const int method : { vtkPartAwareSegmentation::SPECTRAL, vtkPartAwareSegmentation::FUZZY })
  {
    const bool fuzzy = method == vtkPartAwareSegmentation::FUZZY;
    SCOPED_TRACE(fuzzy ? "fuzzy" : "spectral");
    vtkNew<vtkPartAwareSegmentation> seg;
    seg->SetInputConnection(p.vsi->GetOutputPort(0));
    seg->SetMethod(method);
    seg->SetNumberOfParts(2);
    if (fuzzy)
      seg->SetWeights(0.1, 0.9, 0.0, 0.0);
    EventCatcher events(seg);
    seg->Update();
    EXPECT_FALSE(events.HasError()) << events.errors;
    EXPECT_EQ(seg->GetNumberOfPartsFound(), 2);
    vtkPolyData* out = seg->GetOutput();
    const double agreement = PostAndBarAgreement(out, Labels(out));
    std::printf("  %s: %.4f of the faces agree with the post/bar split\n",
      fuzzy ? "fuzzy" : "spectral", agreement);
    EXPECT_GE(agreement, fuzzy ? 0.85 : 0.98);
    EXPECT_STREQ(out->GetCellData()->GetScalars()->GetName(), "PartId");
    // the input's arrays pass through
    EXPECT_NE(out->GetCellData()->GetArray("VolumetricShapeImage"), nullptr);
    EXPECT_EQ(out->GetCellData()->GetArray("PartMembership") != nullptr, fuzzy);
    EXPECT_EQ(out->GetCellData()->GetArray("FuzzyRegion") != nullptr, fuzzy);
  }
}

TEST(PartAwareSegmentation, FuzzyMembershipsAndRegion)
{
  TShapeVsi p;
  vtkNew<vtkPartAwareSegmentation> seg;
  seg->SetInputConnection(p.vsi->GetOutputPort(0));
  seg->SetMethodToFuzzy();
  seg->SetNumberOfParts(2);
  seg->Update();
  vtkPolyData* out = seg->GetOutput();
  const std::vector<int> labels = Labels(out);
  vtkDataArray* membership = out->GetCellData()->GetArray("PartMembership");
  vtkDataArray* region = out->GetCellData()->GetArray("FuzzyRegion");
  ASSERT_NE(membership, nullptr);
  ASSERT_NE(region, nullptr);
  ASSERT_EQ(membership->GetNumberOfComponents(), 2);
  ASSERT_EQ(membership->GetNumberOfTuples(), 4400);
  ASSERT_EQ(region->GetNumberOfTuples(), 4400);
  vtkIdType inRegion = 0, crispAgree = 0, crisp = 0;
  for (vtkIdType f = 0; f < 4400; ++f)
  {
    const double p0 = membership->GetComponent(f, 0), p1 = membership->GetComponent(f, 1);
    EXPECT_NEAR(p0 + p1, 1.0, 1e-9) << f;
    EXPECT_TRUE(p0 >= 0 && p1 >= 0) << f;
    const double r = region->GetTuple1(f);
    EXPECT_TRUE(r == 0 || r == 1) << f;
    inRegion += r == 1;
    if (r == 0)
    {
      ++crisp;
      crispAgree += (p0 > p1 ? 0 : 1) == labels[f];
    }
  }
  EXPECT_EQ(inRegion, seg->GetNumberOfFuzzyFaces());
  EXPECT_GT(inRegion, 0);
  EXPECT_LT(inRegion, 4400 / 2);
  EXPECT_GT(seg->GetFuzzyAreaFraction(), 0.0);
  EXPECT_LT(seg->GetFuzzyAreaFraction(), 0.5);
  // outside the fuzzy region a face lies in its most probable part (small islands merged into a
  // neighbour aside)
  EXPECT_GT(crispAgree, crisp * 99 / 100) << crispAgree << " of " << crisp;
}

TEST(PartAwareSegmentation, SameResultOnOneAndTwoThreads)
{
  TShapeVsi p;
  for (const int method : { vtkPartAwareSegmentation::SPECTRAL, vtkPartAwareSegmentation::FUZZY })
  {
    SCOPED_TRACE(method);
    std::vector<int> result[2];
    for (const int threads : { 1, 2 })
    {
      vtkNew<vtkPartAwareSegmentation> seg;
      seg->SetInputConnection(p.vsi->GetOutputPort(0));
      seg->SetMethod(method);
      seg->SetNumberOfParts(3);
      seg->SetNumberOfThreads(threads);
      seg->Update();
      result[threads - 1] = Labels(seg->GetOutput());
    }
    ASSERT_EQ(result[0].size(), 4400u);
    EXPECT_EQ(result[0], result[1]);
  }
}

TEST(PartAwareSegmentation, ProgressEventsAndAbort)
{
  TShapeVsi p;
  p.vsi->Update();
  for (const int method : { vtkPartAwareSegmentation::SPECTRAL, vtkPartAwareSegmentation::FUZZY })
  {
    SCOPED_TRACE(method);
    vtkNew<vtkPartAwareSegmentation> seg;
    seg->SetInputConnection(p.vsi->GetOutputPort(0));
    seg->SetMethod(method);
    seg->SetNumberOfParts(2);
    ProgressWatch watch(seg);
    seg->Update();
    EXPECT_GT(watch.events, 4);
    EXPECT_TRUE(watch.increasing);
    EXPECT_DOUBLE_EQ(watch.last, 1.0);
    // stopping early: a warning, no output
    watch.Reset(0.3);
    seg->SetNumberOfParts(3);
    EventCatcher events(seg);
    seg->Update();
    EXPECT_NE(events.warnings.find("Aborted"), std::string::npos) << events.warnings;
    EXPECT_LT(watch.highestBelowEnd, 0.9);
    EXPECT_EQ(seg->GetOutput()->GetNumberOfCells(), 0);
  }
}

TEST(PartAwareSegmentation, AutomaticKReadsTheShapeDiametersOfTheInput)
{
  // Without NumberOfParts the spectral method chooses k from the boundary scores and from the
  // part walls, whose thickness term reads the input's shape diameters (the "ShapeDiameter"
  // array of vtkPartAwareReferencePoints, or the array set as input array 1). The result is
  // the segmentation into the k found. Diameters that grow steeply along a direction oblique to
  // the T make every wall between two parts strong (their mean log diameters differ unless
  // their centres have the same height along it), so k rises to MaxParts; without the array
  // the filter warns and the walls see the creases only.
  TShapeVsi p;
  p.vsi->Update();
  const auto run = [&](vtkPolyData* input, int parts, const char* diameters, std::string& warnings) {
    vtkNew<vtkPartAwareSegmentation> seg;
    seg->SetInputData(input);
    seg->SetNumberOfParts(parts);
    seg->SetMaxParts(5);
    seg->SetNumberOfLandmarks(100);
    if (diameters)
      seg->SetInputArrayToProcess(1, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, diameters);
    EventCatcher events(seg);
    seg->Update();
    EXPECT_FALSE(events.HasError()) << events.errors;
    warnings = events.warnings;
    return std::make_pair(seg->GetNumberOfPartsFound(), Labels(seg->GetOutput()));
  };
  vtkNew<vtkPolyData> steep;
  steep->ShallowCopy(p.vsi->GetOutput());
  vtkNew<vtkDoubleArray> height;
  height->SetName("Steep");
  for (vtkIdType f = 0; f < steep->GetNumberOfCells(); ++f)
  {
    double b[6];
    steep->GetCellBounds(f, b);
    const double x = 0.5 * (b[0] + b[1]), y = 0.5 * (b[2] + b[3]), z = 0.5 * (b[4] + b[5]);
    height->InsertNextValue(std::exp(3.0 * (x + 1.7 * y + 2.9 * z)));
  }
  steep->GetCellData()->AddArray(height);
  std::string warnings;
  const auto withSdf = run(p.vsi->GetOutput(), 0, nullptr, warnings);
  EXPECT_TRUE(warnings.empty()) << warnings;
  std::string ignored;
  EXPECT_EQ(run(p.vsi->GetOutput(), withSdf.first, nullptr, ignored).second, withSdf.second);
  const auto withSteep = run(steep, 0, "Steep", warnings);
  EXPECT_TRUE(warnings.empty()) << warnings;
  EXPECT_EQ(withSteep.first, 5);
  vtkNew<vtkPolyData> bare;
  bare->ShallowCopy(steep);
  vtkNew<vtkCellData> none;
  none->PassData(steep->GetCellData());
  none->RemoveArray("ShapeDiameter");
  none->RemoveArray("Steep");
  bare->GetCellData()->ShallowCopy(none);
  const auto without = run(bare, 0, nullptr, warnings);
  EXPECT_NE(warnings.find("ShapeDiameter"), std::string::npos) << warnings;
  EXPECT_LT(without.first, 5);
  std::printf("  automatic k on the T: %d with its diameters, %d with steep ones, %d without\n",
    withSdf.first, withSteep.first, without.first);
}
