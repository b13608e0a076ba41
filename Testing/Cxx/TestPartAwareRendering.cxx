// Regression image tests: the pictures the tool and the examples make (distance field with
// iso-contours, segmentation with boundaries, reference points), compared with baselines in
// Testing/Data/Baseline by vtkTesting (fixed camera and size, multisampling off). A deliberately
// wrong colour map must fail the comparison, which shows the test can fail.
//
// Missing baselines are written when PARTAWARE_UPDATE_BASELINES=1 (then the test fails once, so
// a new baseline is never accepted silently).
#include "PartAwareIO.h"
#include "PartAwareRender.h"

#include "vtkPartAwareDistance.h"
#include "vtkPartAwareReferencePoints.h"
#include "vtkPartAwareSegmentation.h"

#include <vtkCellData.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPolyData.h>
#include <vtkRenderWindow.h>
#include <vtkTesting.h>
#include <vtkWindowToImageFilter.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <vector>

namespace fs = std::filesystem;
using namespace partaware::tool;

namespace
{
const std::string kBaselines = PARTAWARE_BASELINE_DIR;

vtkSmartPointer<vtkPolyData> TShape()
{
  return ReadMesh(std::string(PARTAWARE_DATA_DIR) + "/t_shape.off");
}

RenderOptions Options()
{
  RenderOptions o;
  o.width = 300;
  o.height = 300;
  o.view = "-y";
  o.up = "z";
  return o;
}

/// vtkTesting's verdict for the window against Baseline/<name>.png.
int Compare(vtkRenderWindow* window, const std::string& name, double threshold = 10.0)
{
  const std::string baseline = kBaselines + "/" + name + ".png";
  if (!fs::exists(baseline))
  {
    if (std::getenv("PARTAWARE_UPDATE_BASELINES"))
    {
      fs::create_directories(kBaselines);
      vtkNew<vtkWindowToImageFilter> grab;
      grab->SetInput(window);
      grab->ReadFrontBufferOff();
      vtkNew<vtkPNGWriter> w;
      w->SetInputConnection(grab->GetOutputPort());
      w->SetFileName(baseline.c_str());
      w->Write();
      ADD_FAILURE() << "wrote the missing baseline " << baseline << "; check it and rerun";
    }
    else
    {
      ADD_FAILURE() << "missing baseline " << baseline
                    << " (set PARTAWARE_UPDATE_BASELINES=1 to write it)";
    }
    return vtkTesting::FAILED;
  }
  vtkNew<vtkTesting> testing;
  testing->AddArgument("-V");
  testing->AddArgument(baseline.c_str());
  testing->AddArgument("-T");
  testing->AddArgument(fs::temp_directory_path().c_str());
  testing->SetRenderWindow(window);
  return testing->RegressionTest(threshold);
}

RenderPanel DistancePanel()
{
  vtkNew<vtkPartAwareDistance> distance;
  distance->SetInputData(TShape());
  distance->SetMetricToGeodesicAngular();
  distance->SetSourceFace(48); // low on the post's front (see dev.sh demo)
  distance->Update();
  RenderPanel p;
  p.mesh = distance->GetOutput();
  p.mode = RenderPanel::Mode::ScalarField;
  p.arrayName = "PartAwareDistance";
  return p;
}
} // namespace

TEST(PartAwareRendering, DistanceFieldWithIsoContours)
{
  auto window = BuildRenderWindow({ DistancePanel() }, Options());
  EXPECT_EQ(Compare(window, "TestPartAwareRendering_Distance"), vtkTesting::PASSED);
}

TEST(PartAwareRendering, AWrongColourMapFails)
{
  LookupOverride reversed;
  reversed.hueStart = 0.0; // red for small values: the paper's convention reversed
  reversed.hueEnd = 0.6667;
  auto window = BuildRenderWindow({ DistancePanel() }, Options(), reversed);
  // (the baseline must exist: Compare() would otherwise write this wrong picture as one)
  ASSERT_TRUE(fs::exists(kBaselines + "/TestPartAwareRendering_Distance.png"));
  EXPECT_EQ(Compare(window, "TestPartAwareRendering_Distance"), vtkTesting::FAILED);
}

