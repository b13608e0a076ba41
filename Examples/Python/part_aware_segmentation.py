"""Segmentation with the part-aware metric, ParaView-style, writing a .vtp and a .seg file.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Examples/Python/part_aware_segmentation.py \
        [MESH.off] [PARTS] [OUT.vtp] [OUT.seg]
"""
import sys

from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

from partaware import (vtkPartAwareOFFReader, vtkPartAwareReferencePoints,
                       vtkPartAwareSegmentation, vtkPartAwareVolumetricShapeImage)

mesh = sys.argv[1] if len(sys.argv) > 1 else "Data/t_shape.off"
parts = int(sys.argv[2]) if len(sys.argv) > 2 else 2
out = sys.argv[3] if len(sys.argv) > 3 else "out/part_aware_segmentation.vtp"
seg_path = sys.argv[4] if len(sys.argv) > 4 else "out/part_aware_segmentation.seg"

reader = vtkPartAwareOFFReader()
reader.SetFileName(mesh)
refs = vtkPartAwareReferencePoints()
refs.SetInputConnection(reader.GetOutputPort())
vsi = vtkPartAwareVolumetricShapeImage()
vsi.SetInputConnection(refs.GetOutputPort(0))

segmentation = vtkPartAwareSegmentation()     # §5.1: spectral clustering (Liu & Zhang 2004)
segmentation.SetInputConnection(vsi.GetOutputPort(0))
segmentation.SetMetricToSegmentation()
segmentation.SetMethodToSpectral()
segmentation.SetNumberOfParts(parts)
segmentation.Update()

writer = vtkXMLPolyDataWriter()
writer.SetInputConnection(segmentation.GetOutputPort())
writer.SetFileName(out)
writer.SetDataModeToBinary()  # inline binary: ParaView 5.11 cannot read appended .vtp files on an up-to-date Debian 12
if writer.Write() != 1:
    sys.exit("could not write " + out)

labels = segmentation.GetOutput().GetCellData().GetArray("PartId")
with open(seg_path, "w") as f:
    for i in range(labels.GetNumberOfTuples()):
        f.write("%d\n" % labels.GetValue(i))
print("parts:", segmentation.GetNumberOfPartsFound(), "wrote:", out, seg_path)
