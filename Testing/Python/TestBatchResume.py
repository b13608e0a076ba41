"""Resume: a second run skips every mesh (outputs untouched), --force redoes them, a changed
option redoes exactly the meshes it changes, and so do a mesh newer than its output, an output
that was truncated or replaced, and a missing stamp. A run stopped by SIGTERM mid-way exits 143
and leaves only whole files (each .seg identical to `partaware segment`, a results.csv with the
finished rows, no temporary file); the next run skips those and does the rest."""

import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time

from TestBatchCommon import (batch, main_with_cluster, mesh_set, read_bytes, reference,
                             results)

FAST = {"parts": 2, "metric": "geodesic-angular"}  # no ray casting: the resume logic is the point


def statuses(rows):
    return {r["name"]: r["status"] for r in rows}


def api_checks(c, tmp, client):
    from partaware.batch import segment_dataset

    source = dict((n, p) for n, p, _ in mesh_set())
    a, b = os.path.join(tmp, "a.off"), os.path.join(tmp, "b.off")
    shutil.copy(source["t_shape"], a)
    shutil.copy(source["snake"], b)
    out = os.path.join(tmp, "out")

    def run(**kw):
        options = dict(FAST, client=client)
        options.update(kw)
        return statuses(segment_dataset([a, b], out, **options))

    c.check(run() == {"a": "ok", "b": "ok"}, "first run: both ok")
    seg_a, seg_b = os.path.join(out, "a.seg"), os.path.join(out, "b.seg")
    before = (os.stat(seg_a).st_mtime_ns, os.stat(seg_b).st_mtime_ns)
    labels_a = read_bytes(seg_a)
    time.sleep(0.02)
    c.check(run() == {"a": "skipped", "b": "skipped"}, "second run: both skipped")
    c.check((os.stat(seg_a).st_mtime_ns, os.stat(seg_b).st_mtime_ns) == before,
            "skipped outputs are not rewritten")
    rows = {r["name"]: r for r in results(out)}
    c.check(rows["a"]["status"] == "skipped" and rows["a"]["faces"] == str(labels_a.count(b"\n"))
            and rows["a"]["parts"] == "2", "a skipped row keeps faces and parts (%s)" % rows["a"])

    r = batch("segment", out, a, b, "--parts", "2", "--metric", "geodesic-angular", "--force",
              "--workers", "1")
    c.check(r.returncode == 0 and "2 ok, 0 skipped" in r.stdout, "--force redoes both (%s)"
            % (r.stdout + r.stderr).strip())
    c.check(read_bytes(seg_a) == labels_a, "the forced run gives the same labels")

    c.check(run(parts={"a": 3, "b": 2}) == {"a": "ok", "b": "skipped"},
            "a changed k redoes only that mesh")
    c.check(len(set(read_bytes(seg_a).split())) == 3, "a now has 3 parts")
    c.check(run(parts={"a": 3, "b": 2}, method="fuzzy") == {"a": "ok", "b": "ok"},
            "a changed method redoes both")
    c.check(run(parts={"a": 3, "b": 2}, method="fuzzy", metric="geodesic") ==
            {"a": "ok", "b": "ok"}, "a changed metric redoes both")
    same = dict(parts={"a": 3, "b": 2}, method="fuzzy", metric="geodesic")
    c.check(run(**same) == {"a": "skipped", "b": "skipped"}, "unchanged again: skipped")
    time.sleep(0.01)
    os.utime(b)  # now: newer than its output
    c.check(run(**same) == {"a": "skipped", "b": "ok"}, "a mesh newer than its output is redone")
    with open(seg_a, "r+") as f:
        f.truncate(10)
    c.check(run(**same) == {"a": "ok", "b": "skipped"}, "a truncated output is redone")
    os.remove(os.path.join(out, ".partaware-batch", "b.segment.json"))
    c.check(run(**same) == {"a": "skipped", "b": "ok"}, "a missing stamp redoes the mesh")
    c.check(run(**same, force=True) == {"a": "ok", "b": "ok"}, "force=True redoes both")
    c.check(run(weights=(0.2, 0.8, 0, 0), parts={"a": 3, "b": 2}, method="fuzzy") ==
            {"a": "ok", "b": "ok"}, "explicit weights are another option")


def interrupted_run(c, tmp):
    # The Data/ shapes (quick), each under four names, so that plenty of meshes are still to do
    # when the SIGTERM arrives after the first result, however fast a mesh is.
    quick = [m for m in mesh_set() if not m[0].isdigit()][:4]
    copies = os.path.join(tmp, "copies")
    os.mkdir(copies)
    meshes, original = [], {}
    for copy in range(4):
        for n, path, k in quick:
            name = "%s_%d" % (n, copy)
            target = os.path.join(copies, name + os.path.splitext(path)[1])
            shutil.copy(path, target)
            meshes.append((name, target, k))
            original[name] = n
    names = [n for n, _, _ in meshes]
    parts = os.path.join(tmp, "parts.txt")
    with open(parts, "w") as f:
        f.write("".join("%s %d\n" % (n, k) for n, _, k in meshes))
    out = os.path.join(tmp, "stopped")
    command = [sys.executable, "-m", "partaware.batch", "segment", out] + \
        [p for _, p, _ in meshes] + ["--parts-from", parts, "--workers", "2"]
    p = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        deadline = time.monotonic() + 300
        while time.monotonic() < deadline and p.poll() is None:
            done = [n for n in names if os.path.exists(os.path.join(out, n + ".seg"))]
            if done:
                break
            time.sleep(0.05)
        p.send_signal(signal.SIGTERM)
        stdout, stderr = p.communicate(timeout=60)
    finally:
        if p.poll() is None:
            p.kill()
            p.wait()
    print(stdout + stderr)
    c.check(p.returncode == 143, "SIGTERM: exit status 143 (got %s)" % p.returncode)
    written = [n for n in names if os.path.exists(os.path.join(out, n + ".seg"))]
    c.check(0 < len(written) < len(names), "stopped mid-way (%d of %d written)"
            % (len(written), len(names)))
    for n in written:
        c.check(read_bytes(os.path.join(out, n + ".seg")) == reference(original[n]),
                "%s.seg is whole and right after the stop" % n)
    rows = {r["name"]: r for r in results(out)}
    c.check(set(rows) <= set(names) and all(r["status"] == "ok" for r in rows.values()),
            "results.csv holds finished rows only (%s)" % statuses(rows.values()))
    leftovers = [f for f in os.listdir(out) if "partaware-tmp" in f]
    c.check(not leftovers, "no temporary file after the stop (%s)" % leftovers)

    # a mesh a worker finished while the batch was stopping has its output and stamp but no row
    finished = {n for n in names
                if os.path.exists(os.path.join(out, ".partaware-batch", n + ".segment.json"))}
    c.check(set(rows) <= finished, "every recorded row has its stamp")
    r = batch(*command[3:])
    c.check(r.returncode == 0, "the resumed run exits 0 (%s)" % r.stderr.strip()[-300:])
    rows = {r["name"]: r for r in results(out)}
    for n in names:
        want = "skipped" if n in finished else "ok"
        c.check(rows.get(n, {}).get("status") == want, "resumed: %s %s (%s)"
                % (n, want, rows.get(n, {}).get("status")))
        c.check(read_bytes(os.path.join(out, n + ".seg")) == reference(original[n]),
                "resumed: %s.seg identical to `partaware segment`" % n)


def checks(c, client):
    with tempfile.TemporaryDirectory() as tmp:
        api_checks(c, tmp, client)
        interrupted_run(c, tmp)


if __name__ == "__main__":
    sys.exit(main_with_cluster(checks))