TEST(PartAwareRendering, SegmentationWithBoundaries)
{
  // labels fixed by geometry (post: centroid below z = 2, bar left / right of x = 0), so the
  // picture tests the drawing of parts and boundaries, not the clustering
  vtkSmartPointer<vtkPolyData> mesh = TShape();
  vtkNew<vtkIntArray> labels;
  labels->SetName("PartId");
  labels->SetNumberOfTuples(mesh->GetNumberOfCells());
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    double b[6];
    mesh->GetCellBounds(c, b);
    const double z = 0.5 * (b[4] + b[5]), x = 0.5 * (b[0] + b[1]);
    labels->SetValue(c, z < 2.0 ? 0 : (x < 0 ? 1 : 2));
  }
  mesh->GetCellData()->AddArray(labels);
  RenderPanel p;
  p.mesh = mesh;
  p.mode = RenderPanel::Mode::Labels;
  p.arrayName = "PartId";
  auto window = BuildRenderWindow({ p }, Options());
  EXPECT_EQ(Compare(window, "TestPartAwareRendering_Segmentation"), vtkTesting::PASSED);
}

TEST(PartAwareRendering, ReferencePoints)
{
  vtkNew<vtkPartAwareReferencePoints> refs;
  refs->SetInputData(TShape());
  refs->Update();
  RenderPanel p;
  p.mesh = refs->GetOutput(0);
  p.points = refs->GetOutput(1);
  RenderOptions o = Options();
  o.surfaceOpacityForPoints = true;
  auto window = BuildRenderWindow({ p }, o);
  EXPECT_EQ(Compare(window, "TestPartAwareRendering_ReferencePoints"), vtkTesting::PASSED);
}

namespace
{
/// The RGB bytes of the side x side tile (column, row counted from the top) of `image`.
std::vector<unsigned char> Tile(vtkImageData* image, int column, int row, int side)
{
  int dims[3];
  image->GetDimensions(dims);
  std::vector<unsigned char> tile;
  const int y0 = dims[1] - (row + 1) * side; // vtkImageData rows go bottom-up
  for (int y = y0; y < y0 + side; ++y)
    for (int x = column * side; x < (column + 1) * side; ++x)
      for (int c = 0; c < 3; ++c)
        tile.push_back(static_cast<unsigned char*>(image->GetScalarPointer(x, y, 0))[c]);
  return tile;
}
} // namespace

TEST(PartAwareRendering, GridOfPanelsWithTheirOwnCameras)
{
  // three panels in two columns: rows fill from the top, the fourth cell stays background, and a
  // panel's own view replaces the options' view
  const int side = 96;
  RenderPanel front = DistancePanel();
  RenderPanel above = front;
  above.view = "z";
  above.up = "y";
  RenderOptions o = Options();
  o.width = o.height = side;
  o.columns = 2;
  vtkSmartPointer<vtkImageData> image = RenderToImage({ front, above, front }, o);
  int dims[3];
  image->GetDimensions(dims);
  ASSERT_EQ(dims[0], 2 * side);
  ASSERT_EQ(dims[1], 2 * side);
  const auto topLeft = Tile(image, 0, 0, side), topRight = Tile(image, 1, 0, side);
  const auto bottomLeft = Tile(image, 0, 1, side), bottomRight = Tile(image, 1, 1, side);
  // the same panel and camera in another cell: the same tile, up to a few rasterised pixels
  size_t differing = 0, different = 0;
  for (size_t i = 0; i < topLeft.size(); ++i)
  {
    differing += topLeft[i] != bottomLeft[i];
    different += topLeft[i] != topRight[i];
  }
  EXPECT_LT(differing, topLeft.size() / 1000) << "the bottom-left tile is not the first panel";
  EXPECT_GT(different, topLeft.size() / 20) << "the panel's own view was ignored";
  const auto white = [](unsigned char v) { return v == 255; };
  EXPECT_TRUE(std::all_of(bottomRight.begin(), bottomRight.end(), white))
    << "the empty cell is not background (rows filled from the bottom?)";
  EXPECT_FALSE(std::all_of(topLeft.begin(), topLeft.end(), white));
}
