"""Part-aware distance field from one face, ParaView-style: reader -> filters -> writer.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Examples/Python/part_aware_distance.py \
        [MESH.off] [OUT.vtp] [SOURCE_FACE]
"""
import sys

from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

from partaware import (vtkPartAwareDistance, vtkPartAwareOFFReader,
                       vtkPartAwareReferencePoints, vtkPartAwareVolumetricShapeImage)

mesh = sys.argv[1] if len(sys.argv) > 1 else "Data/t_shape.off"
out = sys.argv[2] if len(sys.argv) > 2 else "out/part_aware_distance.vtp"
source = int(sys.argv[3]) if len(sys.argv) > 3 else 0

reader = vtkPartAwareOFFReader()
reader.SetFileName(mesh)

refs = vtkPartAwareReferencePoints()          # §4.2: shape diameter and reference points
refs.SetInputConnection(reader.GetOutputPort())
refs.SetNumberOfRays(31)
refs.SetSmoothingIterations(3)

vsi = vtkPartAwareVolumetricShapeImage()      # §4.3: 100 rays from each reference point
vsi.SetInputConnection(refs.GetOutputPort(0))
vsi.SetNumberOfDirections(100)

distance = vtkPartAwareDistance()             # §4.4: alpha*G + beta*A + gamma*VSI, Dijkstra
distance.SetInputConnection(vsi.GetOutputPort(0))
distance.SetMetricToSegmentation()            # weights (0.01, 0.195, 0.795, 0)
distance.SetSourceFace(source)

writer = vtkXMLPolyDataWriter()
writer.SetInputConnection(distance.GetOutputPort())
writer.SetFileName(out)
writer.SetDataModeToBinary()  # inline binary: ParaView 5.11 cannot read appended .vtp files on an up-to-date Debian 12
if writer.Write() != 1:
    sys.exit("could not write " + out)

# a second source re-runs only Dijkstra: the ray casting above is cached by the pipeline
distance.SetSourceFace(source + 1)
distance.Update()
values = distance.GetOutput().GetCellData().GetArray("PartAwareDistance")
print("faces:", values.GetNumberOfTuples(), "max distance:", values.GetRange()[1], "wrote:", out)
