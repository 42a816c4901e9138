#!/usr/bin/env python3
"""Turn the Google Benchmark JSON of vereshchagin_bench_kuka / _chains / _floating into the
plots of docs/figures/ and the Markdown tables of docs/benchmarks.md.

    python3 benchmarks/plot_benchmarks.py --out docs/figures --tables tables.md kuka.json chains.json floating.json
    python3 benchmarks/plot_benchmarks.py --merge kuka.bench.json kuka.bench.r1.json kuka.bench.r2.json
    python3 benchmarks/plot_benchmarks.py --builds bench=kuka.bench.json bench-clang=kuka.bench-clang.json

Every number is the CPU time per call of one row, taken from the `median` aggregate when the row was
repeated (else from its single run); every ratio divides two numbers of the same JSON file, i.e. of one
run. Needs Python 3 and matplotlib (Debian: python3-matplotlib).
"""

import argparse
import json
import math
import os
import sys

try:  # only the figures need it: --merge and --builds run without
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # noqa: E402
except ImportError:
    plt = None

POLICIES = ["Svd", "LdltRankOne", "Rrqr"]
STYLE = {
    "Svd": dict(color="tab:blue", marker="o"),
    "LdltRankOne": dict(color="tab:orange", marker="s"),
    "Rrqr": dict(color="tab:green", marker="^"),
    "KDL": dict(color="tab:red", marker="x", linestyle="--"),
    "ABA": dict(color="tab:gray", marker=".", linestyle=":"),
}
TIP_M = [0, 1, 3, 6]
KUKA_POOLS = [("kuka_regular", "regular"), ("kuka_stretched", "stretched q = 0"), ("kuka_trajectory", "trajectory 1 kHz")]
UNIT_NS = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}


class Row:
    """One benchmark row: family (HD, KDL_HD, ABA, ...), implementation, robot, n, m, time [ns]."""

    def __init__(self, entry, source):
        self.name = entry.get("run_name", entry["name"])
        self.source = source
        parts = self.name.split("/")
        self.family = parts[0]
        rest = parts[1:]
        self.impl = None
        if self.family == "HD":
            self.impl, rest = rest[0], rest[1:]
        self.robot = rest[0] if rest else ""
        self.n = int(entry.get("n", 0))
        self.m = int(entry.get("m", 0))
        self.rank = int(entry["rank"]) if "rank" in entry else None
        self.sweeps = entry.get("sweeps")
        self.ns = entry["cpu_time"] * UNIT_NS[entry.get("time_unit", "ns")]
        self.real_ns = entry["real_time"] * UNIT_NS[entry.get("time_unit", "ns")]
        self.cv = None
        self.spread = None  # (min, max) over repetitions, when present

    @property
    def key(self):
        return (self.family, self.impl, self.robot, self.n, self.m)


def read_run(path):
    """One Google Benchmark JSON file, or an exit that names the file and what is wrong with it."""
    try:
        with open(path) as f:
            data = json.load(f)
    except (OSError, ValueError) as e:
        sys.exit("plot_benchmarks.py: %s: cannot read it as JSON (%s)" % (path, e))
    if not isinstance(data, dict) or not isinstance(data.get("benchmarks"), list):
        sys.exit("plot_benchmarks.py: %s: not a Google Benchmark result (no list 'benchmarks')" % path)
    return data


def load(paths):
    """Rows keyed by (family, impl, robot, n, m); medians preferred over single runs."""
    rows, context = {}, {}
    for path in paths:
        data = read_run(path)
        context[path] = data.get("context", {})
        singles, medians, cvs, reps = {}, {}, {}, {}
        for entry in data["benchmarks"]:
            if entry.get("error_occurred"):
                continue
            run_type = entry.get("run_type", "iteration")
            agg = entry.get("aggregate_name") if run_type == "aggregate" else None
            if agg == "cv":  # a ratio (its counters are NaN); keyed by the median row's key below
                cvs[entry.get("run_name", entry["name"])] = entry["cpu_time"]
                continue
            if run_type == "aggregate" and agg != "median":
                continue
            row = Row(entry, path)
            if agg == "median":
                medians[row.key] = row
            else:
                singles.setdefault(row.key, row)
                reps.setdefault(row.key, []).append(row.ns)
        for key, row in singles.items():
            chosen = medians.get(key, row)
            chosen.cv = cvs.get(chosen.name)
            if len(reps.get(key, [])) > 1:
                chosen.spread = (min(reps[key]), max(reps[key]))
            rows[key] = chosen
        for key, row in medians.items():  # aggregates-only files
            if key not in rows:
                row.cv = cvs.get(row.name)
                rows[key] = row
    return rows, context


