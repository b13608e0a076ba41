// A C++ VTK pipeline with the PartAware filters: OFF reader -> reference points -> VSI ->
// part-aware distance and segmentation -> .vtp writer.
//   FilterPipeline MESH.off OUT.vtp [PARTS]
#include <vtkPartAwareDistance.h>
#include <vtkPartAwareOFFReader.h>
#include <vtkPartAwareReferencePoints.h>
#include <vtkPartAwareSegmentation.h>
#include <vtkPartAwareVolumetricShapeImage.h>

#include <vtkCellData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <cstdlib>
#include <iostream>

int main(int argc, char* argv[])
{
  if (argc < 3)
  {
    std::cerr << "usage: " << argv[0] << " MESH.off OUT.vtp [PARTS]\n";
    return 2;
  }
  vtkNew<vtkPartAwareOFFReader> reader;
  reader->SetFileName(argv[1]);
  vtkNew<vtkPartAwareReferencePoints> refs;
  refs->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkPartAwareVolumetricShapeImage> vsi;
  vsi->SetInputConnection(refs->GetOutputPort(0));
  vtkNew<vtkPartAwareDistance> distance;
  distance->SetInputConnection(vsi->GetOutputPort(0));
  distance->SetMetricToSegmentation();
  distance->SetSourceFace(0);
  vtkNew<vtkPartAwareSegmentation> segmentation;
  segmentation->SetInputConnection(distance->GetOutputPort()); // keeps the distance array
  segmentation->SetNumberOfParts(argc > 3 ? std::atoi(argv[3]) : 0);
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputConnection(segmentation->GetOutputPort());
  writer->SetFileName(argv[2]);
  // inline binary: ParaView 5.11 cannot read appended .vtp files on an up-to-date Debian 12
  writer->SetDataModeToBinary();
  if (writer->Write() != 1 || segmentation->GetNumberOfPartsFound() < 1)
  {
    std::cerr << "the pipeline failed\n";
    return 1;
  }
  std::cout << "parts: " << segmentation->GetNumberOfPartsFound() << ", wrote " << argv[2] << "\n";
  return 0;
}
