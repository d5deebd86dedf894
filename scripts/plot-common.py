# plot-common.py: what the plot-* scripts and scripts/study share: finding ppcz-post, making sure
# its tables exist for a result, reading CSV tables, a straight-line fit with R^2.
# Run the scripts with /usr/bin/python3 (Debian's h5py and matplotlib).
import csv
import math
import os
import subprocess
import sys

import numpy as np

# Read results that ppcz-run is still writing (it flushes every frame): HDF5's
# file locking would refuse them.  Must be set before h5py opens a file.
os.environ.setdefault("HDF5_USE_FILE_LOCKING", "FALSE")

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def fail(message):
    sys.stderr.write("%s: %s\n" % (os.path.basename(sys.argv[0]), message))
    sys.exit(1)


def post_program():
    """$PPCZ_POST if set (the tests point it at their build), else build/bin/ppcz-post."""
    if os.environ.get("PPCZ_POST"):
        return os.environ["PPCZ_POST"]
    for build in ("build", "build/asan"):
        path = os.path.join(ROOT, build, "bin", "ppcz-post")
        if os.access(path, os.X_OK):
            return path
    fail("ppcz-post is not built (run make)")


def ensure_tables(results, directory, extra=()):
    """Runs ppcz-post RESULTS -o DIR unless DIR holds its tables newer than RESULTS."""
    wanted = [os.path.join(directory, name) for name in ("fractures.csv", "wings.csv", "box_counts.csv", "metrics.csv")]
    fresh = all(os.path.exists(p) and os.path.getmtime(p) >= os.path.getmtime(results) for p in wanted)
    if fresh and not extra:
        return
    command = [post_program(), results, "-o", directory] + list(extra)
    done = subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if done.returncode != 0:
        fail(done.stderr.strip() or "ppcz-post failed")


def table_lines(path):
    """A CSV's lines, the '#' comment lines a study table starts with apart:
    (comments without their '#', the table's lines)."""
    if not os.path.exists(path):
        fail("%s: no such table" % path)
    with open(path, newline="") as f:
        lines = f.readlines()
    comments = [l[1:].strip() for l in lines if l.startswith("#")]
    return comments, [l for l in lines if not l.startswith("#")]


def table_units(path):
    """Each header name without its unit, and the unit ("L1 [m]": L1, m; "" if none)."""
    _, lines = table_lines(path)
    header = next(csv.reader(lines[:1]), [])
    return [(c.split(" [")[0], c.split(" [", 1)[1].rstrip("]") if " [" in c else "") for c in header]


def mean_std(values):
    """Mean and sample standard deviation (None below two values)."""
    mean = sum(values) / len(values)
    if len(values) < 2:
        return mean, None
    if max(values) == min(values):  # all alike: exactly no spread, not the sum's round-off
        return values[0], 0.0
    return mean, math.sqrt(sum((v - mean) ** 2 for v in values) / (len(values) - 1))


def read_table(path):
    """A CSV with a header as a dict of columns (numbers where they parse), keyed by
    the header's names without their units; '#' comment lines before it are skipped."""
    _, lines = table_lines(path)
    rows = list(csv.DictReader(lines))
    columns = {}
    for row in rows:
        for key, value in row.items():
            try:
                value = float(value)
            except (TypeError, ValueError):
                pass
            # "L1 [m]": the unit ppcz-post writes in every header is not part of the name
            columns.setdefault(key.split(" [")[0] if key else key, []).append(value)
    return columns


def line_fit(x, y):
    """Least-squares y = a + b x; returns (a, b, R^2), NaN where undefined."""
    pairs = [(a, b) for a, b in zip(x, y) if math.isfinite(a) and math.isfinite(b)]
    n = len(pairs)
    if n < 2:
        return float("nan"), float("nan"), float("nan")
    mx = sum(p[0] for p in pairs) / n
    my = sum(p[1] for p in pairs) / n
    sxx = sum((p[0] - mx) ** 2 for p in pairs)
    sxy = sum((p[0] - mx) * (p[1] - my) for p in pairs)
    syy = sum((p[1] - my) ** 2 for p in pairs)
    if sxx == 0:
        return float("nan"), float("nan"), float("nan")
    b = sxy / sxx
    a = my - b * mx
    # a constant y (every run saturated at the specimen edge) has no variance
    # to explain: R^2 is undefined, not a perfect fit
    r2 = 1 - max(syy - b * sxy, 0) / syy if syy > 0 else float("nan")
    return a, b, r2


def elset_names(h5):
    if "mesh/elset_names" not in h5:
        return []
    return [n.decode() if isinstance(n, bytes) else str(n) for n in h5["mesh/elset_names"][()]]


def frame_group(h5, frame):
    """The /frames/NNNNNN group of frame number `frame` (None: the last)."""
    if "frames" not in h5 or len(h5["frames"]) == 0:
        fail("%s: no frames" % h5.filename)
    names = sorted((int(n), n) for n in h5["frames"] if n.isdigit())
    if frame is None:
        return h5["frames"][names[-1][1]], names[-1][0]
    for number, name in names:
        if number == frame:
            return h5["frames"][name], number
    fail("%s: no frame %d" % (h5.filename, frame))


def breakdown_pressure(time, pressure, injected, drop=0.005):
    """The breakdown of an injection history: the first maximum of the
    pressure after the injection starts (the last sample with nothing
    injected) from which it then falls by more than `drop` of itself.
    Returns ((pressure, time, time since the injection started), None), or
    (None, the reason) when the pressure only fell or only rose."""
    time, pressure, injected = (np.asarray(v, dtype=float) for v in (time, pressure, injected))
    dry = np.nonzero(injected <= 0)[0]
    start = int(dry[-1]) if dry.size else 0
    t, p = time[start:], pressure[start:]
    keep = np.isfinite(p)
    t, p = t[keep], p[keep]
    if p.size < 3:
        return None, "fewer than 3 pressures after the injection starts"
    peak = 0
    for i in range(1, p.size):
        if p[i] > p[peak]:
            peak = i
        elif p[i] < (1 - drop) * p[peak]:
            if peak == 0:
                return None, "the pressure never rose after the injection started"
            return (p[peak], t[peak], t[peak] - time[start]), None
    return None, "the pressure rose to the end (%.4g MPa)" % (p[peak] / 1e6)
