"""pvpython: PartAware Sampling and PartAware Sample Tessellation in paraview.simple give the C++
filters' results on the T: `partaware sample --count N` with --out, --points and --tessellation,
read back with ParaView's XML reader -- the same regions (PartAwareSampleRegion on every face),
the same samples in the same order (FaceId of output 1), and the same tessellation (points,
triangles, FaceId). Also: the samples' port is the filter's second output, and a shown sampling
is coloured by its regions.
Usage: pvpython TestPVSampling.py"""
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pvtest  # noqa: E402

from paraview import servermanager  # noqa: E402
from paraview.simple import GetDisplayProperties, OpenDataFile, Show  # noqa: E402

COUNT = 60
checks, mesh, reader, refs, vsi = pvtest.start(globals())
sampling = PartAwareSampling(Input=vsi, NumberOfSamples=COUNT)  # noqa: F821
tessellation = PartAwareSampleTessellation(Input=sampling)  # noqa: F821


def triangles(data):
    polys = data.GetPolys()
    ids = polys.GetConnectivityArray()
    return [ids.GetValue(i) for i in range(ids.GetNumberOfTuples())], polys.GetNumberOfCells()


_, regions = pvtest.fetch_cell_array(sampling, "PartAwareSampleRegion")
samples = servermanager.Fetch(sampling, idx=1)
mesh_out = servermanager.Fetch(tessellation)

with tempfile.TemporaryDirectory() as tmp:
    out, points, tess = (os.path.join(tmp, n) for n in ("out.vtp", "points.vtp", "tess.vtp"))
    pvtest.run_tool("sample", mesh, "--count", COUNT, "--out", out, "--points", points,
                    "--tessellation", tess, "--quiet")
    _, cli_regions = pvtest.fetch_cell_array(OpenDataFile(out), "PartAwareSampleRegion")
    cli_samples = servermanager.Fetch(OpenDataFile(points))
    cli_mesh = servermanager.Fetch(OpenDataFile(tess))

checks.check(regions is not None and len(regions) == 4400 and regions == cli_regions,
             "PartAwareSampleRegion equals the CLI's on every face")
faces, cli_faces = pvtest.point_array(samples, "FaceId"), pvtest.point_array(cli_samples, "FaceId")
checks.check(faces is not None and len(faces) == COUNT and faces == cli_faces,
             "the %d samples, in order, are the CLI's (%s vs %s)"
             % (COUNT, faces and faces[:5], cli_faces and cli_faces[:5]))
checks.check(samples.GetNumberOfVerts() == COUNT, "output 1 holds one vertex cell per sample")
checks.check(mesh_out.GetNumberOfPoints() == COUNT and
             pvtest.point_array(mesh_out, "FaceId") == pvtest.point_array(cli_mesh, "FaceId"),
             "the tessellation's points are the samples, with the CLI's FaceId")
ours, theirs = triangles(mesh_out), triangles(cli_mesh)
checks.check(ours[1] > COUNT and ours == theirs,
             "the tessellation's %d triangles are the CLI's (%d)" % (ours[1], theirs[1]))

Show(sampling)
color = GetDisplayProperties(sampling).ColorArrayName
checks.check(list(color) == ["CELLS", "PartAwareSampleRegion"],
             "Show colours by PartAwareSampleRegion (got %s)" % list(color))
checks.finish()
