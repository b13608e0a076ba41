"""A ParaView-style pipeline from Python: reader -> reference points -> VSI -> distance.

Asserts the distance field's basic invariants and that the filters' errors reach Python.
"""
import math
import os
import sys
import tempfile

from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter

from partaware import (vtkPartAwareDistance, vtkPartAwareOFFReader,
                       vtkPartAwareReferencePoints, vtkPartAwareVolumetricShapeImage)

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


data = os.environ.get("PARTAWARE_DATA_DIR", os.path.join(os.path.dirname(__file__), "..", "..", "Data"))
reader = vtkPartAwareOFFReader()
reader.SetFileName(os.path.join(data, "t_shape.off"))

refs = vtkPartAwareReferencePoints()
refs.SetInputConnection(reader.GetOutputPort())
refs.SetNumberOfRays(31)
vsi = vtkPartAwareVolumetricShapeImage()
vsi.SetInputConnection(refs.GetOutputPort(0))
distance = vtkPartAwareDistance()
distance.SetInputConnection(vsi.GetOutputPort(0))
distance.SetWeightsToSegmentation()
distance.SetSourceFace(0)
distance.Update()

out = distance.GetOutput()
nf = reader.GetOutput().GetNumberOfPolys()
check(nf > 1000, "the T shape has %d faces" % nf)
array = out.GetCellData().GetArray("PartAwareDistance")
check(array is not None and array.GetNumberOfTuples() == nf, "one distance per face")
values = [array.GetValue(i) for i in range(nf)]
check(values[0] == 0.0, "the source is at distance 0")
check(all(math.isfinite(v) and v >= 0 for v in values), "finite, non-negative distances")
check(out.GetPointData().GetArray("PartAwareDistance") is not None, "point array for contours")
check(refs.GetOutput(1).GetNumberOfPoints() == nf, "one reference point per face on port 1")
check(vsi.GetOutput().GetCellData().GetArray("VolumetricShapeImage").GetNumberOfComponents() == 50,
      "50 reach pairs per face")

# the VSI weighting options are wrapped and reach the result; going back restores it
distance.SetVsiWeightingToNone()
distance.SetVsiMedianPasses(1)
distance.Update()
median = distance.GetOutput().GetCellData().GetArray("PartAwareDistance")
check(any(median.GetValue(i) != values[i] for i in range(nf)),
      "VsiWeightingToNone + VsiMedianPasses(1) change the distances")
distance.SetVsiWeightingToClipped()
distance.SetVsiMedianPasses(0)
distance.Update()
again = distance.GetOutput().GetCellData().GetArray("PartAwareDistance")
check(all(again.GetValue(i) == values[i] for i in range(nf)), "the defaults again give the same field")
out = distance.GetOutput()

# round trip through a .vtp file keeps the arrays
with tempfile.TemporaryDirectory() as tmp:
    path = os.path.join(tmp, "d.vtp")
    w = vtkXMLPolyDataWriter()
    w.SetInputData(out)
    w.SetFileName(path)
    w.SetDataModeToBinary()  # the mode the tool and the examples write (docs/results-paraview.md)
    check(w.Write() == 1, "writing the .vtp")
    r = vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    back = r.GetOutput().GetCellData().GetArray("PartAwareDistance")
    check(back is not None and back.GetValue(nf - 1) == values[nf - 1], ".vtp round trip")

# errors come back through VTK's error events
errors = []
bad = vtkPartAwareDistance()
sphere = vtkSphereSource()
bad.SetInputConnection(sphere.GetOutputPort())
bad.SetWeightsToSegmentation()  # needs the VSI array, which a plain sphere has not
bad.AddObserver(vtkCommand.ErrorEvent, lambda obj, ev: errors.append(ev))
bad.Update()
check(len(errors) == 1, "a missing VSI array is a VTK error (%d errors)" % len(errors))

print("%d passed, %d failed" % (12 - len(failures), len(failures)))
sys.exit(1 if failures else 0)
