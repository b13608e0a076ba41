#!/usr/bin/python3
"""Benchmark of partaware.batch against a shell-style loop over the tool, on the PSB meshes with
the benchmark's k, in one run:

  serial      `partaware segment MESH --parts K --seg OUT --threads T` per mesh, one after the
              other (T = 1: the same single-threaded work as one batch task; the --all-cores
              row repeats it with T = 0, the loop a user would write);
  batch 1w    partaware.batch.segment_dataset(..., workers=1): embedded LocalCluster, 1 worker
              process, 1 thread;
  batch 2w    the same with 2 worker processes.

Prints the table: wall seconds (batch: including starting and closing the cluster), meshes/s,
mean in-task seconds per mesh, the per-mesh overhead against the serial loop, peak memory (the
serial loop: largest tool process; batch: largest worker process, VmHWM), and whether every
mesh's labels equal the serial loop's. `uptime` before and after: a loaded machine ruins the
scaling figures.

    nice -n 10 /usr/bin/python3 Testing/Benchmark/bench_batch.py --build build \\
        [--psb ../shared/psb] [--meshes N] [--all-cores] [--work DIR]
"""

import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import time


def uptime():
    return subprocess.run(["uptime"], stdout=subprocess.PIPE, text=True).stdout.strip()


def serial_loop(tool, meshes, parts, out, threads):
    """Wall seconds, per-mesh seconds, largest peak RSS (MB) of the tool processes."""
    from partaware.batch._tasks import run_tool

    os.makedirs(out, exist_ok=True)
    per_mesh, peak = [], 0.0
    start = time.perf_counter()
    for mesh in meshes:
        name = os.path.splitext(os.path.basename(mesh))[0]
        t0 = time.perf_counter()
        code, _, err, peak_mb = run_tool([tool, "segment", mesh, "--parts", str(parts[name]),
                                          "--seg", os.path.join(out, name + ".seg"),
                                          "--threads", str(threads), "--quiet"])
        if code != 0:
            sys.exit("partaware segment %s failed: %s" % (mesh, err))
        per_mesh.append(time.perf_counter() - t0)
        peak = max(peak, peak_mb)
    return time.perf_counter() - start, per_mesh, peak


def batch_run(meshes, parts_file, out, workers):
    from partaware.batch import segment_dataset

    start = time.perf_counter()
    rows = segment_dataset(meshes, out, parts_from=parts_file, workers=workers, threads=1,
                           force=True)
    wall = time.perf_counter() - start
    bad = [r for r in rows if r["status"] != "ok"]
    if bad:
        sys.exit("batch failed on %s" % bad[:3])
    by_worker = {}
    for r in rows:
        by_worker.setdefault(r["worker"], []).append(r)
    peaks = {w: max(r["peak_mb"] or 0 for r in rs) for w, rs in by_worker.items()}
    return wall, [r["seconds"] for r in rows], peaks, {w: len(rs) for w, rs in by_worker.items()}


def scheduler_overhead(tasks=2000):
    """Seconds per trivial task through the batch's pattern (client.map, as_completed, result)
    on a 2-worker LocalCluster: the scheduler's and the client's cost of one mesh."""
    import logging
    from distributed import Client, LocalCluster, as_completed

    with LocalCluster(n_workers=2, threads_per_worker=1, dashboard_address=None,
                      silence_logs=logging.ERROR) as cluster, Client(cluster) as client:
        client.gather(client.map(abs, range(20), pure=False))  # warm up
        start = time.perf_counter()
        for future in as_completed(client.map(abs, range(tasks), pure=False)):
            future.result()
            future.release()
        return (time.perf_counter() - start) / tasks


