// vtkPartAwareShapeDistribution (paper §5.4): the output table, the part-aware descriptor of the
// T shape against a rotated, scaled and subdivided copy and against the snake, face-order
// invariance, thread-count independence, components, progress and bad input.
#include "vtkPartAwareOFFReader.h"
#include "vtkPartAwareReferencePoints.h"
#include "vtkPartAwareShapeDistribution.h"
#include "vtkPartAwareVolumetricShapeImage.h"

#include "PartAwareTestUtilities.h"
#include "ShapeDistributionInternal.h"

#include <vtkAppendPolyData.h>
#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkLinearSubdivisionFilter.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSphereSource.h>
#include <vtkTable.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkTriangleFilter.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <string>
#include <vector>

using partaware::test::EventCatcher;
using partaware::test::ExpectUpdateError;
using partaware::test::ProgressWatch;

namespace
{

std::string DataFile(const char* name)
{
  return std::string(PARTAWARE_DATA_DIR) + "/" + name;
}

vtkSmartPointer<vtkPolyData> ReadOff(const std::string& path)
{
  vtkNew<vtkPartAwareOFFReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkSmartPointer<vtkPolyData> pd = reader->GetOutput();
  return pd;
}

/// The rotated (oblique axis), 2.5x scaled, translated and linearly subdivided copy.
vtkSmartPointer<vtkPolyData> TransformedCopy(vtkPolyData* mesh)
{
  vtkNew<vtkTransform> t;
  t->Translate(4, -2, 1);
  t->RotateWXYZ(50, 1, 2, -0.5);
  t->Scale(2.5, 2.5, 2.5);
  vtkNew<vtkTransformPolyDataFilter> move;
  move->SetInputData(mesh);
  move->SetTransform(t);
  vtkNew<vtkLinearSubdivisionFilter> subdivide;
  subdivide->SetInputConnection(move->GetOutputPort());
  subdivide->SetNumberOfSubdivisions(1);
  subdivide->Update();
  vtkSmartPointer<vtkPolyData> out = subdivide->GetOutput();
  return out;
}

/// The same mesh with its triangles in a shuffled order (fixed seed).
vtkSmartPointer<vtkPolyData> ShuffledCells(vtkPolyData* mesh)
{
  std::vector<vtkIdType> order(mesh->GetNumberOfCells());
  std::iota(order.begin(), order.end(), 0);
  std::mt19937 engine(5);
  std::shuffle(order.begin(), order.end(), engine);
  vtkNew<vtkCellArray> polys;
  for (vtkIdType c : order)
  {
    vtkIdType npts;
    const vtkIdType* ids;
    mesh->GetCellPoints(c, npts, ids);
    polys->InsertNextCell(npts, ids);
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(mesh->GetPoints());
  out->SetPolys(polys);
  return out;
}

struct Histogram
{
  std::vector<double> frequency, centers;
  bool ok = false;
  std::string errors, warnings;
  vtkIdType skipped = 0;
};

/// The three descriptors the tests compare: the filter's metric (retrieval, part-aware), the
/// geodesic metric, and Osada's D2.
enum Descriptor
{
  PART_AWARE,
  GEODESIC,
  EUCLIDEAN_D2
};

/// Runs the descriptor on `mesh` (with reference points and VSIs for PART_AWARE).
Histogram Describe(vtkPolyData* mesh, int descriptor, int threads = 0, int samples = 512)
{
  vtkNew<vtkPartAwareReferencePoints> refs;
  refs->SetInputData(mesh);
  refs->SetNumberOfThreads(threads);
  vtkNew<vtkPartAwareVolumetricShapeImage> vsi;
  vsi->SetInputConnection(refs->GetOutputPort(0));
  vsi->SetNumberOfThreads(threads);
  vtkNew<vtkPartAwareShapeDistribution> sd;
  if (descriptor == PART_AWARE)
    sd->SetInputConnection(vsi->GetOutputPort(0));
  else
    sd->SetInputData(mesh);
  if (descriptor == GEODESIC)
    sd->SetMetricToGeodesic();
  sd->SetDescriptor(descriptor == EUCLIDEAN_D2 ? vtkPartAwareShapeDistribution::EUCLIDEAN_D2
                                               : vtkPartAwareShapeDistribution::METRIC);
  sd->SetNumberOfThreads(threads);
  sd->SetNumberOfSamples(samples);
  EventCatcher events(sd);
  sd->Update();
  Histogram h;
  h.errors = events.errors;
  h.warnings = events.warnings;
  h.skipped = sd->GetNumberOfSkippedPairs();
  vtkTable* table = sd->GetOutputTable();
  if (!table || events.HasError())
    return h;
  vtkDataArray* f = vtkDataArray::SafeDownCast(table->GetColumnByName("Frequency"));
  vtkDataArray* c = vtkDataArray::SafeDownCast(table->GetColumnByName("BinCenter"));
  if (!f || !c)
    return h;
  for (vtkIdType i = 0; i < f->GetNumberOfTuples(); ++i)
  {
    h.frequency.push_back(f->GetTuple1(i));
    h.centers.push_back(c->GetTuple1(i));
  }
  h.ok = true;
  return h;
}

double Emd(const Histogram& a, const Histogram& b)
{
  return partaware::CompareHistograms(
    a.frequency, b.frequency, partaware::HistogramMetric::EMD, 4.0 / 64);
}

} // namespace

TEST(PartAwareShapeDistribution, OutputTable)
{
  vtkSmartPointer<vtkPolyData> t = ReadOff(DataFile("t_shape.off"));
  vtkNew<vtkPartAwareShapeDistribution> sd;
  EXPECT_EQ(sd->GetDescriptor(), vtkPartAwareShapeDistribution::METRIC);
  EXPECT_EQ(sd->GetMetric(), vtkPartAwareMetricFilter::RETRIEVAL); // the retrieval preset
  EXPECT_DOUBLE_EQ(sd->GetWeights()[0], 0.02);
  EXPECT_DOUBLE_EQ(sd->GetWeights()[2], 0.98);
  EXPECT_EQ(sd->GetNumberOfSamples(), 512);
  EXPECT_EQ(sd->GetNumberOfBins(), 64);
  sd->SetInputData(t);
  sd->SetMetricToGeodesic();
  sd->SetNumberOfBins(20);
  sd->SetNumberOfSamples(100);
  ProgressWatch watch(sd);
  sd->Update();
  vtkTable* table = sd->GetOutputTable();
  ASSERT_NE(table, nullptr);
  ASSERT_EQ(table->GetNumberOfRows(), 20);
  ASSERT_EQ(table->GetNumberOfColumns(), 2);
  vtkDataArray* f = vtkDataArray::SafeDownCast(table->GetColumnByName("Frequency"));
  vtkDataArray* c = vtkDataArray::SafeDownCast(table->GetColumnByName("BinCenter"));
  ASSERT_TRUE(f && c);
  double sum = 0;
  for (vtkIdType i = 0; i < 20; ++i)
  {
    sum += f->GetTuple1(i);
    EXPECT_GE(f->GetTuple1(i), 0.0);
    EXPECT_NEAR(c->GetTuple1(i), (i + 0.5) * 4.0 / 20, 1e-12);
  }
  EXPECT_NEAR(sum, 1.0, 1e-12);
  EXPECT_EQ(sd->GetNumberOfPairs(), 100 * 99 / 2);
  EXPECT_EQ(sd->GetNumberOfSkippedPairs(), 0);
  EXPECT_GT(sd->GetMeanDistance(), 0.0);
  vtkDataArray* mean = table->GetFieldData()->GetArray("MeanDistance");
  ASSERT_NE(mean, nullptr);
  EXPECT_DOUBLE_EQ(mean->GetTuple1(0), sd->GetMeanDistance());
  ASSERT_NE(table->GetFieldData()->GetArray("NumberOfPairs"), nullptr);
  EXPECT_EQ(table->GetFieldData()->GetArray("NumberOfPairs")->GetTuple1(0), 4950);
  EXPECT_GT(watch.events, 2);
  EXPECT_TRUE(watch.increasing);
  EXPECT_DOUBLE_EQ(watch.last, 1.0);
}

TEST(PartAwareShapeDistribution, TransformedCopyIsCloseAndAnotherShapeFar)
{
  // Each descriptor (part-aware with ray-cast VSIs, geodesic, D2) of the T against its rotated,
  // 2.5x scaled, subdivided copy and against the snake. Measured (EMD in means, S = 512):
  // copy 0.007 / 0.005 / 0.005, snake 0.31 / 0.16 / 0.16; two seeds on one mesh differ by
  // about 0.01 (sampling noise, see TestShapeDistribution). Rotation and scale vanish after the
  // mean normalisation; the subdivided copy's VSIs are cast from other centroids, which stays
  // within the noise. Bound 0.03 (3x the noise); the snake must be more than 4x farther.
  vtkSmartPointer<vtkPolyData> t = ReadOff(DataFile("t_shape.off"));
  vtkSmartPointer<vtkPolyData> copy = TransformedCopy(t);
  ASSERT_EQ(copy->GetNumberOfCells(), 4 * t->GetNumberOfCells());
  vtkSmartPointer<vtkPolyData> snake = ReadOff(DataFile("snake.off"));
  for (int descriptor : { PART_AWARE,
         GEODESIC, EUCLIDEAN_D2 })
  {
    SCOPED_TRACE(descriptor);
    const Histogram a = Describe(t, descriptor), b = Describe(copy, descriptor),
                    c = Describe(snake, descriptor);
    ASSERT_TRUE(a.ok && b.ok && c.ok) << a.errors << b.errors << c.errors;
    const double same = Emd(a, b), different = Emd(a, c);
    std::printf("descriptor %d: copy %.4f, snake %.4f\n", descriptor, same, different);
    EXPECT_LT(same, 0.03);
    EXPECT_GT(different, 4 * same);
  }
}

TEST(PartAwareShapeDistribution, FaceOrderThreadsAndRuns)
{
  vtkSmartPointer<vtkPolyData> t = ReadOff(DataFile("t_shape.off"));
  vtkSmartPointer<vtkPolyData> shuffled = ShuffledCells(t);
  // graph and Euclidean descriptors: identical for the shuffled faces
  for (int descriptor :
    { GEODESIC, EUCLIDEAN_D2 })
  {
    const Histogram a = Describe(t, descriptor), b = Describe(shuffled, descriptor);
    ASSERT_TRUE(a.ok && b.ok);
    EXPECT_EQ(a.frequency, b.frequency) << "descriptor " << descriptor;
  }
  // part-aware: the VSI fit sums over edges in another order, so a pair may cross a bin edge
  // in the last bits; with 130816 pairs one pair moving a bin is 5e-7 EMD. Bound 1e-4.
  const Histogram one = Describe(t, PART_AWARE, 1);
  const Histogram two = Describe(t, PART_AWARE, 2);
  const Histogram again = Describe(t, PART_AWARE, 2);
  const Histogram perm = Describe(shuffled, PART_AWARE, 2);
  ASSERT_TRUE(one.ok && two.ok && again.ok && perm.ok);
  EXPECT_EQ(one.frequency, two.frequency);
  EXPECT_EQ(two.frequency, again.frequency);
  EXPECT_LT(Emd(one, perm), 1e-4);
}

TEST(PartAwareShapeDistribution, ComponentsAreSkippedAndCounted)
{
  vtkNew<vtkSphereSource> a, b;
  a->SetThetaResolution(24);
  a->SetPhiResolution(24);
  b->SetThetaResolution(24);
  b->SetPhiResolution(24);
  b->SetCenter(3, 0, 0);
  vtkNew<vtkAppendPolyData> both;
  both->AddInputConnection(a->GetOutputPort());
  both->AddInputConnection(b->GetOutputPort());
  vtkNew<vtkTriangleFilter> tri;
  tri->SetInputConnection(both->GetOutputPort());
  tri->Update();
  const Histogram g = Describe(tri->GetOutput(), GEODESIC, 0, 200);
  ASSERT_TRUE(g.ok) << g.errors;
  EXPECT_GT(g.skipped, 0);
  EXPECT_NE(g.warnings.find("different connected components"), std::string::npos) << g.warnings;
  const Histogram d =
    Describe(tri->GetOutput(), EUCLIDEAN_D2, 0, 200);
  ASSERT_TRUE(d.ok) << d.errors;
  EXPECT_EQ(d.skipped, 0);
}

TEST(PartAwareShapeDistribution, BadInputIsAnError)
{
  vtkSmartPointer<vtkPolyData> t = ReadOff(DataFile("t_shape.off"));
  // part-aware without the VSI array
  Histogram h;
  {
    vtkNew<vtkPartAwareShapeDistribution> sd;
    sd->SetInputData(t);
    ExpectUpdateError(sd, "VolumetricShapeImage");
    EXPECT_EQ(sd->GetOutputTable()->GetNumberOfRows(), 0);
  }
  // weights that do not sum to 1
  {
    vtkNew<vtkPartAwareShapeDistribution> sd;
    sd->SetInputData(t);
    sd->SetWeights(0.5, 0.5, 0.5, 0.0);
    EventCatcher events(sd);
    sd->Update();
    EXPECT_TRUE(events.HasError());
  }
  // empty mesh, both descriptors
  for (int descriptor : { 0, 1 })
  {
    vtkNew<vtkPolyData> empty;
    vtkNew<vtkPartAwareShapeDistribution> sd;
    sd->SetInputData(empty);
    sd->SetDescriptor(descriptor);
    EventCatcher events(sd);
    sd->Update();
    EXPECT_TRUE(events.HasError()) << descriptor;
  }
  // out-of-range settings are clamped to the documented ranges
  vtkNew<vtkPartAwareShapeDistribution> sd;
  sd->SetNumberOfSamples(1);
  EXPECT_EQ(sd->GetNumberOfSamples(), 2);
  sd->SetNumberOfBins(0);
  EXPECT_EQ(sd->GetNumberOfBins(), 1);
  sd->SetDescriptor(7);
  EXPECT_EQ(sd->GetDescriptor(), vtkPartAwareShapeDistribution::EUCLIDEAN_D2);
}
