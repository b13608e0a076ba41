"""`partaware.batch descriptors` writes the cache entries `partaware retrieve --database` reads:
for the part-aware descriptor the entries are byte-identical to those the tool writes for the
same files (a copy of the folder with the same names, sizes and modification times), and
`partaware retrieve` on the batch's folder reports every mesh "from cache" with the same ranking
as on the tool's; the same for d2 with other --samples. A second run skips; a touched mesh
(new modification time, so a new key) is recomputed."""

import os
import re
import shutil
import subprocess
import sys
import tempfile

from TestBatchCommon import TOOL, batch, main_with_cluster, mesh_set, results


def retrieve(query, database, *options):
    r = subprocess.run([TOOL, "retrieve", query, "--database", database, "--top", "0",
                        "--quiet"] + list(options),
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    ranking = re.findall(r"^\s+\d+\s+(\S+)\s+(\S+)$", r.stdout, re.M)
    cached = re.search(r"^from cache: (\d+)$", r.stdout, re.M)
    return r, ranking, int(cached.group(1)) if cached else -1


def entries(database):
    folder = os.path.join(database, ".partaware-cache")
    if not os.path.isdir(folder):
        return {}
    return {f: open(os.path.join(folder, f), "rb").read() for f in sorted(os.listdir(folder))}


def checks(c, client):
    from partaware.batch import descriptors_dataset

    meshes = dict((n, p) for n, p, _ in mesh_set())
    with tempfile.TemporaryDirectory() as tmp:
        db, db_tool = os.path.join(tmp, "db"), os.path.join(tmp, "db-tool")
        os.makedirs(db)
        os.makedirs(db_tool)
        for name in ("t_shape", "snake", "snake_stl"):
            shutil.copy2(meshes[name], db)
        for f in os.listdir(db):
            shutil.copy2(os.path.join(db, f), db_tool)  # same names, sizes, mtimes: same keys
        query = meshes["t_shape_ply"]
        out = os.path.join(tmp, "out")

        r = batch("descriptors", out, db, "--workers", "2")
        print(r.stdout + r.stderr)
        c.check(r.returncode == 0, "part-aware: exit status 0")
        rows = results(out)
        c.check(len(rows) == 3 and all(row["status"] == "ok" for row in rows),
                "3 ok rows (%s)" % [(row["name"], row["status"], row["message"]) for row in rows])
        tool_run, tool_ranking, tool_cached = retrieve(query, db_tool)
        c.check(tool_run.returncode == 0 and tool_cached == 0, "the tool fills its own cache")
        ours, theirs = entries(db), entries(db_tool)
        c.check(len(ours) == 3 and sorted(ours) == sorted(theirs),
                "the same entry names as the tool's (%s vs %s)" % (sorted(ours), sorted(theirs)))
        for f in ours:
            c.check(ours[f] == theirs.get(f), "%s: byte-identical to the tool's entry" % f)
        run, ranking, cached = retrieve(query, db)
        c.check(run.returncode == 0 and cached == 3, "partaware retrieve: from cache: 3 (got %d)"
                % cached)
        c.check("corrupt" not in run.stderr, "no cache entry is rejected (%s)" % run.stderr.strip())
        c.check(ranking == tool_ranking and len(ranking) == 3,
                "the same ranking as from the tool's cache (%s vs %s)" % (ranking, tool_ranking))

        rows = descriptors_dataset([db], out, descriptor="d2", samples=300, client=client)
        c.check([r["status"] for r in rows] == ["ok"] * 3, "d2: 3 ok rows")
        run, ranking, cached = retrieve(query, db, "--metric", "d2", "--samples", "300")
        c.check(cached == 3, "d2, 300 samples: from cache: 3 (got %d)" % cached)
        _, fresh, _ = retrieve(query, db, "--metric", "d2", "--samples", "300", "--no-cache")
        c.check(ranking == fresh, "d2: the cached ranking equals a fresh one (%s vs %s)"
                % (ranking, fresh))

        r = batch("descriptors", out, db)
        c.check(r.returncode == 0 and "0 ok, 3 skipped" in r.stdout,
                "second run: every entry is valid, all skipped (%s)" % r.stdout.strip())
        touched = os.path.join(db, "snake.off")
        st = os.stat(touched)
        os.utime(touched, ns=(st.st_atime_ns, st.st_mtime_ns + 10**9))
        rows = descriptors_dataset([db], out, client=client)
        c.check(sorted(r["status"] for r in rows) == ["ok", "skipped", "skipped"] and
                [r["name"] for r in rows if r["status"] == "ok"] == ["snake.off"],
                "a touched mesh is recomputed (%s)" % [(r["name"], r["status"]) for r in rows])
        _, _, cached = retrieve(query, db)
        c.check(cached == 3, "after the touch: from cache: 3 (got %d)" % cached)


if __name__ == "__main__":
    sys.exit(main_with_cluster(checks))
