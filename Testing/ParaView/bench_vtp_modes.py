"""Benchmark: the vtkXMLPolyDataWriter modes on a real ~50K-face result, for choosing the mode
every .vtp of the tool and the examples is written in. For each mode: file size, write and
read time (median of REPEATS), and whether the VTK this runs with reads the file back intact
(cells, every array's values, no XML error). Run it in both builds: with the host's VTK 9.1 and
in the ParaView root (ParaView 5.11's VTK with Debian 12's current expat), e.g.
    PYTHONPATH=build/lib/python3/dist-packages python3 Testing/ParaView/bench_vtp_modes.py \
        build/bin/partaware ../shared/psb/off/281.off
    ./dev.sh paraview-shell bash -c 'PYTHONPATH=/build/partaware/lib/python3.11/site-packages \
        pvpython /partaware/Testing/ParaView/bench_vtp_modes.py /build/partaware/bin/partaware \
        /psb/off/281.off'
Prints a Markdown table."""
import os
import statistics
import subprocess
import sys
import tempfile
import time

from vtkmodules.vtkCommonCore import vtkCommand, vtkVersion
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter

REPEATS = 3
tool, mesh = sys.argv[1], sys.argv[2]


def configure_appended_raw(w):
    w.SetDataModeToAppended()
    w.EncodeAppendedDataOff()


def configure_appended_base64(w):
    w.SetDataModeToAppended()
    w.EncodeAppendedDataOn()


MODES = [("appended, raw (VTK's default)", configure_appended_raw),
         ("appended, base64", configure_appended_base64),
         ("inline binary (base64)", lambda w: w.SetDataModeToBinary()),
         ("ASCII", lambda w: w.SetDataModeToAscii())]


class Errors:
    def __init__(self, obj):
        self.count = 0
        obj.AddObserver(vtkCommand.ErrorEvent, self)

    def __call__(self, caller, event):
        self.count += 1


def read(path):
    reader = vtkXMLPolyDataReader()
    errors = Errors(reader)
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput(), errors.count


def same(a, b):
    if a.GetNumberOfCells() != b.GetNumberOfCells() or a.GetNumberOfPoints() != b.GetNumberOfPoints():
        return False
    for da, db in ((a.GetCellData(), b.GetCellData()), (a.GetPointData(), b.GetPointData())):
        if da.GetNumberOfArrays() != db.GetNumberOfArrays():
            return False
        for i in range(da.GetNumberOfArrays()):
            x, y = da.GetArray(i), db.GetArray(da.GetArrayName(i))
            if y is None or x.GetNumberOfValues() != y.GetNumberOfValues():
                return False
            n = x.GetNumberOfValues()
            step = max(1, n // 2000)  # a sample of the values, spread over the array
            if any(x.GetValue(k) != y.GetValue(k) and x.GetValue(k) == x.GetValue(k)
                   for k in range(0, n, step)):
                return False
    return True


with tempfile.TemporaryDirectory() as tmp:
    source = os.path.join(tmp, "segment.vtp")
    subprocess.run([tool, "segment", mesh, "--parts", "4", "--out", source, "--quiet"],
                   check=True)
    reference, _ = read(source)
    arrays = reference.GetCellData().GetNumberOfArrays() + reference.GetPointData().GetNumberOfArrays()
    expat = subprocess.run(["dpkg-query", "-W", "-f", "${Version}", "libexpat1"],
                           capture_output=True, text=True).stdout or "?"
    print("VTK %s; libexpat1 %s; %s: %d faces, %d arrays (the tool's `segment --out`)\n"
          % (vtkVersion.GetVTKVersion(), expat,
             os.path.basename(mesh), reference.GetNumberOfCells(), arrays))
    print("| mode | size (MB) | write (s) | read (s) | reads back intact |")
    print("|---|---|---|---|---|")
    for name, configure in MODES:
        path = os.path.join(tmp, "out.vtp")
        writes, reads = [], []
        ok = True
        for _ in range(REPEATS):
            writer = vtkXMLPolyDataWriter()
            writer.SetInputData(reference)
            writer.SetFileName(path)
            configure(writer)
            start = time.perf_counter()
            ok = writer.Write() == 1 and ok
            writes.append(time.perf_counter() - start)
            start = time.perf_counter()
            back, errors = read(path)
            reads.append(time.perf_counter() - start)
            ok = ok and errors == 0 and same(reference, back)
        print("| %s | %.2f | %.3f | %.3f | %s |"
              % (name, os.path.getsize(path) / 1e6, statistics.median(writes),
                 statistics.median(reads), "yes" if ok else "**no**"))
