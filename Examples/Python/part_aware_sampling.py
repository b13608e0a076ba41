"""Part-aware max-min sampling (paper §5.3), ParaView-style: reader -> filters -> writers.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Examples/Python/part_aware_sampling.py \
        [MESH.off] [OUT.vtp] [RATE] [SAMPLES.vtp] [TESSELLATION.vtp]

Writes the mesh with the cell arrays PartAwareSample, PartAwareSampleRegion and
PartAwareSampleDistance, the samples as points, and the triangle mesh over the samples.
"""
import sys

from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

from partaware import (vtkPartAwareOFFReader, vtkPartAwareReferencePoints,
                       vtkPartAwareSampleTessellation, vtkPartAwareSampling,
                       vtkPartAwareVolumetricShapeImage)

mesh = sys.argv[1] if len(sys.argv) > 1 else "Data/t_shape.off"
out = sys.argv[2] if len(sys.argv) > 2 else "out/part_aware_sampling.vtp"
rate = float(sys.argv[3]) if len(sys.argv) > 3 else 0.1
samples_out = sys.argv[4] if len(sys.argv) > 4 else out.replace(".vtp", "_samples.vtp")
tess_out = sys.argv[5] if len(sys.argv) > 5 else out.replace(".vtp", "_tessellation.vtp")

reader = vtkPartAwareOFFReader()
reader.SetFileName(mesh)

refs = vtkPartAwareReferencePoints()          # §4.2: shape diameter and reference points
refs.SetInputConnection(reader.GetOutputPort())

vsi = vtkPartAwareVolumetricShapeImage()      # §4.3: 100 rays from each reference point
vsi.SetInputConnection(refs.GetOutputPort(0))

sampling = vtkPartAwareSampling()             # §5.3: max-min sampling under the metric
sampling.SetInputConnection(vsi.GetOutputPort(0))
sampling.SetMetricToSampling()                # weights (0.01, 0, 0.99, 0), the default
sampling.SetSamplingRate(rate)                # 10 % of the faces, as in the paper
sampling.SetNumberOfSamples(0)                # 0: use the rate

tessellation = vtkPartAwareSampleTessellation()   # dual of the samples' metric Voronoi regions
tessellation.SetInputConnection(sampling.GetOutputPort(0))

for port, path in ((sampling.GetOutputPort(0), out), (sampling.GetOutputPort(1), samples_out),
                   (tessellation.GetOutputPort(), tess_out)):
    writer = vtkXMLPolyDataWriter()
    writer.SetInputConnection(port)
    writer.SetFileName(path)
    writer.SetDataModeToBinary()  # inline binary: ParaView 5.11 cannot read appended .vtp files on an up-to-date Debian 12
    if writer.Write() != 1:
        sys.exit("could not write " + path)

print("faces:", sampling.GetOutput(0).GetNumberOfCells(),
      "samples:", sampling.GetNumberOfSamplesTaken(),
      "tessellation triangles:", tessellation.GetOutput().GetNumberOfCells(),
      "wrote:", out, samples_out, tess_out)
