"""pvpython: the metric properties of the plugin (Metric by name, Custom Weights, VsiWeighting)
give the C++ filter's fields: PartAware Distance made in one call with a preset (every property
then reaches the filter together, in ParaView's order), with Custom and explicit Weights, and
with the Median VSI weighting, each equal, to float tolerance, to `partaware distance` with the
matching --metric / --weights / --vsi-weighting. Weights that do not sum to 1 give an error and
an empty output.
Usage: pvpython TestPVMetric.py"""
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pvtest  # noqa: E402

from paraview.simple import OpenDataFile  # noqa: E402

FACE = 48
checks, mesh, reader, refs, vsi = pvtest.start(globals())


def cli_field(tmp, *flags):
    vtp = os.path.join(tmp, "cli%d.vtp" % len(os.listdir(tmp)))
    pvtest.run_tool("distance", mesh, "--source", FACE, "--out", vtp, "--quiet", *flags)
    return pvtest.fetch_cell_array(OpenDataFile(vtp), "PartAwareDistance")[1]


def same(what, field, cli):
    ok = field is not None and cli is not None and len(field) == len(cli) > 0
    worst = max((abs(a - b) for a, b in zip(field, cli)), default=0) if ok else None
    checks.check(ok and all(pvtest.close(a, b) for a, b in zip(field, cli)),
                 "%s: the plugin's distances equal the CLI's (max difference %s)" % (what, worst))


with tempfile.TemporaryDirectory() as tmp:
    preset = PartAwareDistance(Input=vsi, SourceFaces=[FACE], Metric="Geodesic Angular")  # noqa: F821
    geodesic_angular = pvtest.fetch_cell_array(preset, "PartAwareDistance")[1]
    same("Metric Geodesic Angular", geodesic_angular,
         cli_field(tmp, "--metric", "geodesic-angular"))
    default = PartAwareDistance(Input=vsi, SourceFaces=[FACE])  # noqa: F821
    same("the default metric", pvtest.fetch_cell_array(default, "PartAwareDistance")[1],
         cli_field(tmp, "--metric", "segmentation"))

    custom = PartAwareDistance(Input=vsi, SourceFaces=[FACE], Metric="Custom",  # noqa: F821
                               Weights=[0.2, 0.8, 0, 0])
    same("Custom (0.2, 0.8, 0, 0) = Geodesic Angular",
         pvtest.fetch_cell_array(custom, "PartAwareDistance")[1], geodesic_angular)
    custom.Weights = [0.5, 0, 0.5, 0]
    same("Custom (0.5, 0, 0.5, 0)", pvtest.fetch_cell_array(custom, "PartAwareDistance")[1],
         cli_field(tmp, "--weights", "0.5,0,0.5,0"))
    custom.Metric = "Geodesic"
    same("back to a preset (Geodesic)", pvtest.fetch_cell_array(custom, "PartAwareDistance")[1],
         cli_field(tmp, "--metric", "geodesic"))

    median = PartAwareDistance(Input=vsi, SourceFaces=[FACE], VsiWeighting="Median")  # noqa: F821
    same("VsiWeighting Median", pvtest.fetch_cell_array(median, "PartAwareDistance")[1],
         cli_field(tmp, "--vsi-weighting", "median"))

bad = PartAwareDistance(Input=vsi, SourceFaces=[FACE], Metric="Custom",  # noqa: F821
                        Weights=[0.5, 0.6, 0, 0])
data, field = pvtest.fetch_cell_array(bad, "PartAwareDistance")
checks.check(field is None and data.GetNumberOfCells() == 0,
             "weights summing to 1.1 give no output (%d cells)" % data.GetNumberOfCells())
checks.finish()
