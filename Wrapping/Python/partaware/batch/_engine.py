"""Running the tasks on Dask: the client (an embedded LocalCluster, an existing scheduler or a
client the caller passes), the map over the jobs, results as they complete, the progress line."""

import contextlib
import logging
import os
import sys
import time
import uuid

from . import _tasks


def default_workers():
    """One worker process per core this process may use."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except (AttributeError, OSError):
        return max(1, os.cpu_count() or 1)


@contextlib.contextmanager
def open_client(client=None, workers=None, scheduler=None, retries=3):
    """A dask.distributed Client: `client` itself when given; else one connected to
    `scheduler` (an address such as tcp://host:8786, or a scheduler file); else an embedded
    LocalCluster of `workers` processes (default: one per core) with one thread each, which
    survives `retries` worker deaths per mesh and is closed on exit."""
    if client is not None:
        yield client
        return
    import dask
    from distributed import Client, LocalCluster

    if scheduler:
        if os.path.isfile(scheduler):
            with Client(scheduler_file=scheduler, timeout="30s") as c:
                yield c
        else:
            with Client(scheduler, timeout="30s") as c:
                yield c
        return
    # The scheduler reads allowed-failures when it starts; Dask's nanny starts each worker with
    # OMP_NUM_THREADS=1, and the tasks pass their thread count to the filters explicitly.
    with dask.config.set({"distributed.scheduler.allowed-failures": int(retries)}):
        cluster = LocalCluster(n_workers=int(workers or default_workers()), threads_per_worker=1,
                               processes=True, dashboard_address=None,
                               silence_logs=logging.ERROR)
    try:
        with Client(cluster) as c:
            yield c
    finally:
        cluster.close()


class Progress:
    """done/total, meshes per second and the ETA on stderr: one line rewritten in place on a
    terminal, a line every few seconds otherwise."""

    def __init__(self, command, total, skipped, enabled, stream=None):
        self.command = command
        self.total = total
        self.done = skipped
        self.skipped = skipped
        self.errors = 0
        self.enabled = enabled and total > 0
        self.stream = stream or sys.stderr
        self.tty = self.stream.isatty()
        self.start = time.monotonic()
        self.last = 0.0
        if self.enabled:
            self._show(force=True)

    def update(self, row):
        self.done += 1
        if row.get("status") == "error":
            self.errors += 1
        if self.enabled:
            self._show(force=self.done == self.total)

    def line(self):
        elapsed = time.monotonic() - self.start
        computed = self.done - self.skipped
        rate = computed / elapsed if elapsed > 0 else 0.0
        text = "partaware.batch %s: %d/%d done" % (self.command, self.done, self.total)
        extra = []
        if self.skipped:
            extra.append("%d skipped" % self.skipped)
        if self.errors:
            extra.append("%d error%s" % (self.errors, "" if self.errors == 1 else "s"))
        if extra:
            text += " (" + ", ".join(extra) + ")"
        if computed:
            text += ", %.2f meshes/s" % rate
        remaining = self.total - self.done
        if remaining and rate > 0:
            text += ", ETA %s" % _clock(remaining / rate)
        elif not remaining:
            text += ", %s" % _clock(elapsed)
        return text

    def _show(self, force=False):
        now = time.monotonic()
        if not force and now - self.last < (0.2 if self.tty else 5.0):
            return
        self.last = now
        if self.tty:
            end = "\n" if self.done == self.total else ""
            self.stream.write("\r\033[K" + self.line() + end)
        else:
            self.stream.write(self.line() + "\n")
        self.stream.flush()


def _clock(seconds):
    seconds = int(round(seconds))
    return "%d:%02d:%02d" % (seconds // 3600, seconds // 60 % 60, seconds % 60)


def error_row(job, message):
    return {"command": job["command"], "name": job["name"], "mesh": job["mesh"],
            "status": "error", "message": message}


def _describe(exception):
    if type(exception).__name__ == "KilledWorker":
        return ("the worker running this mesh died too often (a crash in the filters or out of "
                "memory); Dask gave up on it: %s" % exception)
    return "the task failed outside the filters: %s: %s" % (type(exception).__name__, exception)


def execute(client, jobs, retries, on_row):
    """Runs _tasks.run over `jobs` and calls on_row(index, row) as each finishes, in completion
    order. A task whose worker dies is re-run on another worker by the scheduler; a task that
    raises (outside the per-mesh error handling) is retried `retries` times, then becomes an
    error row. On KeyboardInterrupt the unfinished tasks are cancelled and it re-raises."""
    from distributed import as_completed

    if not jobs:
        return
    token = uuid.uuid4().hex[:12]
    keys = ["partaware-%s-%s-%d" % (job["command"], token, i) for i, job in enumerate(jobs)]
    futures = client.map(_tasks.run, jobs, key=keys, pure=False, retries=int(retries))
    index = {f.key: i for i, f in enumerate(futures)}
    pending = set(index)
    try:
        for future in as_completed(futures):
            i = index[future.key]
            if future.status == "finished":
                row = future.result()
            else:
                row = error_row(jobs[i], _describe(future.exception()))
            pending.discard(future.key)
            future.release()
            on_row(i, row)
    except BaseException:
        client.cancel([f for f in futures if f.key in pending])
        raise
