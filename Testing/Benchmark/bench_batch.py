#!/usr/bin/python3
"""Benchmark of partaware.batch against a shell-style loop over the tool, on the PSB meshes with
the benchmark's k, in one run:

  serial loop  `partaware segment MESH --parts K --seg OUT --threads 1` per mesh, one after the
               other (one thread: the same work as one batch task). Interleaved with it, mesh
               by mesh and in alternating order, the same mesh's batch task run in this process
               without Dask ("in-process"): a paired comparison of a tool process per mesh
               against the filters in a long-lived process, which load on the machine affects
               alike;
  batch 1w     partaware.batch.segment_dataset(..., workers=1): embedded LocalCluster, 1 worker
               process, 1 thread;
  batch 2w     the same with 2 worker processes;
  --all-cores  adds the serial loop with --threads 0, the loop a user would write.

Table: wall seconds (batch: including starting and closing the cluster), meshes/s, mean seconds
per mesh of the work itself (a tool run; a task's time in the worker), wall per mesh and its
difference from the serial loop, the busy share of the worker slots (sum of task seconds /
(wall x workers)), peak memory per process (tool: ru_maxrss; batch: the worker's VmHWM per task,
its maximum per worker), and whether every mesh's labels equal the serial loop's. Then the
same-run ratios, which hold under load, the scheduler's cost per task (2000 trivial tasks) and
the I/O per mesh. `uptime` before and after: a loaded machine ruins the wall-clock scaling.

    nice -n 10 /usr/bin/python3 Testing/Benchmark/bench_batch.py --build build \\
        [--psb ../shared/psb] [--meshes N] [--all-cores] [--work DIR]
"""

import argparse
import logging
import os
import shutil
import subprocess
import sys
import tempfile
import time


def uptime():
    return subprocess.run(["uptime"], stdout=subprocess.PIPE, text=True).stdout.strip()


def tool_run(tool, mesh, k, seg, threads):
    """(seconds, peak MB) of one `partaware segment`."""
    from partaware.batch._tasks import run_tool

    t0 = time.perf_counter()
    code, _, err, peak_mb = run_tool([tool, "segment", mesh, "--parts", str(k), "--seg", seg,
                                      "--threads", str(threads), "--quiet"])
    if code != 0:
        sys.exit("partaware segment %s failed: %s" % (mesh, err))
    return time.perf_counter() - t0, peak_mb


def in_process_run(mesh, k, outdir):
    """Seconds of the batch's task for `mesh`, run in this process (no Dask)."""
    from partaware.batch import _store, _tasks

    name = os.path.splitext(os.path.basename(mesh))[0]
    job = {"command": "segment", "name": name, "mesh": mesh,
           "seg": os.path.join(outdir, name + ".seg"),
           "stamp": _store.stamp_path(outdir, "segment", name),
           "options": {"method": "spectral", "parts": k, "max_parts": 10,
                       "metric": "part-aware"}, "threads": 1}
    t0 = time.perf_counter()
    row = _tasks.run(job)
    if row["status"] != "ok":
        sys.exit("in-process task %s failed: %s" % (mesh, row["message"]))
    return time.perf_counter() - t0


def serial_pass(tool, meshes, parts, work, threads, paired):
    """The serial loop (and, when paired, the interleaved in-process runs)."""
    out, inproc = os.path.join(work, "serial-t%d" % threads), os.path.join(work, "in-process")
    os.makedirs(out, exist_ok=True)
    os.makedirs(inproc, exist_ok=True)
    tool_s, tool_peak, inproc_s = [], 0.0, []
    for i, mesh in enumerate(meshes):
        name = os.path.splitext(os.path.basename(mesh))[0]
        order = (0, 1) if i % 2 == 0 else (1, 0)
        for which in order if paired else (0,):
            if which == 0:
                s, peak = tool_run(tool, mesh, parts[name], os.path.join(out, name + ".seg"),
                                   threads)
                tool_s.append(s)
                tool_peak = max(tool_peak, peak)
            else:
                inproc_s.append(in_process_run(mesh, parts[name], inproc))
    return out, tool_s, tool_peak, inproc_s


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
    peaks = [max(r["peak_mb"] or 0 for r in rs) for rs in by_worker.values()]
    return wall, [r["seconds"] for r in rows], peaks, sorted(len(rs) for rs in by_worker.values())