def get(rows, family, impl, robot, n=None, m=0):
    for key, row in rows.items():
        if key[0] == family and key[1] == impl and key[2] == robot and (n is None or key[3] == n) and key[4] == m:
            return row
    return None


def fmt_time(ns):
    if ns is None:
        return "—"
    if ns >= 1e9:
        return "%.3g s" % (ns / 1e9)
    if ns >= 1e6:
        return "%.3g ms" % (ns / 1e6)
    if ns >= 1e4:
        return "%.3g µs" % (ns / 1e3)
    return "%.0f ns" % ns


def fmt_ratio(a, b):
    if a is None or b is None:
        return "—"
    return "%.2f×" % (a.ns / b.ns)


def chain_sizes(rows, robot="chain"):
    return sorted({k[3] for k in rows if k[0] == "HD" and k[2] == robot})


def save(fig, out, name, written):
    path = os.path.join(out, name)
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)
    written.append(path)


def plot_time_vs_n(rows, out, written):
    sizes = chain_sizes(rows)
    if not sizes:
        return
    for m in TIP_M:
        fig, ax = plt.subplots(figsize=(6.4, 4.4))
        for p in POLICIES:
            pts = [(n, get(rows, "HD", p, "chain", n, m)) for n in sizes]
            pts = [(n, r.ns / 1e3) for n, r in pts if r]
            if pts:
                ax.plot(*zip(*pts), label=p, **STYLE[p])
        kdl = [(n, get(rows, "KDL_HD", None, "chain", n, m)) for n in sizes]
        kdl = [(n, r.ns / 1e3) for n, r in kdl if r]
        if kdl:
            ax.plot(*zip(*kdl), label="KDL ChainHdSolver_Vereshchagin", **STYLE["KDL"])
        if m == 0:
            aba = [(n, get(rows, "ABA", None, "chain", n, 0)) for n in sizes]
            aba = [(n, r.ns / 1e3) for n, r in aba if r]
            if aba:
                ax.plot(*zip(*aba), label="our aba()", **STYLE["ABA"])
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xticks(sizes)
        ax.set_xticklabels([str(n) for n in sizes])
        ax.set_xlabel("chain length n (segments)")
        ax.set_ylabel("CPU time per call [µs]")
        ax.set_title("Hybrid dynamics, m = %d constraint row%s at the tip" % (m, "" if m == 1 else "s"))
        ax.grid(True, which="both", alpha=0.3)
        ax.legend()
        save(fig, out, "time_vs_n_m%d.png" % m, written)


