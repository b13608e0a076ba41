"""Runs an example script of Examples/Python on the bundled T shape in a scratch folder and checks
what it wrote: the .vtp has the expected arrays and, for segmentations, the .seg one label per face.
Usage: RunExample.py SCRIPT"""
import os
import subprocess
import sys
import tempfile

from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

script = sys.argv[1]
data = os.environ["PARTAWARE_DATA_DIR"]
mesh = os.path.join(data, "t_shape.off")
with tempfile.TemporaryDirectory() as tmp:
    vtp = os.path.join(tmp, "out.vtp")
    if "segmentation" in script:
        seg = os.path.join(tmp, "out.seg")
        args = [mesh, "2", vtp, seg]
    else:
        args = [mesh, vtp, "0"]
    subprocess.run([sys.executable, script] + args, check=True)
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(vtp)
    reader.Update()
    cd = reader.GetOutput().GetCellData()
    nf = reader.GetOutput().GetNumberOfCells()
    ok = nf == 4400
    if "segmentation" in script:
        labels = [int(line) for line in open(seg)]
        ok = ok and len(labels) == nf and sorted(set(labels)) == [0, 1]
        ok = ok and cd.GetArray("PartId") is not None
        # the two parts are the post and the bar: one part holds the faces low on the post
        low = [labels[i] for i in range(nf)
               if reader.GetOutput().GetCell(i).GetBounds()[5] < 1.5]
        ok = ok and len(set(low)) == 1
    else:
        ok = ok and cd.GetArray("PartAwareDistance") is not None
    print("1 passed, 0 failed" if ok else "0 passed, 1 failed")
    sys.exit(0 if ok else 1)
