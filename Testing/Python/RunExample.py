"""Runs an example script of Examples/Python on the bundled T shape in a scratch folder and checks
what it wrote: the .vtp has the expected arrays and, for segmentations, the .seg one label per face;
for sampling, the sample count, the samples and the tessellation.
Usage: RunExample.py SCRIPT"""
import os
import subprocess
import sys
import tempfile

from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

script = sys.argv[1]
name = os.path.basename(script)
data = os.environ["PARTAWARE_DATA_DIR"]
mesh = os.path.join(data, "t_shape.off")
with tempfile.TemporaryDirectory() as tmp:
    vtp = os.path.join(tmp, "out.vtp")
    if "segmentation" in name:
        seg = os.path.join(tmp, "out.seg")
        args = [mesh, "2", vtp, seg]
    elif "sampling" in name:
        samples_vtp = os.path.join(tmp, "samples.vtp")
        tess_vtp = os.path.join(tmp, "tess.vtp")
        args = [mesh, vtp, "0.05", samples_vtp, tess_vtp]
    else:
        args = [mesh, vtp, "0"]
    subprocess.run([sys.executable, script] + args, check=True)
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(vtp)
    reader.Update()
    cd = reader.GetOutput().GetCellData()
    nf = reader.GetOutput().GetNumberOfCells()
    ok = nf == 4400
    if "segmentation" in name:
        labels = [int(line) for line in open(seg)]
        ok = ok and len(labels) == nf and sorted(set(labels)) == [0, 1]
        ok = ok and cd.GetArray("PartId") is not None
        # the two parts are the post and the bar: one part holds the faces low on the post
        low = [labels[i] for i in range(nf)
               if reader.GetOutput().GetCell(i).GetBounds()[5] < 1.5]
        ok = ok and len(set(low)) == 1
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
        ok = ok and cd.GetArray("PartAwareDistance") is not None
    print("1 passed, 0 failed" if ok else "0 passed, 1 failed")
    sys.exit(0 if ok else 1)
