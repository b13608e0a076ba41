"""vtkPartAwareRegistration from Python: a translated copy of the T shape (both inputs with
VSIs) maps every vertex to itself, or to its image under one of the T's mirror symmetries
(x -> -x, y -> -y: intrinsically as good), the embedding ports have one point per vertex, and
bad input reaches Python as an error event.
"""
import math
import os
import sys

from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkCommonTransforms import vtkTransform
from vtkmodules.vtkFiltersGeneral import vtkTransformPolyDataFilter
from vtkmodules.vtkFiltersSources import vtkPlaneSource

from partaware import (vtkPartAwareOFFReader, vtkPartAwareReferencePoints,
                       vtkPartAwareRegistration, vtkPartAwareVolumetricShapeImage)

from checks import DATA, check, finish


def with_vsi(port):
    refs = vtkPartAwareReferencePoints()
    refs.SetInputConnection(port)
    vsi = vtkPartAwareVolumetricShapeImage()
    vsi.SetInputConnection(refs.GetOutputPort(0))
    return refs, vsi


data = DATA
reader = vtkPartAwareOFFReader()
reader.SetFileName(os.path.join(data, "t_shape.off"))
transform = vtkTransform()
transform.Translate(3.0, -1.0, 0.5)  # a translation leaves even the VSIs unchanged
moved = vtkTransformPolyDataFilter()
moved.SetInputConnection(reader.GetOutputPort())
moved.SetTransform(transform)
source_stage = with_vsi(reader.GetOutputPort())
target_stage = with_vsi(moved.GetOutputPort())

reg = vtkPartAwareRegistration()
check(reg.GetWeights() == (0.1, 0.9), "defaults are the paper's registration weights")
reg.SetSourceConnection(source_stage[1].GetOutputPort(0))
reg.SetTargetConnection(target_stage[1].GetOutputPort(0))
progress = []
reg.AddObserver(vtkCommand.ProgressEvent, lambda o, e: progress.append(o.GetProgress()))
reg.Update()
out = reg.GetOutput(0)
n = out.GetNumberOfPoints()
corr = out.GetPointData().GetArray("CorrespondingVertex")
dist = out.GetPointData().GetArray("CorrespondenceDistance")
check(corr is not None and dist is not None, "output arrays present")
if corr is not None:
    target = moved.GetOutput()
    worst = {}
    for sx in (1, -1):
        for sy in (1, -1):
            w = 0.0
            for i in range(n):
                p = out.GetPoint(i)
                q = target.GetPoint(int(corr.GetTuple1(i)))
                w = max(w, math.dist((sx * p[0] + 3.0, sy * p[1] - 1.0, p[2] + 0.5), q))
            worst[(sx, sy)] = w
    # the T is 3 x 1 x 3 with mesh edges of 0.1: a wrong vertex is at least 0.1 away
    check(min(worst.values()) < 1e-6,
          "translated copy maps every vertex to itself or its mirror image (worst %s)" % worst)
check(reg.GetOutput(1).GetNumberOfPoints() == n, "source embedding port")
check(reg.GetOutput(2).GetNumberOfPoints() == n, "target embedding port")
emb = reg.GetOutput(1).GetPointData().GetArray("Embedding")
check(emb is not None and emb.GetNumberOfComponents() == 6, "embedding array of dimension 6")
check(len(progress) > 2 and progress[-1] == 1.0, "progress events")

# bad input: a quad plane (not a triangle mesh), a missing VSI array, mismatched VSIs
errors = []
bad = vtkPartAwareRegistration()
bad.AddObserver(vtkCommand.ErrorEvent, lambda o, e: errors.append(e))
bad.GetExecutive().AddObserver(vtkCommand.ErrorEvent, lambda o, e: None)
plane = vtkPlaneSource()
bad.SetSourceConnection(plane.GetOutputPort())
bad.SetTargetConnection(reader.GetOutputPort())
bad.Update()
check(len(errors) >= 1, "quad input is an error")
errors.clear()
bad.SetSourceConnection(reader.GetOutputPort())  # no VSI array, Gamma 0.9
bad.Update()
check(len(errors) >= 1, "missing VSI array is an error")
errors.clear()
few = vtkPartAwareVolumetricShapeImage()  # 50 directions against the source's 100
few.SetInputConnection(target_stage[0].GetOutputPort(0))
few.SetNumberOfDirections(50)
bad.SetSourceConnection(source_stage[1].GetOutputPort(0))
bad.SetTargetConnection(few.GetOutputPort(0))
bad.Update()
check(len(errors) >= 1, "VSIs with different numbers of directions are an error")
errors.clear()
bad.SetSourceConnection(reader.GetOutputPort())
bad.SetTargetConnection(reader.GetOutputPort())
bad.SetWeights(1.0, 0.0)
bad.Update()
check(not errors and bad.GetOutput(0).GetNumberOfPoints() == n, "geodesic-only needs no VSI")

finish()
