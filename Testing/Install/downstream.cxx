// Uses an installed PartAware: the VTK filter and the VTK-free core.
#include <vtkPartAwareDistance.h>

#include <DualGraph.h>

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSphereSource.h>

#include <iostream>

int main()
{
  vtkNew<vtkSphereSource> sphere;
  vtkNew<vtkPartAwareDistance> distance;
  distance->SetInputConnection(sphere->GetOutputPort());
  distance->SetMetricToGeodesic();
  distance->Update();
  vtkDataArray* d = distance->GetOutput()->GetCellData()->GetArray("PartAwareDistance");
  partaware::TriangleMesh m;
  m.vertices.resize(3, 3);
  m.vertices << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  m.faces.resize(1, 3);
  m.faces << 0, 1, 2;
  const int edges = partaware::BuildDualGraph(m).NumberOfEdges();
  if (!d || d->GetRange()[1] <= 0 || edges != 0)
  {
    std::cerr << "downstream: unexpected result\n";
    return 1;
  }
  std::cout << "downstream: ok, max distance " << d->GetRange()[1] << "\n";
  return 0;
}