def plot_per_segment(rows, out, written):
    sizes = chain_sizes(rows)
    if not sizes:
        return
    fig, axes = plt.subplots(2, 2, figsize=(10, 7), sharex=True)
    for ax, m in zip(axes.flat, TIP_M):
        for p in POLICIES:
            pts = [(n, get(rows, "HD", p, "chain", n, m)) for n in sizes]
            pts = [(n, r.ns / n) for n, r in pts if r]
            if pts:
                ax.plot(*zip(*pts), label=p, **STYLE[p])
        kdl = [(n, get(rows, "KDL_HD", None, "chain", n, m)) for n in sizes]
        kdl = [(n, r.ns / n) for n, r in kdl if r]
        if kdl:
            ax.plot(*zip(*kdl), label="KDL", **STYLE["KDL"])
        ax.set_xscale("log")
        ax.set_xticks(sizes)
        ax.set_xticklabels([str(n) for n in sizes])
        ax.set_ylim(bottom=0)
        ax.set_title("m = %d at the tip" % m)
        ax.set_ylabel("time per segment [ns]")
        ax.grid(True, alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel("chain length n")
    axes[0][0].legend()
    fig.suptitle("Time per segment (CPU time / n): flat means O(n)")
    save(fig, out, "time_per_segment.png", written)


def plot_time_vs_m(rows, out, written):
    panels = []
    if get(rows, "HD", "Svd", "kuka_regular", None, 0):
        panels.append(("KUKA LWR, regular poses", "kuka_regular", None))
        panels.append(("KUKA LWR, stretched (q = 0)", "kuka_stretched", None))
    for n in (7, 56, 500):
        if get(rows, "HD", "Svd", "chain", n, 0):
            panels.append(("generated chain, n = %d" % n, "chain", n))
    if not panels:
        return
    cols = 3 if len(panels) > 4 else 2
    nrows = math.ceil(len(panels) / cols)
    fig, axes = plt.subplots(nrows, cols, figsize=(4.6 * cols, 3.6 * nrows), squeeze=False)
    for ax, (title, robot, n) in zip(axes.flat, panels):
        ms = sorted({k[4] for k in rows if k[0] == "HD" and k[2] == robot and (n is None or k[3] == n)})
        for p in POLICIES:
            pts = [(m, get(rows, "HD", p, robot, n, m)) for m in ms]
            pts = [(m, r.ns / 1e3) for m, r in pts if r]
            if pts:
                ax.plot(*zip(*pts), label=p, **STYLE[p])
        kdl = [(m, get(rows, "KDL_HD", None, robot, n, m)) for m in ms]
        kdl = [(m, r.ns / 1e3) for m, r in kdl if r]
        if kdl:
            ax.plot(*zip(*kdl), label="KDL", **STYLE["KDL"])
        ax.set_xticks(ms)
        ax.set_ylim(bottom=0)
        ax.set_title(title)
        ax.set_xlabel("constraint rows m at the tip")
        ax.set_ylabel("CPU time per call [µs]")
        ax.grid(True, alpha=0.3)
    for ax in list(axes.flat)[len(panels):]:
        ax.axis("off")
    axes[0][0].legend()
    fig.tight_layout()
    save(fig, out, "time_vs_m.png", written)


def plot_speedup_kuka(rows, out, written):
    groups = []
    for robot, label in (("kuka_regular", "regular"), ("kuka_stretched", "stretched")):
        for m in (0, 3, 6):
            kdl = get(rows, "KDL_HD", None, robot, None, m)
            if kdl:
                groups.append(("%s\nm = %d" % (label, m), [get(rows, "HD", p, robot, None, m) for p in POLICIES], kdl))
    if not groups:
        return
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(11, 4.4), gridspec_kw={"width_ratios": [3, 1.2]})
    width = 0.26
    for j, p in enumerate(POLICIES):
        xs = [i + (j - 1) * width for i in range(len(groups))]
        ys = [kdl.ns / ours[j].ns if ours[j] else 0 for _, ours, kdl in groups]
        bars = ax.bar(xs, ys, width, label=p, color=STYLE[p]["color"])
        for b, y in zip(bars, ys):
            ax.annotate("%.2f" % y, (b.get_x() + b.get_width() / 2, y), ha="center", va="bottom", fontsize=7)
    ax.axhline(1.0, color="k", linewidth=0.8)
    # Issue 13's targets on the regular pose: m = 0 >= 3x; m = 6 fastest >= 4x, Svd >= 1.6x.
    targets = {"regular\nm = 0": [(3.0, "target 3×")], "regular\nm = 6": [(4.0, "target 4× (fastest)"), (1.6, "target 1.6× (Svd)")]}
    for i, (label, _, _) in enumerate(groups):
        for y, text in targets.get(label, []):
            ax.plot([i - 1.5 * width, i + 1.5 * width], [y, y], color="k", linestyle="--", linewidth=1)
            ax.annotate(text, (i + 1.5 * width + 0.03, y), ha="left", va="center", fontsize=7)
    ax.set_xticks(range(len(groups)))
    ax.set_xticklabels([g[0] for g in groups])
    ax.set_ylabel("speed-up = KDL time / our time")
    ax.set_title("KUKA LWR: hybrid dynamics vs KDL ChainHdSolver_Vereshchagin")
    ax.legend()
    ax.grid(True, axis="y", alpha=0.3)
    pairs = [("ABA vs\nFdSolver_RNE", "ABA", "KDL_FD_RNE"), ("RNEA vs\nIdSolver_RNE", "RNEA", "KDL_ID_RNE")]
    labels, ys = [], []
    for label, ours, theirs in pairs:
        a, b = get(rows, ours, None, "kuka_regular", None, 0), get(rows, theirs, None, "kuka_regular", None, 0)
        if a and b:
            labels.append(label)
            ys.append(b.ns / a.ns)
    bars = ax2.bar(range(len(ys)), ys, 0.5, color="tab:gray")
    for b, y in zip(bars, ys):
        ax2.annotate("%.2f" % y, (b.get_x() + b.get_width() / 2, y), ha="center", va="bottom", fontsize=8)
    ax2.axhline(1.0, color="k", linewidth=0.8)
    ax2.set_xticks(range(len(ys)))
    ax2.set_xticklabels(labels)
    ax2.set_title("classical, regular poses")
    ax2.grid(True, axis="y", alpha=0.3)
    fig.tight_layout()
    save(fig, out, "speedup_kdl_kuka.png", written)


