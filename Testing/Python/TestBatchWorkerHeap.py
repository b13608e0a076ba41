"""A batch task serves large blocks from the heap even in a Dask worker's environment.

Dask's nanny starts workers with MALLOC_TRIM_THRESHOLD_ set, which pins glibc's mmap threshold
at 128 KiB. The test starts a child process with that variable (as the nanny does) and counts
glibc's mmapped blocks (mallinfo2().hblks) around a 4 MiB malloc: before the first task it is
a fresh mmap (the environment bites, so the test can see a difference), after a task
(`partaware.batch._tasks.run` on a mesh that does not exist: an error row, at once) it comes
from the heap."""

import json
import os
import subprocess
import sys

CHILD = r'''
import ctypes, ctypes.util, json, sys
from partaware.batch import _tasks

class MallInfo2(ctypes.Structure):
    _fields_ = [(n, ctypes.c_size_t) for n in ("arena", "ordblks", "smblks", "hblks", "hblkhd",
                "usmblks", "fsmblks", "uordblks", "fordblks", "keepcost")]

libc = ctypes.CDLL(ctypes.util.find_library("c"))
libc.mallinfo2.restype = MallInfo2
libc.malloc.restype = ctypes.c_void_p
libc.malloc.argtypes = [ctypes.c_size_t]
libc.free.argtypes = [ctypes.c_void_p]

def mmapped_by(size):
    before = libc.mallinfo2().hblks
    p = libc.malloc(size)
    during = libc.mallinfo2().hblks
    libc.free(p)
    return during - before

first = mmapped_by(4 << 20)
row = _tasks.run({"command": "segment", "name": "missing", "mesh": "/nonexistent/missing.off",
                  "outdir": "/nonexistent", "options": {}})
json.dump({"before": first, "after": mmapped_by(4 << 20), "status": row["status"]}, sys.stdout)
'''


def main():
    if not sys.platform.startswith("linux"):
        print("skipped: glibc's malloc statistics are Linux-only")
        return 77
    env = dict(os.environ, MALLOC_TRIM_THRESHOLD_="65536")
    r = subprocess.run([sys.executable, "-c", CHILD], env=env, capture_output=True, text=True)
    print(r.stdout + r.stderr)
    if r.returncode != 0:
        print("FAIL: the child process failed")
        return 1
    seen = json.loads(r.stdout.strip().splitlines()[-1])
    failures = 0
    for ok, what in [
            (seen["status"] == "error", "the task on a missing mesh gives an error row"),
            (seen["before"] == 1, "before any task a 4 MiB block is mmapped under Dask's "
             "MALLOC_TRIM_THRESHOLD_ (got %d new mmapped blocks)" % seen["before"]),
            (seen["after"] == 0, "after a task a 4 MiB block comes from the heap (got %d new "
             "mmapped blocks)" % seen["after"])]:
        print(("ok: " if ok else "FAIL: ") + what)
        failures += not ok
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
