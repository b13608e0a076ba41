// Determinism: the whole part-aware pipeline gives the same result on 1 and on
// 2 threads, and twice in a row: the per-face arrays ShapeDiameter, ReferencePoint,
// VolumetricShapeImage and PartAwareDistance agree within 1e-12 (NaN where the other run has NaN,
// the same infinities), and the segmentation labels PartId are identical.
//
// Meshes: the bundled Data/t_shape.off, and three benchmark meshes of different categories and
// sizes (skipped with a message when PARTAWARE_PSB_DIR is absent).
#include "vtkPartAwareDistance.h"
#include "vtkPartAwareOFFReader.h"
#include "vtkPartAwareReferencePoints.h"
#include "vtkPartAwareSegmentation.h"
#include "vtkPartAwareVolumetricShapeImage.h"

#include "PartAwareTestUtilities.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using partaware::test::EventCatcher;

namespace
{

/// The arrays of one run, by name, as flat vectors (tuple-major).
struct RunResult
{
  std::vector<double> shapeDiameter, referencePoint, vsi, distance;
  std::vector<int> labels;
  int vsiComponents = 0;
  int parts = 0;
};

std::vector<double> Flat(vtkPolyData* pd, const char* name, int* components = nullptr)
{
  std::vector<double> v;
  vtkDataArray* a = pd->GetCellData()->GetArray(name);
  if (!a)
    return v;
  const int k = a->GetNumberOfComponents();
  if (components)
    *components = k;
  v.reserve(static_cast<size_t>(a->GetNumberOfTuples()) * k);
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
    for (int c = 0; c < k; ++c)
      v.push_back(a->GetComponent(i, c));
  return v;
}

/// Reads `path` and runs reference points -> VSI -> distance and segmentation with every filter
/// on `threads` OpenMP threads. Fresh filters each time: nothing is cached between runs.
RunResult RunPipeline(const std::string& path, int threads, int parts)
{
  vtkNew<vtkPartAwareOFFReader> reader;
  reader->SetFileName(path.c_str());
  vtkNew<vtkPartAwareReferencePoints> refs;
  refs->SetInputConnection(reader->GetOutputPort());
  refs->SetNumberOfThreads(threads);
  vtkNew<vtkPartAwareVolumetricShapeImage> vsi;
  vsi->SetInputConnection(refs->GetOutputPort(0));
  vsi->SetNumberOfThreads(threads);
  vtkNew<vtkPartAwareDistance> distance;
  distance->SetInputConnection(vsi->GetOutputPort(0));
  distance->SetSourceFace(0);
  distance->AddSourceFace(17);
  vtkNew<vtkPartAwareSegmentation> seg;
  seg->SetInputConnection(vsi->GetOutputPort(0));
  seg->SetNumberOfParts(parts);
  seg->SetNumberOfThreads(threads);
  EventCatcher e1(reader), e2(refs), e3(vsi), e4(distance), e5(seg);
  distance->Update();
  seg->Update();
  const std::string errors = e1.errors + e2.errors + e3.errors + e4.errors + e5.errors;
  EXPECT_EQ(errors, "") << path;

  RunResult r;
  vtkPolyData* refsOut = refs->GetOutput(0);
  r.shapeDiameter = Flat(refsOut, "ShapeDiameter");
  r.referencePoint = Flat(refsOut, "ReferencePoint");
  r.vsi = Flat(vsi->GetOutput(0), "VolumetricShapeImage", &r.vsiComponents);
  r.distance = Flat(distance->GetOutput(), "PartAwareDistance");
  for (double l : Flat(seg->GetOutput(), "PartId"))
    r.labels.push_back(static_cast<int>(l));
  r.parts = seg->GetNumberOfPartsFound();
  return r;
}

/// Equal within `tolerance` (absolute), with NaN matching NaN and infinities matching exactly.
/// Reports the first few differences and the largest one.
void ExpectClose(const std::vector<double>& a, const std::vector<double>& b, double tolerance,
  const std::string& what)
{
  ASSERT_EQ(a.size(), b.size()) << what;
  ASSERT_FALSE(a.empty()) << what << ": the array is missing";
  size_t bad = 0;
  double worst = 0.0;
  for (size_t i = 0; i < a.size(); ++i)
  {
    const bool same = (std::isnan(a[i]) && std::isnan(b[i])) || a[i] == b[i] ||
      (std::isfinite(a[i]) && std::isfinite(b[i]) && std::abs(a[i] - b[i]) <= tolerance);
    if (!same)
    {
      if (++bad <= 3)
        ADD_FAILURE() << what << "[" << i << "]: " << a[i] << " vs " << b[i];
      if (std::isfinite(a[i]) && std::isfinite(b[i]))
        worst = std::max(worst, std::abs(a[i] - b[i]));
    }
  }
  EXPECT_EQ(bad, 0u) << what << ": " << bad << " of " << a.size()
                     << " values differ (largest finite difference " << worst << ")";
}

void ExpectSame(const RunResult& a, const RunResult& b, const std::string& what)
{
  const double tolerance = 1e-12;
  ExpectClose(a.shapeDiameter, b.shapeDiameter, tolerance, what + " ShapeDiameter");
  ExpectClose(a.referencePoint, b.referencePoint, tolerance, what + " ReferencePoint");
  EXPECT_EQ(a.vsiComponents, b.vsiComponents) << what;
  ExpectClose(a.vsi, b.vsi, tolerance, what + " VolumetricShapeImage");
  ExpectClose(a.distance, b.distance, tolerance, what + " PartAwareDistance");
  ASSERT_FALSE(a.labels.empty()) << what << ": no PartId array";
  EXPECT_EQ(a.parts, b.parts) << what;
  EXPECT_TRUE(a.labels == b.labels) << what << ": PartId labels differ";
}

void CheckMesh(const std::string& path, int parts)
{
  SCOPED_TRACE(path);
  const RunResult one = RunPipeline(path, 1, parts);
  const RunResult two = RunPipeline(path, 2, parts);
  const RunResult twoAgain = RunPipeline(path, 2, parts);
  ExpectSame(one, two, "1 vs 2 threads:");
  ExpectSame(two, twoAgain, "run 1 vs run 2 (2 threads):");
  EXPECT_EQ(one.parts, parts);
}

/// The path of benchmark mesh `id`, in the benchmark folder that must be present. A missing
/// mesh is a failure (and gives an empty path), not a skip.
std::string PsbMesh(const std::string& id)
{
  const std::string dir = partaware::test::PsbDir();
  const fs::path p = fs::path(dir) / "off" / (id + ".off");
  if (fs::exists(p))
    return p.string();
  ADD_FAILURE() << "the benchmark folder " << dir << " has no mesh " << p;
  return std::string();
}

} // namespace