FLOATING = [("kuka_freeflyer", 6, "KUKA on a\nfree-flyer, m = 6"), ("kuka_six_joints", 6, "KUKA behind six\n1-DoF joints, m = 6"),
            ("biped_floating", 12, "biped floating,\nsoles held, m = 12"), ("biped_fixed", 12, "biped, pelvis fixed,\nsoles held, m = 12")]


def plot_floating(rows, out, written):
    """bench_floating: time per call of each policy, and the free-flyer / six-joints ratio."""
    groups = [(label, [get(rows, "HD", p, robot, None, m) for p in POLICIES]) for robot, m, label in FLOATING]
    if not any(any(r) for _, r in groups):
        return
    fig, ax = plt.subplots(figsize=(9, 4.2))
    width = 0.26
    for j, p in enumerate(POLICIES):
        xs = [i + (j - 1) * width for i in range(len(groups))]
        ys = [r[j].ns / 1e3 if r[j] else 0 for _, r in groups]
        bars = ax.bar(xs, ys, width, label=p, color=STYLE[p]["color"])
        for b, y in zip(bars, ys):
            ax.annotate("%.2f" % y, (b.get_x() + b.get_width() / 2, y), ha="center", va="bottom", fontsize=7)
    ratios = []
    for p in POLICIES:
        a, b = get(rows, "HD", p, "kuka_freeflyer", None, 6), get(rows, "HD", p, "kuka_six_joints", None, 6)
        if a and b:
            ratios.append("%s %.2f" % (p, a.ns / b.ns))
    ax.set_xticks(range(len(groups)))
    ax.set_xticklabels([g[0] for g in groups], fontsize=8)
    ax.set_ylabel("median CPU time per call [µs]")
    ax.set_title("Floating bases: free-flyer / six 1-DoF joints = " + ", ".join(ratios) + " (target ≤ 1.2)", fontsize=9)
    ax.legend()
    ax.grid(True, axis="y", alpha=0.3)
    fig.tight_layout()
    save(fig, out, "floating_base.png", written)


def plot_speedup_chains(rows, out, written):
    sizes = chain_sizes(rows)
    if not sizes or not get(rows, "KDL_HD", None, "chain", sizes[0], 0):
        return
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    ax = axes[0]
    for m, ls in ((0, ":"), (6, "-")):
        for p in POLICIES:
            pts = [(n, get(rows, "HD", p, "chain", n, m), get(rows, "KDL_HD", None, "chain", n, m)) for n in sizes]
            pts = [(n, k.ns / r.ns) for n, r, k in pts if r and k]
            if pts:
                style = dict(STYLE[p])
                style["linestyle"] = ls
                ax.plot(*zip(*pts), label="%s, m = %d" % (p, m), **style)
    ax.axhline(1.0, color="k", linewidth=0.8)
    ax.set_xscale("log")
    ax.set_xticks(sizes)
    ax.set_xticklabels([str(n) for n in sizes])
    ax.set_ylim(bottom=0)
    ax.set_xlabel("chain length n")
    ax.set_ylabel("speed-up = KDL time / our time")
    ax.set_title("hybrid dynamics vs ChainHdSolver_Vereshchagin")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8, ncol=2)
    ax = axes[1]
    for label, ours, theirs, style in (("ABA vs FdSolver_RNE", "ABA", "KDL_FD_RNE", "o-"),
                                       ("RNEA vs IdSolver_RNE", "RNEA", "KDL_ID_RNE", "s-")):
        pts = [(n, get(rows, ours, None, "chain", n, 0), get(rows, theirs, None, "chain", n, 0)) for n in sizes]
        pts = [(n, b.ns / a.ns) for n, a, b in pts if a and b]
        if pts:
            ax.plot(*zip(*pts), style, label=label)
    ax.axhline(1.0, color="k", linewidth=0.8)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xticks(sizes)
    ax.set_xticklabels([str(n) for n in sizes])
    ax.set_xlabel("chain length n")
    ax.set_title("classical algorithms vs KDL (FdSolver_RNE is O(n³))")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    save(fig, out, "speedup_kdl_chains.png", written)


