"""pvpython: PartAware Registration, the filter with two inputs (Source and Target), in
paraview.simple gives the C++ filter's correspondence: registering the T onto itself (a second reader of the
same file) yields the same CorrespondingVertex
on every source vertex as `partaware register T T --out`, read back with ParaView's XML reader;
the three outputs are the source mesh, the source embedding and the target embedding, and a shown
registration is coloured by CorrespondingVertex.
Usage: pvpython TestPVRegistration.py"""
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pvtest  # noqa: E402

from paraview import servermanager  # noqa: E402
from paraview.simple import GetDisplayProperties, OpenDataFile, Show  # noqa: E402

checks, mesh, _, _, source = pvtest.start(globals())
_, _, target = pvtest.part_aware_pipeline(mesh, globals())
registration = PartAwareRegistration(Source=source, Target=target)  # noqa: F821


out = servermanager.Fetch(registration)
ours = pvtest.point_array(out, "CorrespondingVertex")
with tempfile.TemporaryDirectory() as tmp:
    vtp = os.path.join(tmp, "register.vtp")
    pvtest.run_tool("register", mesh, mesh, "--out", vtp, "--quiet")
    theirs = pvtest.point_array(servermanager.Fetch(OpenDataFile(vtp)), "CorrespondingVertex")
n = out.GetNumberOfPoints()
checks.check(ours is not None and len(ours) == n > 0, "CorrespondingVertex on every vertex")
checks.check(ours == theirs, "the correspondence equals the CLI's (%d of %d vertices differ)"
             % (sum(a != b for a, b in zip(ours or [], theirs or [])), n))
for port, what in ((1, "source embedding"), (2, "target embedding")):
    embedding = servermanager.Fetch(registration, idx=port)
    checks.check(embedding.GetNumberOfPoints() == n and
                 embedding.GetPointData().GetArray("Embedding") is not None,
                 "output %d is the %s (%d points)" % (port, what, embedding.GetNumberOfPoints()))
Show(registration)
color = GetDisplayProperties(registration).ColorArrayName
checks.check(list(color) == ["POINTS", "CorrespondingVertex"],
             "Show colours by CorrespondingVertex (got %s)" % list(color))
checks.finish()
