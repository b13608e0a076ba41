"""pvpython: PartAware Distance from a chosen source face in paraview.simple equals the C++
filter's field on the same parameters: the command-line tool's `partaware distance --source F`
.vtp, read back with ParaView's own XML reader, to float tolerance. With two source faces the
field is the smaller of the two single-source fields (the repeatable SourceFaces property).
Usage: pvpython TestPVDistance.py"""
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pvtest  # noqa: E402

from paraview.simple import GetDisplayProperties, OpenDataFile, Show  # noqa: E402

FACE, OTHER = 48, 3000  # low on the T's post (as in the README) and on its bar
mesh = os.path.join(pvtest.DATA, "t_shape.off")
checks = pvtest.Checks()
pvtest.load_plugin(globals())
reader, refs, vsi = pvtest.part_aware_pipeline(mesh, globals())
distance = PartAwareDistance(Input=vsi)  # noqa: F821 (from the plugin)
distance.SourceFaces = [FACE]
_, field = pvtest.fetch_cell_array(distance, "PartAwareDistance")


with tempfile.TemporaryDirectory() as tmp:
    vtp = os.path.join(tmp, "cli.vtp")
    pvtest.run_tool("distance", mesh, "--source", FACE, "--out", vtp, "--quiet")
    cli_reader = OpenDataFile(vtp)
    checks.check(cli_reader.GetXMLName() == "XMLPolyDataReader",
                 "ParaView opens the tool's .vtp with %s" % cli_reader.GetXMLName())
    _, cli = pvtest.fetch_cell_array(cli_reader, "PartAwareDistance")
checks.check(field is not None and cli is not None and len(field) == len(cli) == 4400,
             "a distance per face from both (%s, %s)"
             % (field and len(field), cli and len(cli)))
if field and cli:
    worst = max(abs(a - b) for a, b in zip(field, cli))
    checks.check(all(pvtest.close(a, b) for a, b in zip(field, cli)),
                 "the plugin's distances equal the C++ filter's (max difference %g)" % worst)
    checks.check(field[FACE] == 0.0 and max(field) > 0, "zero at the source, positive elsewhere")

distance.SourceFaces = [OTHER]
_, other = pvtest.fetch_cell_array(distance, "PartAwareDistance")
distance.SourceFaces = [FACE, OTHER]
_, both = pvtest.fetch_cell_array(distance, "PartAwareDistance")
checks.check(both is not None and other is not None and field is not None and
             all(pvtest.close(b, min(f, o)) for b, f, o in zip(both, field, other)),
             "two sources give the smaller of the two single-source distances")

Show(distance)
color = GetDisplayProperties(distance).ColorArrayName
checks.check(color[1] == "PartAwareDistance",
             "Show colours by PartAwareDistance (got %s)" % list(color))
checks.finish()
