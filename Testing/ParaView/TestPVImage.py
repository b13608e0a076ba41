"""pvpython regression image test: SaveScreenshot of the T shape segmented into 2 parts by the
plugin (categorical colours by PartId, fixed camera and size) compared with the baseline
Testing/Data/Baseline/TestPVImage.png by vtkImageDifference, the measure of VTK's regression
tests, with their threshold of 10. With --wrong the two part colours are swapped, and the test
passes only when that picture FAILS the comparison (so the comparison can fail).
The picture is kept in the temporary folder (TestPVImage-picture.png): a new baseline is that
file, looked at and copied to Testing/Data/Baseline.
Usage: xvfb-run pvpython TestPVImage.py [--wrong]"""
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pvtest  # noqa: E402

from paraview.simple import (ColorBy, CreateView, GetColorTransferFunction, SaveScreenshot,  # noqa: E402
                             Show)
from paraview.vtk.vtkIOImage import vtkPNGReader  # noqa: E402
from paraview.vtk.vtkImagingCore import vtkImageDifference  # noqa: E402

THRESHOLD = 10.0
SIZE = [300, 300]
PART_COLOURS = [[0.85, 0.33, 0.10], [0.00, 0.45, 0.74]]  # part 0, part 1
wrong = "--wrong" in sys.argv
baseline = os.path.join(pvtest.BASELINES, "TestPVImage.png")

pvtest.load_plugin(globals())
reader, refs, vsi = pvtest.part_aware_pipeline(os.path.join(pvtest.DATA, "t_shape.off"),
                                               globals())
segmentation = PartAwareSegmentation(Input=vsi, NumberOfParts=2)  # noqa: F821 (the plugin's)

view = CreateView("RenderView")
view.ViewSize = SIZE
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
view.Background = [1, 1, 1]
view.CameraFocalPoint = [0, 0, 1.5]
view.CameraPosition = [7, -10, 5.5]
view.CameraViewUp = [0, 0, 1]
view.CameraViewAngle = 30
display = Show(segmentation, view)
ColorBy(display, ("CELLS", "PartId"))
display.SetScalarBarVisibility(view, False)
lut = GetColorTransferFunction("PartId")
lut.InterpretValuesAsCategories = 1
lut.Annotations = ["0", "0", "1", "1"]
colours = PART_COLOURS[::-1] if wrong else PART_COLOURS
lut.IndexedColors = colours[0] + colours[1]


def image_error(picture, reference):
    readers = []
    for path in (picture, reference):
        r = vtkPNGReader()
        r.SetFileName(path)
        r.Update()
        readers.append(r)
    difference = vtkImageDifference()
    difference.SetInputConnection(readers[0].GetOutputPort())
    difference.SetImageConnection(readers[1].GetOutputPort())
    difference.Update()
    return difference.GetThresholdedError()


checks = pvtest.Checks()
kept = os.path.join(tempfile.gettempdir(), "TestPVImage-%s.png" % ("wrong" if wrong else "picture"))
SaveScreenshot(kept, view, ImageResolution=SIZE)
checks.check(os.path.exists(kept) and os.path.getsize(kept) > 0, "SaveScreenshot wrote " + kept)
if not checks.check(os.path.exists(baseline), "the baseline %s exists (a new one: look at %s, "
                    "copy it there)" % (baseline, kept)):
    checks.finish()
error = image_error(kept, baseline)
print("thresholded error against the baseline: %.3f (threshold %g); the picture: %s"
      % (error, THRESHOLD, kept))
if wrong:
    checks.check(error > THRESHOLD, "swapped part colours FAIL the image comparison")
else:
    checks.check(error <= THRESHOLD, "the picture matches the baseline")
checks.finish()