def plot_spread(rows, out, written):
    cases = sorted({(k[3], k[4]) for k in rows if k[0] == "HD" and k[2] == "spread"})
    if not cases:
        return
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    width = 0.26
    for j, p in enumerate(POLICIES):
        xs = [i + (j - 1) * width for i in range(len(cases))]
        vals = [get(rows, "HD", p, "spread", n, m) for n, m in cases]
        ys = [r.ns / 1e6 if r else 0 for r in vals]
        bars = ax.bar(xs, ys, width, label=p, color=STYLE[p]["color"])
        for b, y in zip(bars, ys):
            ax.annotate(fmt_time(y * 1e6), (b.get_x() + b.get_width() / 2, y), ha="center", va="bottom", fontsize=7)
    ax.set_yscale("log")
    ax.set_xticks(range(len(cases)))
    ax.set_xticklabels(["n = %d, m = %d" % c for c in cases])
    ax.set_ylabel("CPU time per call [ms]")
    ax.set_title("Constraints on intermediate links (6-row sets every 6th link)")
    ax.legend()
    ax.grid(True, axis="y", which="both", alpha=0.3)
    save(fig, out, "spread_constraints.png", written)


def tables(rows, context):
    """Markdown tables of the medians and ratios (printed, and written with --tables)."""
    lines = []
    out = lines.append
    if get(rows, "HD", "Svd", "kuka_regular", None, 0):
        out("### KUKA LWR (median CPU time per call; speed-up = KDL / ours, same run)\n")
        out("| pose | m | Svd | LdltRankOne | Rrqr | KDL Vereshchagin | KDL/Svd | KDL/LdltRankOne | KDL/Rrqr | rank |")
        out("|---|---|---|---|---|---|---|---|---|---|")
        for robot, label in KUKA_POOLS:
            for m in (0, 3, 6):
                r = [get(rows, "HD", p, robot, None, m) for p in POLICIES]
                k = get(rows, "KDL_HD", None, robot, None, m)
                rank = r[0].rank if r[0] and r[0].rank is not None else "—"
                out("| %s | %d | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                    label, m, *[fmt_time(x.ns if x else None) for x in r], fmt_time(k.ns if k else None),
                    *[fmt_ratio(k, x) for x in r], rank))
        out("")
        if get(rows, "HD", "SvdWarm", "kuka_regular", None, 6):
            out("### Svd with and without warm start (median CPU time per call; Jacobi sweeps per call)\n")
            out("| pool | m | Svd | SvdWarm | KDL | KDL/Svd | KDL/SvdWarm | Svd/SvdWarm | sweeps cold → warm | rank |")
            out("|---|---|---|---|---|---|---|---|---|---|")
            for robot, label in KUKA_POOLS:
                for m in (3, 6):
                    c, w = get(rows, "HD", "Svd", robot, None, m), get(rows, "HD", "SvdWarm", robot, None, m)
                    k = get(rows, "KDL_HD", None, robot, None, m)
                    sweeps = "%.2f → %.2f" % (c.sweeps, w.sweeps) if c and w and c.sweeps and w.sweeps else "—"
                    out("| %s | %d | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                        label, m, fmt_time(c.ns if c else None), fmt_time(w.ns if w else None), fmt_time(k.ns if k else None),
                        fmt_ratio(k, c), fmt_ratio(k, w), fmt_ratio(c, w), sweeps, c.rank if c else "—"))
            out("")
        if get(rows, "HD", "LdltRankOne6", "kuka_regular", None, 6):
            out("### At most six rows fixed at compile time (`Policy<double, 6>`, m = 6; median CPU time per call)\n")
            out("| pool | Svd6 | SvdWarm6 | LdltRankOne6 | Rrqr6 | KDL | KDL/Svd6 | KDL/SvdWarm6 | KDL/LdltRankOne6 | KDL/Rrqr6 | dynamic/fixed: Svd, SvdWarm, LdltRankOne, Rrqr |")
            out("|---|---|---|---|---|---|---|---|---|---|---|")
            for robot, label in KUKA_POOLS:
                fixed = [get(rows, "HD", p, robot, None, 6) for p in ("Svd6", "Svd6Warm", "LdltRankOne6", "Rrqr6")]
                dynamic = [get(rows, "HD", p, robot, None, 6) for p in ("Svd", "SvdWarm", "LdltRankOne", "Rrqr")]
                k = get(rows, "KDL_HD", None, robot, None, 6)
                out("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                    label, *[fmt_time(x.ns if x else None) for x in fixed], fmt_time(k.ns if k else None),
                    *[fmt_ratio(k, x) for x in fixed], ", ".join(fmt_ratio(d, f) for d, f in zip(dynamic, fixed))))
            out("")
        out("| classical, regular poses | ours | KDL | KDL/ours |")
        out("|---|---|---|---|")
        for label, ours, theirs in (("FK (poses of all bodies)", "FK", None), ("RNEA / ChainIdSolver_RNE", "RNEA", "KDL_ID_RNE"),
                                    ("CRBA", "CRBA", None), ("ABA / ChainFdSolver_RNE", "ABA", "KDL_FD_RNE")):
            a = get(rows, ours, None, "kuka_regular", None, 0)
            b = get(rows, theirs, None, "kuka_regular", None, 0) if theirs else None
            out("| %s | %s | %s | %s |" % (label, fmt_time(a.ns if a else None), fmt_time(b.ns if b else None),
                                           fmt_ratio(b, a) if b else "—"))
        out("")
        spreads = [(k, r) for k, r in rows.items() if r.spread and k[2].startswith("kuka")]
        if spreads:
            worst = max(spreads, key=lambda kr: (kr[1].spread[1] - kr[1].spread[0]) / kr[1].ns)
            out("Repetition spread (max − min) / median: largest %.0f %% (%s); median row %.0f %%.\n" % (
                100 * (worst[1].spread[1] - worst[1].spread[0]) / worst[1].ns, worst[1].name,
                100 * sorted((r.spread[1] - r.spread[0]) / r.ns for _, r in spreads)[len(spreads) // 2]))
    if get(rows, "HD", "LdltRankOne", "kuka_freeflyer", None, 6):
        out("### Floating bases (median CPU time per call; bench_floating)\n")
        out("| robot | nv | m | Svd | LdltRankOne | Rrqr | ABA | rank |")
        out("|---|---|---|---|---|---|---|---|")
        for robot, m_task, label in FLOATING:
            for m in (0, m_task):
                r = [get(rows, "HD", p, robot, None, m) for p in POLICIES]
                a = get(rows, "ABA", None, robot, None, 0) if m == 0 else None
                nv = next((x.n for x in r if x), "—")
                out("| %s | %s | %d | %s | %s | %s | %s | %s |" % (
                    label.replace("\n", " "), nv, m, *[fmt_time(x.ns if x else None) for x in r],
                    fmt_time(a.ns) if a else "", r[0].rank if r[0] and r[0].rank is not None else "—"))
        out("")
        out("| ratio (same run) | Svd | LdltRankOne | Rrqr | ABA |")
        out("|---|---|---|---|---|")
        for label, num, den, m in (("free-flyer / six 1-DoF joints, m = 6 (target ≤ 1.2)", "kuka_freeflyer", "kuka_six_joints", 6),
                                   ("free-flyer / six 1-DoF joints, m = 0", "kuka_freeflyer", "kuka_six_joints", 0),
                                   ("biped floating / pelvis fixed, m = 12", "biped_floating", "biped_fixed", 12)):
            cells = [fmt_ratio(get(rows, "HD", p, num, None, m), get(rows, "HD", p, den, None, m)) for p in POLICIES]
            aba = fmt_ratio(get(rows, "ABA", None, num, None, 0), get(rows, "ABA", None, den, None, 0)) if m == 0 else ""
            out("| %s | %s | %s | %s | %s |" % (label, *cells, aba))
        out("")
    sizes = chain_sizes(rows)
    if sizes:
        out("### Generated chains, tip constraints (median CPU time per call)\n")
        out("| n | m | Svd | LdltRankOne | Rrqr | KDL | KDL/best ours | Svd/LdltRankOne |")
        out("|---|---|---|---|---|---|---|---|")
        for n in sizes:
            for m in TIP_M:
                r = [get(rows, "HD", p, "chain", n, m) for p in POLICIES]
                k = get(rows, "KDL_HD", None, "chain", n, m)
                best = min((x for x in r if x), key=lambda x: x.ns, default=None)
                out("| %d | %d | %s | %s | %s | %s | %s | %s |" % (
                    n, m, *[fmt_time(x.ns if x else None) for x in r], fmt_time(k.ns if k else None),
                    fmt_ratio(k, best) if k else "—", fmt_ratio(r[0], r[1])))
        out("")
        out("### Time per segment (median CPU time / n, ns)\n")
        out("| policy | m | " + " | ".join("n = %d" % n for n in sizes) + " | max/min | n=500 vs n=7 |")
        out("|---|---|" + "---|" * len(sizes) + "---|---|")
        for p in POLICIES + ["KDL"]:
            for m in TIP_M:
                vals = [get(rows, "KDL_HD", None, "chain", n, m) if p == "KDL" else get(rows, "HD", p, "chain", n, m)
                        for n in sizes]
                per = [v.ns / n if v else None for v, n in zip(vals, sizes)]
                good = [x for x in per if x]
                if not good:
                    continue
                out("| %s | %d | %s | %.2f | %+.0f %% |" % (
                    p, m, " | ".join("%.0f" % x if x else "—" for x in per), max(good) / min(good),
                    100 * (per[-1] / per[0] - 1) if per[0] and per[-1] else float("nan")))
        out("")
        out("### Classical algorithms on the generated chains (median CPU time per call)\n")
        out("| n | FK | RNEA | CRBA | ABA | KDL IdSolver_RNE | KDL FdSolver_RNE | KDL ID/RNEA | KDL FD/ABA |")
        out("|---|---|---|---|---|---|---|---|---|")
        for n in sizes:
            v = {f: get(rows, f, None, "chain", n, 0) for f in ("FK", "RNEA", "CRBA", "ABA", "KDL_ID_RNE", "KDL_FD_RNE")}
            out("| %d | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                n, *[fmt_time(v[f].ns if v[f] else None) for f in ("FK", "RNEA", "CRBA", "ABA", "KDL_ID_RNE", "KDL_FD_RNE")],
                fmt_ratio(v["KDL_ID_RNE"], v["RNEA"]), fmt_ratio(v["KDL_FD_RNE"], v["ABA"])))
        out("")
    cases = sorted({(k[3], k[4]) for k in rows if k[0] == "HD" and k[2] == "spread"})
    if cases:
        out("### Constraints spread over intermediate links (revolute chains, median CPU time per call)\n")
        out("| n | m | Svd | LdltRankOne | Rrqr | Svd/LdltRankOne | rank |")
        out("|---|---|---|---|---|---|---|")
        for n, m in cases:
            r = [get(rows, "HD", p, "spread", n, m) for p in POLICIES]
            out("| %d | %d | %s | %s | %s | %s | %s |" % (n, m, *[fmt_time(x.ns if x else None) for x in r],
                                                          fmt_ratio(r[0], r[1]), r[0].rank if r[0] else "—"))
        out("")
    for path, ctx in context.items():
        extra = {k: v for k, v in ctx.items() if k.startswith(("kdl_check", "task"))}
        if extra:
            out("Set-up checks in %s:\n" % os.path.basename(path))
            for k in sorted(extra):
                out("- %s: %s" % (k, extra[k]))
            out("")
        load = ctx.get("load_avg")
        if load:
            out("Load average at the start of %s: %s\n" % (os.path.basename(path), ", ".join("%.2f" % x for x in load)))
    return "\n".join(lines)


def merge(out_path, paths):
    """Several runs of one program (rounds of run_benchmarks.sh) as one file: every repetition kept, and
    a median aggregate per row over all of them (what load() then reads)."""
    merged, times = None, {}
    for path in paths:
        data = read_run(path)
        if merged is None:
            merged = {"context": data.get("context", {}), "benchmarks": []}
        for entry in data["benchmarks"]:
            if entry.get("run_type") == "aggregate" or entry.get("error_occurred"):
                continue
            merged["benchmarks"].append(entry)
            times.setdefault(entry.get("run_name", entry["name"]), []).append(entry)
    for name, entries in times.items():
        ordered = sorted(entries, key=lambda e: e["cpu_time"])
        median = dict(ordered[len(ordered) // 2])
        if len(ordered) % 2 == 0:  # the mean of the two middle ones, as Google Benchmark's median
            for field in ("cpu_time", "real_time"):
                median[field] = 0.5 * (ordered[len(ordered) // 2 - 1][field] + ordered[len(ordered) // 2][field])
        median.update(run_type="aggregate", aggregate_name="median", name=name + "_median", run_name=name)
        merged["benchmarks"].append(median)
    with open(out_path, "w") as f:
        json.dump(merged, f)


def builds_table(specs):
    """The same rows in several builds (label=kuka.json), and each build's time / the first build's."""
    builds = []
    for spec in specs:
        label, path = spec.split("=", 1)
        builds.append((label, load([path])[0]))
    picks = [("HD", p, robot, m) for robot in ("kuka_regular", "kuka_trajectory") for m in (0, 6)
             for p in ("Svd", "SvdWarm", "LdltRankOne", "Rrqr", "Svd6", "Svd6Warm", "LdltRankOne6", "Rrqr6")
             if not (m == 0 and p != "LdltRankOne")]
    picks += [("KDL_HD", None, robot, m) for robot in ("kuka_regular", "kuka_trajectory") for m in (0, 6)]
    picks += [(f, None, "kuka_regular", 0) for f in ("ABA", "RNEA", "KDL_FD_RNE", "KDL_ID_RNE")]
    ref = builds[0][0]
    lines = ["| row | " + " | ".join(label for label, _ in builds) + " | " +
             " | ".join("%s / %s" % (label, ref) for label, _ in builds[1:]) + " |",
             "|---|" + "---|" * (2 * len(builds) - 1)]
    for family, impl, robot, m in picks:
        vals = [get(rows, family, impl, robot, None, m) for _, rows in builds]
        if not any(vals):
            continue
        name = "%s %s, %s, m = %d" % (family, impl or "", robot.replace("kuka_", ""), m)
        lines.append("| %s | %s | %s |" % (name.replace("  ", " "), " | ".join(fmt_time(v.ns if v else None) for v in vals),
                                           " | ".join("%.2f" % (v.ns / vals[0].ns) if v and vals[0] else "—" for v in vals[1:])))
    lines.append("")
    lines.append("Speed-up over KDL within each build (KDL / ours, m = 6):\n")
    lines.append("| pool | policy | " + " | ".join(label for label, _ in builds) + " |")
    lines.append("|---|---|" + "---|" * len(builds))
    for robot in ("kuka_regular", "kuka_trajectory"):
        for p in ("Svd", "SvdWarm", "LdltRankOne", "Rrqr"):
            cells = []
            for _, rows in builds:
                ours, kdl = get(rows, "HD", p, robot, None, 6), get(rows, "KDL_HD", None, robot, None, 6)
                cells.append(fmt_ratio(kdl, ours) if ours and kdl else "—")
            lines.append("| %s | %s | %s |" % (robot.replace("kuka_", ""), p, " | ".join(cells)))
    return "\n".join(lines)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("json", nargs="*", help="Google Benchmark JSON files (--benchmark_out_format=json)")
    parser.add_argument("--out", default="docs/figures", help="directory for the PNG files")
    parser.add_argument("--tables", help="also write the Markdown tables to this file")
    parser.add_argument("--merge", metavar="OUT", help="merge the JSON files (rounds of one build) into OUT and stop")
    parser.add_argument("--builds", nargs="+", metavar="LABEL=JSON", help="print the table comparing builds and stop")
    args = parser.parse_args(argv)
    if args.merge:
        if not args.json:  # (it wrote null into OUT)
            parser.error("--merge OUT needs the JSON files to merge")
        merge(args.merge, args.json)
        return 0
    if args.builds:
        for spec in args.builds:
            if "=" not in spec:
                parser.error("--builds: expected LABEL=JSON, got '%s'" % spec)
        print(builds_table(args.builds))
        return 0
    if not args.json:
        parser.error("no JSON files given")
    if plt is None:
        sys.exit("plot_benchmarks.py: the figures need matplotlib (Debian: python3-matplotlib)")
    rows, context = load(args.json)
    os.makedirs(args.out, exist_ok=True)
    written = []
    plot_time_vs_n(rows, args.out, written)
    plot_per_segment(rows, args.out, written)
    plot_time_vs_m(rows, args.out, written)
    plot_speedup_kuka(rows, args.out, written)
    plot_speedup_chains(rows, args.out, written)
    plot_spread(rows, args.out, written)
    plot_floating(rows, args.out, written)
    text = tables(rows, context)
    if args.tables:
        with open(args.tables, "w") as f:
            f.write(text + "\n")
    print(text)
    for path in written:
        print("wrote", path, file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
