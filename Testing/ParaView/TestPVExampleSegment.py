"""pvpython: Examples/ParaView/segment.py, run as a user would (a child pvpython, --plugin,
--parts 2, the T), exits 0 and writes a screenshot (a PNG of the requested size that is not one
colour) and a .vtp in inline binary (not appended: ParaView 5.11 on an up-to-date Debian 12
cannot read appended files) whose PartId, read back with ParaView's reader, equals
`partaware segment --parts 2 --seg` face for face; run again with PV_PLUGIN_PATH instead of
--plugin, it works too.
Usage: xvfb-run pvpython TestPVExampleSegment.py"""
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pvtest  # noqa: E402

from paraview.simple import OpenDataFile  # noqa: E402
from paraview.vtk.vtkIOImage import vtkPNGReader  # noqa: E402

example = os.path.join(os.environ.get("PARTAWARE_SOURCE_DIR", ""), "Examples", "ParaView",
                       "segment.py")
mesh = os.path.join(pvtest.DATA, "t_shape.off")
checks = pvtest.Checks()
with tempfile.TemporaryDirectory() as tmp:
    run = subprocess.run([os.environ["PARTAWARE_PVPYTHON"], example, "--plugin", pvtest.PLUGIN,
                          "--parts", "2", mesh, tmp], capture_output=True, text=True)
    print(run.stdout, run.stderr)
    checks.check(run.returncode == 0, "the example exits 0 (%d)" % run.returncode)
    png, vtp = (os.path.join(tmp, "t_shape_parts" + e) for e in (".png", ".vtp"))
    if checks.check(os.path.exists(png) and os.path.exists(vtp), "it wrote the .png and .vtp"):
        picture = vtkPNGReader()
        picture.SetFileName(png)
        picture.Update()
        image = picture.GetOutput()
        checks.check(image.GetDimensions()[:2] == (800, 600), "an 800 x 600 screenshot")
        scalars = image.GetPointData().GetScalars()
        colours = {scalars.GetTuple(i) for i in range(0, scalars.GetNumberOfTuples(), 97)}
        checks.check(len(colours) >= 3, "the screenshot shows more than a background (%d colours)"
                     % len(colours))
        with open(vtp, "rb") as f:
            head = f.read(4096)
        checks.check(b"AppendedData" not in head and b'format="binary"' in head,
                     "the .vtp is inline binary")
        _, labels = pvtest.fetch_cell_array(OpenDataFile(vtp), "PartId")
        seg = os.path.join(tmp, "cli.seg")
        pvtest.run_tool("segment", mesh, "--parts", 2, "--seg", seg, "--quiet")
        cli = pvtest.read_seg(seg)
        checks.check(labels == cli and len(cli) == 4400,
                     "the .vtp's PartId equals the CLI's .seg (%d faces differ)"
                     % sum(a != b for a, b in zip(labels or [], cli)))
    # the other way to load it: PV_PLUGIN_PATH, no --plugin
    env = dict(os.environ, PV_PLUGIN_PATH=os.path.dirname(pvtest.PLUGIN))
    del env["PARTAWARE_PLUGIN"]
    auto = subprocess.run([os.environ["PARTAWARE_PVPYTHON"], example, "--parts", "2", mesh,
                           os.path.join(tmp, "auto")],
                          capture_output=True, text=True, env=env)
    print(auto.stdout, auto.stderr)
    checks.check(auto.returncode == 0 and
                 os.path.exists(os.path.join(tmp, "auto", "t_shape_parts.vtp")),
                 "with PV_PLUGIN_PATH and no --plugin it runs too (%d)" % auto.returncode)
checks.finish()
