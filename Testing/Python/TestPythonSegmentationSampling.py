"""vtkPartAwareSegmentation (both methods), vtkPartAwareSampling and
vtkPartAwareSampleTessellation from Python, with the results checked: the T's post and bar as the
two parts, the fuzzy arrays, the sample count and regions, a closed tessellation; and every
PartAware filter and the reader reporting bad input as an error event whose message names the
problem.
"""
import os

from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkCommonDataModel import vtkPolyData

import partaware
from partaware import (vtkPartAwareOFFReader, vtkPartAwareReferencePoints,
                       vtkPartAwareSampleTessellation, vtkPartAwareSampling,
                       vtkPartAwareSegmentation, vtkPartAwareVolumetricShapeImage)

from checks import DATA, check, finish

reader = vtkPartAwareOFFReader()
reader.SetFileName(os.path.join(DATA, "t_shape.off"))
refs = vtkPartAwareReferencePoints()
refs.SetInputConnection(reader.GetOutputPort())
vsi = vtkPartAwareVolumetricShapeImage()
vsi.SetInputConnection(refs.GetOutputPort(0))
vsi.Update()
mesh = vsi.GetOutput(0)
nf = mesh.GetNumberOfCells()
check(nf == 4400, "the T has 4400 faces")


def on_post(f):
    """The post: |x|, |y| <= 0.5 and z <= 2 (Data/t_shape.off's header)."""
    b = mesh.GetCell(f).GetBounds()
    e = 1e-9
    return b[5] <= 2 + e and all(abs(v) <= 0.5 + e for v in b[:4])


post = [on_post(f) for f in range(nf)]


def agreement(labels):
    """Share of faces whose part is the post's or the bar's (better of the two namings)."""
    same = sum((labels[f] == 1) == post[f] for f in range(nf)) / nf
    return max(same, 1 - same)


# segmentation: spectral with the part-aware metric, fuzzy with geodesic-angular weights (the
# C++ filter test gives the measured agreements: 0.9927 and 0.8605)
for method, bound in (("spectral", 0.98), ("fuzzy", 0.85)):
    seg = vtkPartAwareSegmentation()
    seg.SetInputConnection(vsi.GetOutputPort(0))
    if method == "fuzzy":
        seg.SetMethodToFuzzy()
        seg.SetWeights(0.1, 0.9, 0.0, 0.0)
    seg.SetNumberOfParts(2)
    seg.Update()
    out = seg.GetOutput()
    ids = out.GetCellData().GetArray("PartId")
    check(seg.GetNumberOfPartsFound() == 2, method + ": two parts")
    check(ids is not None and ids.GetNumberOfTuples() == nf, method + ": PartId per face")
    if ids is not None and ids.GetNumberOfTuples() == nf:
        labels = [int(ids.GetTuple1(f)) for f in range(nf)]
        check(sorted(set(labels)) == [0, 1], method + ": labels 0 and 1")
        a = agreement(labels)
        check(a >= bound, "%s: post/bar agreement %.4f >= %.2f" % (method, a, bound))
    memberships = out.GetCellData().GetArray("PartMembership")
    region = out.GetCellData().GetArray("FuzzyRegion")
    if method == "fuzzy":
        check(memberships is not None and memberships.GetNumberOfComponents() == 2,
              "fuzzy: PartMembership with k components")
        check(region is not None and
              sum(region.GetTuple1(f) for f in range(nf)) == seg.GetNumberOfFuzzyFaces() > 0,
              "fuzzy: FuzzyRegion flags NumberOfFuzzyFaces faces")
    else:
        check(memberships is None and region is None, "spectral: no fuzzy arrays")

# sampling and tessellation: 5 % of the faces, each face in the region of a sample, and a closed
# triangulated surface over the samples
sampling = vtkPartAwareSampling()
sampling.SetInputConnection(vsi.GetOutputPort(0))
sampling.SetSamplingRate(0.05)
tessellation = vtkPartAwareSampleTessellation()
tessellation.SetInputConnection(sampling.GetOutputPort(0))
tessellation.Update()
samples = sampling.GetOutput(1)
check(samples.GetNumberOfPoints() == 220, "the sample port has 220 points")
cd = sampling.GetOutput(0).GetCellData()
region = cd.GetArray("PartAwareSampleRegion")
flags = cd.GetArray("PartAwareSample")
check(region is not None and flags is not None, "sample arrays on the mesh")
if region is not None and flags is not None:
    regions = [int(region.GetTuple1(f)) for f in range(nf)]
    check(sorted(set(regions)) == list(range(220)), "every region 0..219 holds faces")
    sample_faces = [f for f in range(nf) if flags.GetTuple1(f) == 1]
    check(len(sample_faces) == 220, "220 faces flagged")
    check(sorted(regions[f] for f in sample_faces) == list(range(220)),
          "each sample face lies in its own region")
t = tessellation.GetOutput()
check(t.GetNumberOfPoints() == 220, "one tessellation vertex per sample")
edges = {}
for c in range(t.GetNumberOfCells()):
    ids = t.GetCell(c).GetPointIds()
    check(ids.GetNumberOfIds() == 3, "tessellation triangles")
    for k in range(3):
        e = tuple(sorted((ids.GetId(k), ids.GetId((k + 1) % 3))))
        edges[e] = edges.get(e, 0) + 1
defects = sum(1 for n in edges.values() if n != 2)
check(t.GetNumberOfCells() > 220 and defects <= 5,
      "a nearly closed tessellation: %d triangles, %d defect edges" % (t.GetNumberOfCells(), defects))

# every filter: an empty input is an error event that says so
messages = []


@calldata_type(VTK_STRING)
def on_error(obj, event, message):
    messages.append(message)


empty = vtkPolyData()
names = sorted(n for n in dir(partaware) if n.startswith("vtkPartAware"))
checked = 0
for name in names:
    try:
        f = getattr(partaware, name)()
    except TypeError:  # an abstract base class
        continue
    if f.GetNumberOfInputPorts() == 0:  # readers
        continue
    f.AddObserver(vtkCommand.ErrorEvent, on_error)
    f.GetExecutive().AddObserver(vtkCommand.ErrorEvent, lambda o, e: None)
    for port in range(f.GetNumberOfInputPorts()):
        f.SetInputDataObject(port, empty)
    messages.clear()
    f.Update()
    check(any("empty" in m.lower() or "no triangles" in m.lower() or "no cell" in m.lower()
              for m in messages), "%s: empty input is an error naming it: %s" % (name, messages))
    checked += 1
check(checked >= 8, "%d filters checked" % checked)
# the reader: a missing file is an error naming it
bad_reader = vtkPartAwareOFFReader()
bad_reader.AddObserver(vtkCommand.ErrorEvent, on_error)
bad_reader.GetExecutive().AddObserver(vtkCommand.ErrorEvent, lambda o, e: None)
bad_reader.SetFileName(os.path.join(DATA, "no_such_mesh.off"))
messages.clear()
bad_reader.Update()
check(any("no_such_mesh.off" in m for m in messages), "reader: missing file named: %s" % messages)

finish()