def same_labels(a, b, names):
    def read(folder, n):
        with open(os.path.join(folder, n + ".seg"), "rb") as f:
            return f.read()
    return sum(read(a, n) == read(b, n) for n in names)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--build", default=os.path.join(here, "..", "..", "build"))
    ap.add_argument("--psb", default=os.path.join(here, "..", "..", "..", "shared", "psb"))
    ap.add_argument("--meshes", type=int, default=0, help="first N meshes only (0 = all)")
    ap.add_argument("--all-cores", action="store_true",
                    help="also the serial loop with --threads 0 (all cores)")
    ap.add_argument("--work", help="keep the outputs here (default: a temporary folder)")
    args = ap.parse_args()
    build = os.path.abspath(args.build)
    tool = os.path.join(build, "bin", "partaware")
    sys.path.insert(0, os.path.join(build, "lib", "python3", "dist-packages"))
    psb = os.path.abspath(args.psb)
    if not os.path.isdir(os.path.join(psb, "off")):
        sys.exit("no PSB meshes in %s (give --psb)" % psb)
    off = os.path.join(psb, "off")
    meshes = sorted((os.path.join(off, f) for f in os.listdir(off) if f.endswith(".off")),
                    key=lambda p: int(os.path.basename(p)[:-4]))
    if args.meshes:
        meshes = meshes[:args.meshes]
    parts_file = os.path.join(psb, "nseg-by-model.txt")
    with open(parts_file) as f:
        ks = f.read().split()
    names = [os.path.basename(m)[:-4] for m in meshes]
    parts = {n: int(ks[int(n) - 1]) for n in names}
    work = args.work or tempfile.mkdtemp(prefix="bench_batch.")
    n = len(meshes)

    print("machine: %s, %d cores; %d PSB meshes, benchmark k" % (os.uname().machine,
                                                                 os.cpu_count(), n))
    print("uptime before: " + uptime())
    results = []
    wall, per, peak = serial_loop(tool, meshes, parts, os.path.join(work, "serial"), 1)
    serial_wall, serial_mean = wall, wall / n
    results.append(("serial loop, --threads 1", wall, sum(per) / n, peak, "1 process", n))
    if args.all_cores:
        wall, per, peak = serial_loop(tool, meshes, parts, os.path.join(work, "serial-all"), 0)
        same = same_labels(os.path.join(work, "serial"), os.path.join(work, "serial-all"), names)
        results.append(("serial loop, --threads 0", wall, sum(per) / n, peak, "1 process", same))
    for workers in (1, 2):
        out = os.path.join(work, "batch%d" % workers)
        wall, per, peaks, counts = batch_run(meshes, parts_file, out, workers)
        same = same_labels(os.path.join(work, "serial"), out, names)
        spread = ", ".join("%d meshes" % c for c in sorted(counts.values()))
        results.append(("batch, %d worker%s" % (workers, "s" if workers > 1 else ""), wall,
                        sum(per) / n, max(peaks.values()), spread, same))
    overhead = scheduler_overhead()
    sizes = [os.path.getsize(m) for m in meshes]
    seg_sizes = [os.path.getsize(os.path.join(work, "serial", nm + ".seg")) for nm in names]
    print("uptime after:  " + uptime())
    print()
    print("| run | wall s | meshes/s | in-task s/mesh | wall s/mesh | overhead/mesh vs serial "
          "| peak MB per process | spread | labels = serial |")
    print("|---|---:|---:|---:|---:|---:|---:|---|---:|")
    for label, wall, task, peak, spread, same in results:
        per_mesh = wall / n
        overhead = "%+.3f s (%+.1f %%)" % (per_mesh - serial_mean,
                                          100.0 * (per_mesh - serial_mean) / serial_mean)
        print("| %s | %.1f | %.3f | %.3f | %.3f | %s | %.0f | %s | %d/%d |"
              % (label, wall, n / wall, task, per_mesh, overhead, peak, spread, same, n))
    one = [r for r in results if r[0] == "batch, 1 worker"][0]
    two = [r for r in results if r[0] == "batch, 2 workers"][0]
    print()
    print("throughput 2 workers / 1 worker: %.2fx (target >= 1.8x)" % (one[1] / two[1]))
    print("batch 1 worker against the serial loop (same work, one thread): %+.1f %% per mesh "
          "(target <= 5 %%)" % (100.0 * (one[1] - serial_wall) / serial_wall))
    print("scheduler + client per trivial task (2000 tasks, 2 workers): %.2f ms"
          % (1000.0 * overhead))
    print("I/O per mesh: %.0f KB mesh read (mean; max %.0f KB), %.0f KB .seg written"
          % (sum(sizes) / n / 1024.0, max(sizes) / 1024.0, sum(seg_sizes) / n / 1024.0))
    if not args.work:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
