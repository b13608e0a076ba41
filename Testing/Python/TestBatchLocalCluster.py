"""`python3 -m partaware.batch segment` on the embedded LocalCluster with 2 workers over the 8
meshes of the fixture (the Data/ shapes in six formats; PSB meshes when present), with the k of
each from a --parts-from file: every row ok with the mesh's face count and the parts found,
every OUTDIR/NAME.seg byte-identical to `partaware segment` on the same mesh, the progress line,
both worker processes used, nothing left of the temporary files."""

import os
import sys
import tempfile

from TestBatchCommon import (Checks, batch, mesh_set, read_bytes, reference, require_fixture,
                             results, MANIFEST)


def main():
    require_fixture()
    c = Checks()
    meshes = mesh_set()
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "out")
        parts = os.path.join(tmp, "parts.txt")
        with open(MANIFEST) as f, open(parts, "w") as g:
            g.write("# NAME K\n" + "".join(" ".join(l.split()[:2]) + "\n" for l in f))
        r = batch("segment", out, *[p for _, p, _ in meshes], "--parts-from", parts,
                  "--workers", "2")
        print(r.stdout + r.stderr)
        c.check(r.returncode == 0, "exit status 0 (got %d)" % r.returncode)
        c.check("8/8 done" in r.stderr, "the progress line reaches 8/8")
        c.check("meshes/s" in r.stderr, "the progress line gives meshes per second")
        rows = {row["name"]: row for row in results(out)}
        c.check(len(rows) == 8, "8 rows in results.csv (got %d)" % len(rows))
        for name, path, k in meshes:
            row = rows.get(name, {})
            c.check(row.get("status") == "ok", "%s: status ok (%s)" % (name, row))
            c.check(row.get("command") == "segment", "%s: command column" % name)
            c.check(row.get("mesh") == path, "%s: mesh column is the path" % name)
            seg = os.path.join(out, name + ".seg")
            if not c.check(os.path.isfile(seg), "%s: %s written" % (name, seg)):
                continue
            labels = read_bytes(seg)
            c.check(labels == reference(name),
                    "%s: labels identical to `partaware segment`" % name)
            faces = labels.count(b"\n")
            c.check(row.get("faces") == str(faces), "%s: faces %s = %d lines"
                    % (name, row.get("faces"), faces))
            found = len(set(labels.split()))
            c.check(row.get("parts") == str(found), "%s: parts %s = %d distinct labels"
                    % (name, row.get("parts"), found))
            if k:
                c.check(found == k, "%s: %d parts as asked" % (name, k))
            c.check(float(row.get("seconds") or -1) > 0, "%s: seconds recorded" % name)
            c.check(float(row.get("peak_mb") or -1) > 10, "%s: peak memory recorded" % name)
        workers = {row.get("worker") for row in rows.values()}
        c.check(len(workers) == 2, "both worker processes ran meshes (%s)" % sorted(workers))
        leftovers = [f for f in os.listdir(out) if "partaware-tmp" in f]
        c.check(not leftovers, "no temporary files left (%s)" % leftovers)
    return c.done()


if __name__ == "__main__":
    sys.exit(main())
