"""Runs an example (a script of Examples/Python, or an executable of Examples/Cxx) on a bundled
mesh in a scratch folder and checks its exit code and what it wrote: distances finite, 0 at the
source face and positive elsewhere; for segmentations one label per face and the T's post and
bar as the two parts; for sampling, the sample count, the samples and the tessellation; for the
core-only example, the mesh's counts and a finite positive largest distance.
Usage: RunExample.py SCRIPT_OR_EXECUTABLE"""
import math
import os
import re
import subprocess
import sys
import tempfile

from vtkmodules.vtkIOXML import vtkXMLPolyDataReader


def distances_ok(cd, nf, source):
    """The cell array PartAwareDistance: one finite value per face, 0 at `source`, > 0 elsewhere."""
    a = cd.GetArray("PartAwareDistance")
    if a is None or a.GetNumberOfTuples() != nf:
        print("no PartAwareDistance array with one value per face")
        return False
    d = [a.GetTuple1(i) for i in range(nf)]
    bad = [i for i in range(nf) if not math.isfinite(d[i]) or (d[i] <= 0) != (i == source)]
    if bad:
        print("%d faces with a wrong distance, e.g. face %d: %g" % (len(bad), bad[0], d[bad[0]]))
    return not bad


script = sys.argv[1]
name = os.path.basename(script)
data = os.environ["PARTAWARE_DATA_DIR"]
mesh = os.path.join(data, "t_shape.off")
command = [sys.executable, script] if script.endswith(".py") else [script]
if name == "CoreOnlyDistance":
    out = subprocess.run(command + [os.path.join(data, "snake.off"), "0"], check=True,
                         capture_output=True, text=True).stdout
    print(out, end="")
    m = re.search(r"faces 4512, dual edges 6768, max part-aware distance from face 0: (\S+)", out)
    ok = m is not None and math.isfinite(float(m.group(1))) and float(m.group(1)) > 0
    print("1 passed, 0 failed" if ok else "0 passed, 1 failed")
    sys.exit(0 if ok else 1)
with tempfile.TemporaryDirectory() as tmp:
    vtp = os.path.join(tmp, "out.vtp")
    if name == "FilterPipeline":
        args = [mesh, vtp, "2"]
    elif "segmentation" in name:
        seg = os.path.join(tmp, "out.seg")
        args = [mesh, "2", vtp, seg]
    elif "sampling" in name:
        samples_vtp = os.path.join(tmp, "samples.vtp")
        tess_vtp = os.path.join(tmp, "tess.vtp")
        args = [mesh, vtp, "0.05", samples_vtp, tess_vtp]
    else:
        args = [mesh, vtp, "0"]
    subprocess.run(command + args, check=True)
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(vtp)
    reader.Update()
    cd = reader.GetOutput().GetCellData()
    nf = reader.GetOutput().GetNumberOfCells()
    ok = nf == 4400
    if name == "FilterPipeline" or "segmentation" in name:
        if "segmentation" in name:
            labels = [int(line) for line in open(seg)]
        else:  # the pipeline's output holds the distance from face 0 and the parts
            ok = ok and distances_ok(cd, nf, 0)
            part = cd.GetArray("PartId")
            labels = [int(part.GetTuple1(i)) for i in range(nf)] if part else []
        ok = ok and len(labels) == nf and sorted(set(labels)) == [0, 1]
        ok = ok and cd.GetArray("PartId") is not None
        # the two parts are the post and the bar: one part holds the faces low on the post, the
        # other the faces high on the bar
        bounds = [reader.GetOutput().GetCell(i).GetBounds() for i in range(nf)] if ok else []
        low = {labels[i] for i in range(len(bounds)) if bounds[i][5] < 1.5}
        high = {labels[i] for i in range(len(bounds)) if bounds[i][4] > 2.5}
        ok = ok and len(low) == 1 and len(high) == 1 and low != high
    elif "sampling" in name:
        # 5 % of 4400 faces = 220 samples: flagged on the mesh, as points, as tessellation vertices
        flags = cd.GetArray("PartAwareSample")
        ok = ok and flags is not None and cd.GetArray("PartAwareSampleRegion") is not None
        ok = ok and cd.GetArray("PartAwareSampleDistance") is not None
        ok = ok and sum(flags.GetValue(i) for i in range(nf)) == 220
        for path in (samples_vtp, tess_vtp):
            r = vtkXMLPolyDataReader()
            r.SetFileName(path)
            r.Update()
            ok = ok and r.GetOutput().GetNumberOfPoints() == 220
            ok = ok and r.GetOutput().GetPointData().GetArray("FaceId") is not None
        ok = ok and r.GetOutput().GetNumberOfPolys() > 220
    else:
        ok = ok and distances_ok(cd, nf, 0)
    print("1 passed, 0 failed" if ok else "0 passed, 1 failed")
    sys.exit(0 if ok else 1)
