// vtkPartAwareRegistration: the same correspondences and embeddings on 1 and 2 threads, with the
// part-aware (VSI) registration metric and with the geodesic one.
#include "vtkPartAwareOFFReader.h"
#include "vtkPartAwareReferencePoints.h"
#include "vtkPartAwareRegistration.h"
#include "vtkPartAwareVolumetricShapeImage.h"

#include "PartAwareTestUtilities.h"

#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>

#include <gtest/gtest.h>

#include <string>
#include <vector>

using partaware::test::EventCatcher;

namespace
{
std::vector<double> PointValues(vtkPolyData* mesh, const char* name)
{
  std::vector<double> values;
  vtkDataArray* a = mesh->GetPointData()->GetArray(name);
  for (vtkIdType i = 0; a && i < a->GetNumberOfTuples(); ++i)
    for (int c = 0; c < a->GetNumberOfComponents(); ++c)
      values.push_back(a->GetComponent(i, c));
  return values;
}
} // namespace

TEST(PartAwareRegistration, SameResultOnOneAndTwoThreads)
{
  // the T onto a rotated copy of the snake would be slow; the T onto a rotated and moved T keeps
  // the VSIs' directions different between the two sides
  vtkNew<vtkPartAwareOFFReader> reader;
  reader->SetFileName(PARTAWARE_DATA_DIR "/t_shape.off");
  vtkNew<vtkTransform> transform;
  transform->Translate(2.0, 0.5, -1.0);
  transform->RotateZ(30.0);
  vtkNew<vtkTransformPolyDataFilter> moved;
  moved->SetInputConnection(reader->GetOutputPort());
  moved->SetTransform(transform);
  vtkNew<vtkPartAwareReferencePoints> refs[2];
  vtkNew<vtkPartAwareVolumetricShapeImage> vsi[2];
  refs[0]->SetInputConnection(reader->GetOutputPort());
  refs[1]->SetInputConnection(moved->GetOutputPort());
  for (int s = 0; s < 2; ++s)
    vsi[s]->SetInputConnection(refs[s]->GetOutputPort(0));
  for (const bool partAware : { true, false })
  {
    SCOPED_TRACE(partAware ? "part-aware" : "geodesic");
    std::vector<double> corr[2], dist[2], emb[2];
    for (const int threads : { 1, 2 })
    {
      vtkNew<vtkPartAwareRegistration> reg;
      reg->SetSourceConnection(vsi[0]->GetOutputPort(0));
      reg->SetTargetConnection(vsi[1]->GetOutputPort(0));
      if (!partAware)
        reg->SetWeights(1.0, 0.0);
      reg->SetNumberOfThreads(threads);
      EventCatcher events(reg);
      reg->Update();
      EXPECT_FALSE(events.HasError()) << events.errors;
      corr[threads - 1] = PointValues(reg->GetOutput(0), "CorrespondingVertex");
      dist[threads - 1] = PointValues(reg->GetOutput(0), "CorrespondenceDistance");
      emb[threads - 1] = PointValues(reg->GetOutput(1), "Embedding");
    }
    ASSERT_EQ(corr[0].size(), 2202u);
    ASSERT_EQ(dist[0].size(), 2202u);
    ASSERT_EQ(emb[0].size(), 6u * 2202u);
    EXPECT_EQ(corr[0], corr[1]);
    EXPECT_EQ(dist[0], dist[1]);
    EXPECT_EQ(emb[0], emb[1]);
  }
}