TEST(Determinism, TShape)
{
  CheckMesh(std::string(PARTAWARE_DATA_DIR) + "/t_shape.off", 2);
}

// NumberOfThreads = 0 (the default) takes OpenMP's default thread count, which OMP_NUM_THREADS
// sets at start-up; omp_set_num_threads changes that default the same way within the process.
TEST(Determinism, OpenMPDefaultThreadCount)
{
  const std::string path = std::string(PARTAWARE_DATA_DIR) + "/t_shape.off";
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  const RunResult one = RunPipeline(path, 0, 3);
  omp_set_num_threads(2);
  const RunResult two = RunPipeline(path, 0, 3);
  omp_set_num_threads(saved);
  ExpectSame(one, two, "OpenMP default 1 vs 2 threads:");
  const RunResult explicitTwo = RunPipeline(path, 2, 3);
  ExpectSame(two, explicitTwo, "default vs explicit 2 threads:");
}

// Three benchmark meshes: a bearing (341, 3.3K faces), an octopus (124, 6.2K faces) and a
// human (1, 9.4K faces), with the benchmark's number of parts for each.
TEST(Determinism, BenchmarkMeshes)
{
  const std::pair<const char*, int> meshes[] = { { "341", 5 }, { "124", 9 }, { "1", 15 } };
  if (partaware::test::PsbDir().empty())
    GTEST_SKIP() << "the Princeton Segmentation Benchmark folder (PARTAWARE_PSB_DIR) is absent";
  for (const auto& m : meshes)
  {
    const std::string path = PsbMesh(m.first);
    if (!path.empty())
      CheckMesh(path, m.second);
  }
}
