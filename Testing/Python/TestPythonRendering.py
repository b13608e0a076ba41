"""Regression image test from Python: the part-aware pipeline's distance field on the T shape,
coloured as in the paper (hue ramp, blue = small), compared with a baseline by
vtkmodules.test.Testing.compareImage (fixed camera and size, multisampling off). A reversed colour
map must fail the same comparison. Missing baseline: set PARTAWARE_UPDATE_BASELINES=1 once."""
import os
import shutil
import sys

from vtkmodules.vtkCommonCore import vtkLookupTable
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderer,
                                         vtkRenderWindow)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL render window)
from vtkmodules.test import Testing

from partaware import vtkPartAwareDistance, vtkPartAwareOFFReader

data = os.environ["PARTAWARE_DATA_DIR"]
baselines = os.environ["PARTAWARE_BASELINE_DIR"]
baseline = os.path.join(baselines, "TestPythonRendering_Distance.png")

reader = vtkPartAwareOFFReader()
reader.SetFileName(os.path.join(data, "t_shape.off"))
distance = vtkPartAwareDistance()
distance.SetInputConnection(reader.GetOutputPort())
distance.SetMetricToGeodesicAngular()
distance.SetSourceFace(48)
distance.Update()
field_range = distance.GetOutput().GetPointData().GetArray("PartAwareDistance").GetRange()


def render(hue_start, hue_end):
    lut = vtkLookupTable()
    lut.SetHueRange(hue_start, hue_end)
    lut.SetSaturationRange(1, 1)
    lut.SetValueRange(1, 1)
    lut.SetTableRange(field_range)
    lut.Build()
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(distance.GetOutputPort())
    mapper.SetScalarModeToUsePointFieldData()
    mapper.SelectColorArray("PartAwareDistance")
    mapper.SetLookupTable(lut)
    mapper.SetScalarRange(field_range)
    actor = vtkActor()
    actor.SetMapper(mapper)
    renderer = vtkRenderer()
    renderer.SetBackground(1, 1, 1)
    renderer.AddActor(actor)
    camera = renderer.GetActiveCamera()
    camera.SetFocalPoint(0, 0, 1.5)
    camera.SetPosition(0, -12, 1.5)
    camera.SetViewUp(0, 0, 1)
    renderer.ResetCameraClippingRange()
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(0)
    window.SetSize(300, 300)
    window.AddRenderer(renderer)
    window.Render()
    return window


window = render(0.6667, 0.0)
if not os.path.exists(baseline) and os.environ.get("PARTAWARE_UPDATE_BASELINES"):
    try:
        Testing.compareImage(window, baseline, threshold=10)
    except RuntimeError:
        pass
    created = Testing._getTempImagePath(baseline)
    shutil.copy(created, baseline)
    print("wrote the missing baseline", baseline)
    sys.exit(1)

failures = 0
try:
    Testing.compareImage(window, baseline, threshold=10)
except Exception as error:  # compareImage raises on a mismatch
    print("FAIL: the picture differs from the baseline:", error)
    failures += 1

wrong = render(0.0, 0.6667)  # red for small values: must not match
try:
    Testing.compareImage(wrong, baseline, threshold=10)
    print("FAIL: a reversed colour map passed the image comparison")
    failures += 1
except Exception:
    pass

print("%d passed, %d failed" % (2 - failures, failures))
sys.exit(1 if failures else 0)
