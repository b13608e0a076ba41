"""Fixture of the TestBatch* tests: writes the 8-mesh set into $PARTAWARE_BATCH_WORK/meshes and
segments each mesh with the tool, `partaware segment MESH --parts K --seg reference/NAME.seg`,
the labels the batch must reproduce.

The set: the T and the snake as .off, and converted by VTK's writers to .ply, .vtp, .stl, .obj,
.vtk (each format goes through the reader the tool picks by extension), plus a snake moved far
from the origin and scaled up; with ../shared/psb present, 4 of the converted shapes give way
to the 4 smallest benchmark meshes (with the benchmark's k)."""

import os
import shutil
import subprocess
import sys
import time

from TestBatchCommon import DATA, MESHES, PSB, REFERENCE, TOOL, WORK, psb_present

from vtkmodules.vtkCommonTransforms import vtkTransform
from vtkmodules.vtkFiltersGeneral import vtkTransformPolyDataFilter
from vtkmodules.vtkIOGeometry import vtkOBJWriter, vtkSTLWriter
from vtkmodules.vtkIOLegacy import vtkPolyDataWriter
from vtkmodules.vtkIOPLY import vtkPLYWriter
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

from partaware import vtkPartAwareOFFReader

# k of the T (its bar and post) and of the snake (0: the automatic choice)
K = {"t_shape": 2, "snake": 0}
PSB_MESHES = ("341", "343", "124", "243")  # the smallest: 3322 to 6312 faces


def read_off(path):
    r = vtkPartAwareOFFReader()
    r.SetFileName(path)
    r.Update()
    return r.GetOutput()


def write(writer_class, mesh, path):
    w = writer_class()
    w.SetInputData(mesh)
    w.SetFileName(path)
    if not w.Write():
        sys.exit("could not write " + path)


def write_off(mesh, path):
    lines = ["OFF", "%d %d 0" % (mesh.GetNumberOfPoints(), mesh.GetNumberOfCells())]
    for i in range(mesh.GetNumberOfPoints()):
        lines.append("%.17g %.17g %.17g" % mesh.GetPoint(i))
    for c in range(mesh.GetNumberOfCells()):
        ids = mesh.GetCell(c).GetPointIds()
        lines.append("3 %d %d %d" % (ids.GetId(0), ids.GetId(1), ids.GetId(2)))
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def main():
    shutil.rmtree(WORK, ignore_errors=True)
    os.makedirs(MESHES)
    os.makedirs(REFERENCE)
    t = os.path.join(DATA, "t_shape.off")
    snake = os.path.join(DATA, "snake.off")
    entries = []  # (name, k, file name)
    shutil.copy(t, os.path.join(MESHES, "t_shape.off"))
    shutil.copy(snake, os.path.join(MESHES, "snake.off"))
    entries += [("t_shape", K["t_shape"], "t_shape.off"), ("snake", K["snake"], "snake.off")]
    tm, sm = read_off(t), read_off(snake)
    conversions = [("t_shape_ply", "t_shape", tm, vtkPLYWriter, "ply"),
                   ("snake_stl", "snake", sm, vtkSTLWriter, "stl"),
                   ("t_shape_vtp", "t_shape", tm, vtkXMLPolyDataWriter, "vtp"),
                   ("snake_obj", "snake", sm, vtkOBJWriter, "obj"),
                   ("t_shape_vtk", "t_shape", tm, vtkPolyDataWriter, "vtk")]
    if psb_present():
        print("PSB present (%s): meshes %s join the set" % (PSB, ", ".join(PSB_MESHES)))
        with open(os.path.join(PSB, "nseg-by-model.txt")) as f:
            nseg = f.read().split()
        for n in PSB_MESHES:
            shutil.copy(os.path.join(PSB, "off", n + ".off"), os.path.join(MESHES, n + ".off"))
            entries.append((n, int(nseg[int(n) - 1]), n + ".off"))
        conversions = conversions[:2]
    else:
        print("PSB absent (%s): the set is the Data/ shapes only" % (PSB or "not configured"))
        transform = vtkTransform()
        transform.Translate(5.0e3, -7.0e3, 2.0e3)
        transform.Scale(1.0e3, 1.0e3, 1.0e3)
        moved = vtkTransformPolyDataFilter()
        moved.SetTransform(transform)
        moved.SetInputData(sm)
        moved.Update()
        write_off(moved.GetOutput(), os.path.join(MESHES, "snake_far.off"))
        entries.append(("snake_far", K["snake"], "snake_far.off"))
    for name, shape, mesh, writer_class, ext in conversions:
        write(writer_class, mesh, os.path.join(MESHES, name + "." + ext))
        entries.append((name, K[shape], name + "." + ext))
    entries.sort()
    with open(os.path.join(MESHES, "parts.txt"), "w") as f:
        for name, k, file_name in entries:
            f.write("%s %d %s\n" % (name, k, file_name))

    start = time.perf_counter()
    failed = 0
    for name, k, file_name in entries:
        r = subprocess.run([TOOL, "segment", os.path.join(MESHES, file_name), "--parts", str(k),
                            "--seg", os.path.join(REFERENCE, name + ".seg"), "--quiet"],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        if r.returncode != 0:
            failed += 1
            print("FAIL: partaware segment %s: exit %d\n%s" % (file_name, r.returncode, r.stdout))
        else:
            parts = [l for l in r.stdout.splitlines() if l.startswith("parts:")]
            print("%-12s k=%d -> %s" % (name, k, parts[0] if parts else "?"))
    print("%d meshes segmented by the tool in %.1f s" % (len(entries), time.perf_counter() - start))
    return 1 if failed or len(entries) != 8 else 0


if __name__ == "__main__":
    sys.exit(main())
