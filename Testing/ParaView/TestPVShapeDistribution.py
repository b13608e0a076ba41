"""pvpython: PartAware Shape Distribution in paraview.simple outputs a vtkTable (BinCenter,
Frequency; one row per bin, frequencies summing to 1) equal to the wrapped C++ filter's
(vtkPartAwareShapeDistribution from the `partaware` package, run in the same process on the same
VSI mesh with the same parameters), for the default part-aware metric and for Euclidean D2; a
different Seed gives a different histogram.
Usage: pvpython TestPVShapeDistribution.py"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pvtest  # noqa: E402

import partaware  # noqa: E402
from paraview import servermanager  # noqa: E402

BINS, SAMPLES = 24, 120
checks, mesh, reader, refs, vsi = pvtest.start(globals())
vsi_mesh = servermanager.Fetch(vsi)


def column(table, name):
    array = table.GetColumnByName(name) if table is not None else None
    return [array.GetValue(i) for i in range(array.GetNumberOfTuples())] if array else None


def cpp_histogram(descriptor, seed):
    sd = partaware.vtkPartAwareShapeDistribution()
    sd.SetInputData(vsi_mesh)
    sd.SetNumberOfBins(BINS)
    sd.SetNumberOfSamples(SAMPLES)
    sd.SetSeed(seed)
    getattr(sd, "SetDescriptorTo" + descriptor)()
    sd.Update()
    return column(sd.GetOutputDataObject(0), "Frequency")


for descriptor, label in (("Metric", "Metric"), ("EuclideanD2", "Euclidean D2")):
    sd = PartAwareShapeDistribution(Input=vsi, NumberOfBins=BINS,  # noqa: F821
                                    NumberOfSamples=SAMPLES, Descriptor=label)
    table = servermanager.Fetch(sd)
    checks.check(table is not None and table.IsA("vtkTable"),
                 "%s: the output is a vtkTable (%s)" % (label, table and table.GetClassName()))
    frequency = column(table, "Frequency")
    centers = column(table, "BinCenter")
    checks.check(frequency is not None and centers is not None and len(frequency) == BINS,
                 "%s: %d rows with BinCenter and Frequency" % (label, BINS))
    if frequency:
        checks.check(abs(sum(frequency) - 1) < 1e-9, "%s: frequencies sum to 1" % label)
        checks.check(frequency == cpp_histogram(descriptor, 1),
                     "%s: the histogram equals the C++ filter's" % label)
    if descriptor == "Metric":
        sd.Seed = 7
        checks.check(column(servermanager.Fetch(sd), "Frequency") == cpp_histogram("Metric", 7) !=
                     frequency, "another Seed: another histogram, again the C++ filter's")
checks.finish()
