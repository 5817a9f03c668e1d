#!/usr/bin/env python3
"""The convergence table of a one-at-a-time study along one axis.

For each setting of AXIS (and the base case): the mean over the seeds of
each metric, its standard error, and, over three successive settings that
halve the axis, the observed order p = log2(|f4 - f2| / |f2 - f1|) and
Richardson's estimate of the limit f1 + (f1 - f2) / (2^p - 1), with the
uncertainty that the finest mean's standard error and the order's own
spread give it. Where the differences are within two standard errors the
order is not defined by the data and is written '-'.

  python3 studies/convergence_table.py DB STUDY AXIS [BASE_VALUE]

e.g. python3 studies/convergence_table.py results/gas-step-after.sqlite \
         convergence-gas-step-30-016 time.fluid_cfl 0.0625

The pressure drop is the classification window's (pressure_drop_window_mean)
where the run has it, else the mean of the frames' drops from the window's
start (the series table), which older builds give.
"""
import math
import sqlite3
import sys
from collections import defaultdict

METRICS = [("suspended_share", "suspended"), ("mean_axial_velocity", "v_s m/s"), ("pressure", "dp Pa/m"),
           ("wall_seconds", "wall s")]


def runs(db, study):
    con = sqlite3.connect(db)
    q = """select r.id, r.case_key, r.status, r.wall_seconds from runs r join studies s on s.id = r.study_id
           where s.name = ?"""
    out = []
    for rid, key, status, wall in con.execute(q, (study,)):
        if status != "done":
            continue
        m = dict(con.execute("select name, value from metrics where run_id = ?", (rid,)).fetchall())
        if "pressure_drop_window_mean" in m:
            m["pressure"] = m["pressure_drop_window_mean"]
        else:
            start = m.get("window_start", 0.0)
            vals = [v for (v,) in con.execute(
                "select value from series where run_id = ? and name = 'pressure_drop' and t >= ?", (rid, start))]
            m["pressure"] = sum(vals) / len(vals) if vals else float("nan")
        m["wall_seconds"] = wall
        out.append((key, m))
    return out


def as_setting(v):
    """A number where the value is one, else the word itself (an axis such
    as gas.outer_correctors: auto, 1, 2)."""
    try:
        return float(v)
    except ValueError:
        return v


def shown(s):
    return f"{s:g}" if isinstance(s, float) else s


def setting_of(key, axis, base):
    """The case's value of axis (the base's where the key names none), or
    None for a case of another axis."""
    value = base
    for part in filter(None, key.split(";")):
        name, _, v = part.partition("=")
        if name == axis:
            value = as_setting(v)
        elif name != "seed":
            return None
    return value


def mean_se(xs):
    n = len(xs)
    mu = sum(xs) / n
    if n < 2:
        return mu, float("nan")
    var = sum((x - mu) ** 2 for x in xs) / (n - 1)
    return mu, math.sqrt(var / n)


def main():
    db, study, axis = sys.argv[1:4]
    base = as_setting(sys.argv[4]) if len(sys.argv) > 4 else float("nan")
    by = defaultdict(lambda: defaultdict(list))
    for key, m in runs(db, study):
        s = setting_of(key, axis, base)
        if s is None:
            continue
        for name, _ in METRICS:
            if name in m and m[name] is not None:
                by[s][name].append(m[name])
    settings = sorted(by, key=lambda s: (isinstance(s, str), s if isinstance(s, str) else 0.0, s if isinstance(s, float) else 0.0))
    print(f"{study}: {axis}")
    head = f"| {axis} | seeds | " + " | ".join(label for _, label in METRICS) + " |"
    print(head)
    print("|" + " --- |" * (2 + len(METRICS)))
    stats = {}
    for s in settings:
        row = [shown(s), str(len(by[s]["suspended_share"]))]
        for name, _ in METRICS:
            mu, se = mean_se(by[s][name])
            stats[(s, name)] = (mu, se)
            row.append(f"{mu:.4g}" if name == "wall_seconds" or math.isnan(se) else f"{mu:.4g} ± {se:.2g}")
        print("| " + " | ".join(row) + " |")
    print()
    print("observed order and Richardson's limit, over three successive halvings:")
    for name, label in METRICS[:3]:
        for k in range(len(settings) - 2):
            f1, f2, f4 = (stats[(settings[k + i], name)] for i in range(3))
            if any(isinstance(settings[k + i], str) for i in range(3)):
                continue
            if not (abs(settings[k + 1] / settings[k] - 2) < 1e-9 and abs(settings[k + 2] / settings[k + 1] - 2) < 1e-9):
                continue
            d1, d2 = f2[0] - f1[0], f4[0] - f2[0]
            noise1 = 2 * math.hypot(f1[1], f2[1])
            noise2 = 2 * math.hypot(f2[1], f4[1])
            where = "/".join(shown(settings[k + i]) for i in range(3))
            if abs(d1) <= noise1 or abs(d2) <= noise2 or d1 * d2 <= 0:
                print(f"  {label} at {where}: differences {d2:+.3g}, {d1:+.3g} "
                      f"(two standard errors {noise2:.2g}, {noise1:.2g}): order not defined by the data")
                continue
            p = math.log2(abs(d2) / abs(d1))
            ext = f1[0] + d1 * (-1) / (2 ** p - 1) if p > 0 else float("nan")
            # the limit's uncertainty: the finest mean's and the step's
            unc = math.hypot(f1[1], abs(d1) / (2 ** p - 1) * 0.5) if p > 0 else float("nan")
            print(f"  {label} at {where}: observed order {p:.2f}, Richardson limit {ext:.4g} ± {unc:.2g}")


if __name__ == "__main__":
    main()
