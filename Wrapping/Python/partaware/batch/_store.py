"""Files of a batch: atomic writes, the per-mesh stamps that make a run resumable, results.csv,
and the k files of `segment --parts-from`. Plain Python (no VTK, no Dask): the client and the
workers both use it."""

import csv
import io
import json
import os
import stat
import tempfile

from ._filters import MESH_EXTENSIONS

RESULT_FIELDS = ("command", "name", "status", "faces", "parts", "seconds", "peak_mb", "mesh",
                 "worker", "message")
STAMP_FOLDER = ".partaware-batch"
STAMP_VERSION = 1


class OutputError(OSError):
    """An output path the batch must not or cannot write."""


def check_output_path(path):
    """The file a write of `path` replaces: a symlink is written through (its target is
    replaced, the link stays); a FIFO, device or folder is refused."""
    target = os.path.realpath(path)
    try:
        st = os.stat(target)
    except FileNotFoundError:
        return target
    if not stat.S_ISREG(st.st_mode):
        raise OutputError(path + ": exists and is not a regular file (refusing to replace it)")
    return target


def atomic_write(path, text):
    """Writes `text` to a temporary file next to `path`, flushes it to disk and renames it over
    `path`: a reader sees the old file or the whole new one, never a part."""
    target = check_output_path(path)
    folder = os.path.dirname(target) or "."
    fd, tmp = tempfile.mkstemp(prefix="." + os.path.basename(target) + ".", suffix=".partaware-tmp",
                               dir=folder)
    try:
        with os.fdopen(fd, "w", encoding="utf-8", newline="") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        os.chmod(tmp, 0o666 & ~_umask())
        os.replace(tmp, target)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise


def _umask():
    mask = os.umask(0)
    os.umask(mask)
    return mask


def file_state(path):
    """(size, mtime in ns) of `path`, or None when it does not exist."""
    try:
        st = os.stat(path)
    except OSError:
        return None
    return [st.st_size, st.st_mtime_ns]


def stamp_path(outdir, command, name):
    return os.path.join(outdir, STAMP_FOLDER, "%s.%s.json" % (name, command))


def write_stamp(path, inputs, options, outputs, result):
    """Records that `outputs` were made from `inputs` (paths) with `options`, after the outputs
    are in place: a run killed before this line leaves no stamp, so the mesh is redone."""
    os.makedirs(os.path.dirname(path), exist_ok=True)
    stamp = {
        "version": STAMP_VERSION,
        "inputs": {p: file_state(p) for p in inputs},
        "options": options,
        "outputs": {p: file_state(p) for p in outputs},
        "result": result,
    }
    atomic_write(path, json.dumps(stamp, indent=1, sort_keys=True) + "\n")


def read_stamp(path):
    try:
        with open(path, encoding="utf-8") as f:
            stamp = json.load(f)
    except (OSError, ValueError):
        return None
    return stamp if isinstance(stamp, dict) and stamp.get("version") == STAMP_VERSION else None


def up_to_date(path, inputs, options):
    """The stamp's result when the stamp at `path` was made from exactly these inputs (each
    unchanged in size and modification time since) and options, and its outputs are still the
    files it recorded, each newer than every input; else None."""
    stamp = read_stamp(path)
    if stamp is None or stamp.get("options") != options:
        return None
    recorded = stamp.get("inputs", {})
    if sorted(recorded) != sorted(inputs):
        return None
    newest_input = 0
    for p in inputs:
        now = file_state(p)
        if now is None or now != recorded[p]:
            return None
        newest_input = max(newest_input, now[1])
    for p, recorded_state in stamp.get("outputs", {}).items():
        now = file_state(p)
        if now is None or now != recorded_state or now[1] < newest_input:
            return None
    return stamp.get("result")


def results_path(outdir):
    return os.path.join(outdir, "results.csv")


def read_results(outdir):
    """The rows of OUTDIR/results.csv (dicts of RESULT_FIELDS, all strings); [] when absent."""
    try:
        with open(results_path(outdir), newline="", encoding="utf-8") as f:
            return [dict(r) for r in csv.DictReader(f)]
    except FileNotFoundError:
        return []


def _cell(value):
    if value is None:
        return ""
    if isinstance(value, float):
        return "%.3f" % value
    return str(value).replace("\r", " ").replace("\n", " | ")


def write_results(outdir, command, rows):
    """Writes OUTDIR/results.csv: the rows of other commands and of meshes this run did not
    touch are kept; `rows` replace those with the same command and name. One atomic write."""
    names = {r["name"] for r in rows}
    kept = [r for r in read_results(outdir)
            if r.get("command") != command or r.get("name") not in names]
    out = io.StringIO()
    writer = csv.DictWriter(out, fieldnames=RESULT_FIELDS, extrasaction="ignore",
                            lineterminator="\n")
    writer.writeheader()
    for r in kept:
        writer.writerow({k: r.get(k, "") for k in RESULT_FIELDS})
    for r in rows:
        writer.writerow({k: _cell(r.get(k)) for k in RESULT_FIELDS})
    atomic_write(results_path(outdir), out.getvalue())


def read_parts_file(path):
    """The k of each mesh name from `path`: lines of "NAME K", or the benchmark's file of one
    number per line, where line N is the k of N.off (name "N"). Raises ValueError with the line
    of a malformed file."""
    with open(path, encoding="utf-8") as f:
        lines = f.read().splitlines()
    while lines and not lines[-1].strip():
        lines.pop()
    words = [line.split("#", 1)[0].split() for line in lines]
    parts = {}
    if words and all(len(w) == 1 for w in words):
        for number, w in enumerate(words, start=1):
            parts[str(number)] = _parse_k(w[0], path, number)
        return parts
    for number, w in enumerate(words, start=1):
        if not w:
            continue
        if len(w) != 2:
            raise ValueError("%s:%d: expected 'NAME K' (or one number per line), got %r"
                             % (path, number, lines[number - 1]))
        name, ext = os.path.splitext(w[0])
        parts[name if ext[1:].lower() in MESH_EXTENSIONS else w[0]] = _parse_k(w[1], path, number)
    return parts


def _parse_k(text, path, number):
    try:
        k = int(text)
    except ValueError:
        raise ValueError("%s:%d: %r is not a number of parts" % (path, number, text)) from None
    if not 0 <= k <= 256:
        raise ValueError("%s:%d: %d parts is outside 0..256 (0 = automatic)" % (path, number, k))
    return k