def scheduler_overhead(tasks=2000):
    """Seconds per trivial task through the batch's pattern (client.map, as_completed, result)
    on a 2-worker LocalCluster: the scheduler's and the client's cost of one mesh."""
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
    rows = []  # (label, wall, work s per mesh, workers, busy, peak, spread, same labels)
    serial, tool_s, peak, inproc_s = serial_pass(tool, meshes, parts, work, 1, True)
    serial_wall = sum(tool_s)
    rows.append(("serial loop, --threads 1", serial_wall, serial_wall / n, 1, None, peak,
                 "1 process per mesh", n))
    same = same_labels(serial, os.path.join(work, "in-process"), names)
    rows.append(("in-process, interleaved", sum(inproc_s), sum(inproc_s) / n, 1, None, None,
                 "this process", same))
    if args.all_cores:
        out, all_s, peak, _ = serial_pass(tool, meshes, parts, work, 0, False)
        rows.append(("serial loop, --threads 0", sum(all_s), sum(all_s) / n, 1, None, peak,
                     "1 process per mesh", same_labels(serial, out, names)))
    batch = {}
    for workers in (1, 2):
        out = os.path.join(work, "batch%d" % workers)
        wall, task_s, peaks, counts = batch_run(meshes, parts_file, out, workers)
        batch[workers] = (wall, sum(task_s))
        rows.append(("batch, %d worker%s" % (workers, "s" if workers > 1 else ""), wall,
                     sum(task_s) / n, workers, sum(task_s) / (wall * workers), max(peaks),
                     " + ".join("%d meshes" % c for c in counts),
                     same_labels(serial, out, names)))
    overhead = scheduler_overhead()
    sizes = [os.path.getsize(m) for m in meshes]
    seg_sizes = [os.path.getsize(os.path.join(serial, nm + ".seg")) for nm in names]
    print("uptime after:  " + uptime())
    print()
    print("| run | wall s | meshes/s | work s/mesh | wall s/mesh | vs serial loop | workers busy "
          "| peak MB per process | spread | labels = serial |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---|---:|")
    serial_mean = serial_wall / n
    for label, wall, work_s, workers, busy, peak, spread, same in rows:
        per_mesh = wall / n
        print("| %s | %.1f | %.3f | %.3f | %.3f | %+.1f %% | %s | %s | %s | %d/%d |"
              % (label, wall, n / wall, work_s, per_mesh,
                 100.0 * (per_mesh - serial_mean) / serial_mean,
                 "-" if busy is None else "%.0f %%" % (100.0 * busy),
                 "-" if peak is None else "%.0f" % peak, spread, same, n))
    (wall1, task1), (wall2, _) = batch[1], batch[2]
    print()
    print("throughput 2 workers / 1 worker: %.2fx (target >= 1.8x)" % (wall1 / wall2))
    print("batch 1 worker / serial loop, wall per mesh: %+.1f %% (target <= 5 %%)"
          % (100.0 * (wall1 - serial_wall) / serial_wall))
    print("same-run ratios: in-process task / tool process, paired per mesh: %.3f; "
          "batch 1 worker, wall / sum of its task seconds: %.3f (Dask, start-up and idle: "
          "%.3f s per mesh)" % (sum(inproc_s) / serial_wall, wall1 / task1, (wall1 - task1) / n))
    print("scheduler + client per trivial task (2000 tasks, 2 workers): %.2f ms"
          % (1000.0 * overhead))
    print("I/O per mesh: %.0f KB mesh read (mean; max %.0f KB), %.0f KB .seg written"
          % (sum(sizes) / n / 1024.0, max(sizes) / 1024.0, sum(seg_sizes) / n / 1024.0))
    if not args.work:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
