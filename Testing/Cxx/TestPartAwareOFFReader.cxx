// vtkPartAwareOFFReader: reading real files, and malformed ones giving a VTK error + empty output.
#include "vtkPartAwareOFFReader.h"

#include "PartAwareTestUtilities.h"

#include <vtkCellArray.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using partaware::test::EventCatcher;
using partaware::test::WriteTemp;

TEST(PartAwareOFFReader, ReadsTriangleAndQuadFaces)
{
  const std::string path = WriteTemp("quad.off",
    "OFF\n# a unit square as one quad and a triangle on top\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n"
    "0.5 2 0\n\n4 0 1 2 3\n3 3 2 4\n");
  vtkNew<vtkPartAwareOFFReader> reader;
  reader->SetFileName(path.c_str());
  EventCatcher events(reader);
  reader->Update();
  EXPECT_FALSE(events.HasError()) << events.errors;
  vtkPolyData* out = reader->GetOutput();
  ASSERT_EQ(out->GetNumberOfPoints(), 5);
  ASSERT_EQ(out->GetNumberOfPolys(), 2);
  EXPECT_EQ(out->GetPolys()->GetCellSize(0), 4);
  EXPECT_EQ(out->GetPolys()->GetCellSize(1), 3);
  double p[3];
  out->GetPoint(4, p);
  EXPECT_DOUBLE_EQ(p[1], 2.0);
}

TEST(PartAwareOFFReader, MalformedFilesGiveAnErrorAndAnEmptyOutput)
{
  const std::pair<const char*, const char*> cases[] = {
    { "empty", "" },
    { "noheader", "3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n" },
    { "truncated", "OFF\n3 1 0\n0 0 0\n1 0 0\n" },
    { "badindex", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n" },
    { "nonnumber", "OFF\n3 1 0\n0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n" },
    { "nan", "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n" },
    { "wrongcount", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n" },
    { "twocorners", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n" },
  };
  for (const auto& c : cases)
  {
    const std::string path = WriteTemp(std::string(c.first) + ".off", c.second);
    vtkNew<vtkPartAwareOFFReader> reader;
    reader->SetFileName(path.c_str());
    EventCatcher events(reader);
    reader->Update();
    EXPECT_TRUE(events.HasError()) << c.first;
    EXPECT_NE(events.errors.find(path), std::string::npos) << c.first << ": " << events.errors;
    EXPECT_EQ(reader->GetOutput()->GetNumberOfCells(), 0) << c.first;
  }
  vtkNew<vtkPartAwareOFFReader> missing;
  missing->SetFileName("/nonexistent/file.off");
  EventCatcher events(missing);
  missing->Update();
  EXPECT_TRUE(events.HasError());
}

TEST(PartAwareOFFReader, ReadsTheBundledShapes)
{
  for (const char* name : { "t_shape.off", "snake.off" })
  {
    const std::string path = std::string(PARTAWARE_DATA_DIR) + "/" + name;
    ASSERT_TRUE(fs::exists(path)) << path;
    vtkNew<vtkPartAwareOFFReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    EXPECT_GT(reader->GetOutput()->GetNumberOfPolys(), 1000) << name;
  }
}

TEST(PartAwareOFFReader, ReadsEveryBenchmarkMesh)
{
  const std::string dir = partaware::test::PsbDir() + "/off";
  if (partaware::test::PsbDir().empty() || !fs::is_directory(dir))
  {
    GTEST_SKIP() << "the benchmark folder " << dir << " is absent (PARTAWARE_PSB_DIR)";
  }
  int count = 0;
  for (const auto& entry : fs::directory_iterator(dir))
  {
    if (entry.path().extension() != ".off")
      continue;
    vtkNew<vtkPartAwareOFFReader> reader;
    reader->SetFileName(entry.path().string().c_str());
    EventCatcher events(reader);
    reader->Update();
    EXPECT_FALSE(events.HasError()) << entry.path() << events.errors;
    EXPECT_GT(reader->GetOutput()->GetNumberOfPolys(), 0);
    ++count;
  }
  EXPECT_GE(count, 76);
}
