"""A ParaView-style pipeline from Python: reader -> reference points -> VSI -> distance.

Asserts the distance field's basic invariants, that the metric API (enums, setters, input
arrays) is wrapped, and that the filters' errors reach Python.
"""
import math
import os
import sys
import tempfile

from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkCommonDataModel import vtkDataObject, vtkPolyData
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter

from partaware import (vtkPartAwareAlgorithm, vtkPartAwareDistance, vtkPartAwareMetricFilter,
                       vtkPartAwareOFFReader, vtkPartAwareReferencePoints,
                       vtkPartAwareShapeDistribution, vtkPartAwareVolumetricShapeImage)

from checks import DATA, check, finish


data = DATA
reader = vtkPartAwareOFFReader()
reader.SetFileName(os.path.join(data, "t_shape.off"))

refs = vtkPartAwareReferencePoints()
refs.SetInputConnection(reader.GetOutputPort())
refs.SetNumberOfRays(31)
vsi = vtkPartAwareVolumetricShapeImage()
vsi.SetInputConnection(refs.GetOutputPort(0))
distance = vtkPartAwareDistance()
distance.SetInputConnection(vsi.GetOutputPort(0))
distance.SetMetricToSegmentation()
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

# the metric API is wrapped: enums as class attributes, the preset and custom setters
check(vtkPartAwareMetricFilter.SEGMENTATION == 0 and vtkPartAwareMetricFilter.CUSTOM == 6,
      "Metrics enum")
check(vtkPartAwareDistance.GEODESIC_ANGULAR == 4, "enums reach the subclasses")
check((vtkPartAwareMetricFilter.CLIPPED, vtkPartAwareMetricFilter.GLOBAL,
       vtkPartAwareMetricFilter.MEDIAN) == (0, 1, 2), "VsiWeightings enum")
check(vtkPartAwareAlgorithm.EMBREE == 0 and vtkPartAwareReferencePoints.VTK_LOCATOR == 1,
      "RayCastingBackends enum")
check(vtkPartAwareShapeDistribution.METRIC == 0 and vtkPartAwareShapeDistribution.EUCLIDEAN_D2 == 1,
      "Descriptors enum")
probe = vtkPartAwareDistance()
check(probe.GetMetric() == probe.SEGMENTATION and probe.GetWeights() == (0.01, 0.195, 0.795, 0.0),
      "segmentation metric by default, weights %s" % (probe.GetWeights(),))
probe.SetMetricToGeodesicAngular()
check(probe.GetWeights() == (0.2, 0.8, 0.0, 0.0), "geodesic-angular weights")
probe.SetWeights(0.25, 0.25, 0.5, 0.0)
check(probe.GetMetric() == probe.CUSTOM and probe.GetWeights() == (0.25, 0.25, 0.5, 0.0),
      "SetWeights gives CUSTOM")
probe.SetNumberOfThreads(2)
check(probe.GetNumberOfThreads() == 2, "NumberOfThreads")

# the VSI weighting options are wrapped and reach the result; going back restores it
distance.SetVsiWeightingToMedian()
distance.Update()
median = distance.GetOutput().GetCellData().GetArray("PartAwareDistance")
check(distance.GetVsiWeighting() == distance.MEDIAN, "SetVsiWeightingToMedian")
check(any(median.GetValue(i) != values[i] for i in range(nf)),
      "VsiWeightingToMedian changes the distances")
distance.SetVsiWeightingToClipped()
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

# input arrays by SetInputArrayToProcess: the same field from a renamed VSI array
renamed = vtkPolyData()
renamed.DeepCopy(vsi.GetOutput())
renamed.GetCellData().GetArray("VolumetricShapeImage").SetName("MyVsi")
other = vtkPartAwareDistance()
other.SetInputData(renamed)
other.SetSourceFace(0)
other.SetInputArrayToProcess(0, 0, 0, vtkDataObject.FIELD_ASSOCIATION_CELLS, "MyVsi")
other.Update()
moved = other.GetOutput().GetCellData().GetArray("PartAwareDistance")
check(moved is not None and all(moved.GetValue(i) == values[i] for i in range(nf)),
      "a renamed VSI array selected with SetInputArrayToProcess gives the same field")

# errors come back through VTK's error events
errors = []
bad = vtkPartAwareDistance()
sphere = vtkSphereSource()
bad.SetInputConnection(sphere.GetOutputPort())
bad.SetMetricToSegmentation()  # needs the VSI array, which a plain sphere has not
bad.AddObserver(vtkCommand.ErrorEvent, lambda obj, ev: errors.append(ev))
bad.Update()
check(len(errors) == 1, "a missing VSI array is a VTK error (%d errors)" % len(errors))
messages = []
bad.SetWeights(0.5, 0.2, 0.0, 0.0)
bad.AddObserver(vtkCommand.ErrorEvent,
                lambda obj, ev, data=None: messages.append(ev))
bad.Update()
check(len(errors) == 2 and bad.GetOutput().GetNumberOfCells() == 0,
      "weights not summing to 1 are a VTK error and give no output")

finish()
