#!/usr/bin/env python3
"""A study's statistics over successive windows of its runs' frames.

    python3 studies/window_series.py DB STUDY [--width 0.5] [--from 1.0]
                                              [--pneumap build/pneumap]

For every finished run of STUDY in the result database DB, the recorded
frames are cut into windows of --width seconds from --from to the end, and
each window is classified on its own (`pneumap classify --from A --json`
on the frames with t < B). Printed per case (the sweep's setting), the
mean and standard error over its seeds of the suspended share and the mean
solids velocity in each window, and the labels: where a statistic stops
drifting beyond the seeds' spread, the runs are stationary.

Needs the runs' frames (output.every and frames on, the default).
"""
import argparse
import collections
import json
import os
import sqlite3
import subprocess
import sys
import tempfile

from convergence_table import mean_se  # the same folder: a seed set's mean and standard error


def window_statistics(pneumap, folder, start, end):
    """Classify the frames of `folder` with start <= t < end."""
    frames = os.path.join(folder, "frames.csv")
    with tempfile.NamedTemporaryFile("w", suffix=".csv", delete=False) as cut:
        with open(frames) as f:
            header = f.readline()
            cut.write(header)
            for line in f:
                t = float(line.split(",", 1)[0])
                if t >= end - 1e-9:
                    break
                if t >= start - 1e-9:
                    cut.write(line)
        name = cut.name
    try:
        out = subprocess.run(
            [pneumap, "classify", name, "--scene", os.path.join(folder, "scene.yaml"), "--from", str(start), "--json"],
            check=True, capture_output=True, text=True).stdout
    finally:
        os.unlink(name)
    r = json.loads(out)
    s = r.get("statistics", {})
    return r["regime"], s.get("suspended_share"), s.get("mean_axial_velocity")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("db")
    ap.add_argument("study")
    ap.add_argument("--width", type=float, default=0.5, help="window width, s (default 0.5)")
    ap.add_argument("--from", dest="start", type=float, default=1.0, help="first window's start, s (default 1.0)")
    ap.add_argument("--pneumap", default=os.path.join(os.path.dirname(__file__), "..", "build", "pneumap"))
    a = ap.parse_args()
    if not a.width > 0:
        sys.exit("window_series: --width must be above 0")
    db = sqlite3.connect(f"file:{a.db}?mode=ro", uri=True)
    rows = db.execute(
        "SELECT r.case_key, r.seed, r.output_dir, s.duration FROM runs r JOIN studies st ON r.study_id = st.id "
        "LEFT JOIN (SELECT run_id, value AS duration FROM metrics WHERE name = 'simulated_seconds') s "
        "ON s.run_id = r.id WHERE st.name = ? AND r.status = 'done' ORDER BY r.case_key, r.seed",
        (a.study,)).fetchall()
    if not rows:
        sys.exit(f"window_series: no finished runs of study '{a.study}' in {a.db}")
    cases = collections.OrderedDict()
    base = os.path.dirname(os.path.abspath(a.db))  # output_dir is relative to the database's folder
    for key, seed, folder, duration in rows:
        folder = os.path.join(base, folder)
        cases.setdefault(key.split(";seed=")[0] if ";seed=" in key else "", []).append((seed, folder, duration))
    for case, runs in cases.items():
        end = min(float(d) if d is not None else 1e300 for _, _, d in runs)
        if end == 1e300:
            with open(os.path.join(runs[0][1], "summary.json")) as f:
                end = json.load(f)["simulated_seconds"]
        print(f"\n{a.study} {case or '(base)'}: {len(runs)} seeds")
        print("| window s | suspended | solids velocity m/s | labels |")
        print("| --- | --- | --- | --- |")
        t = a.start
        while t + a.width <= end + 1e-9:
            stats = [window_statistics(a.pneumap, folder, t, t + a.width) for _, folder, _ in runs]
            sm, sse = mean_se([s for _, s, _ in stats])
            vm, vse = mean_se([v for _, _, v in stats])
            labels = collections.Counter(l for l, _, _ in stats)
            lab = ", ".join(f"{l} x{n}" for l, n in labels.most_common())
            print(f"| {t:.2f}-{t + a.width:.2f} | {sm:.3f} ± {sse:.3f} | {vm:.2f} ± {vse:.2f} | {lab} |")
            t += a.width


if __name__ == "__main__":
    main()
