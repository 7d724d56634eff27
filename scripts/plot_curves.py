#!/usr/bin/python3
"""Learning curves of tgrl runs: success rate and teacher coefficient c against env steps.

    scripts/plot_curves.py --out fig.png [--title T] RUN_GLOB:LABEL [RUN_GLOB:LABEL ...]
    scripts/plot_curves.py --out td.png --title "Tiger Door" "runs/td_tgrl_s*":TGRL "runs/td_tsl_s*":TSL

Needs Debian python3 with python3-matplotlib: the shebang is /usr/bin/python3, and another python3
without matplotlib (pyenv, venv) re-runs the script with /usr/bin/python3.

Each run directory holds a metrics.csv whose header includes env_steps, eval_success and coef
(as written by tgrl_train). For every label, the runs matching its glob are interpolated on a
common env-step grid; the line is their mean and the shaded band spans their min..max. Runs of
different lengths are handled: at each grid point only the runs that reached it are averaged,
and the grid ends where the longest run ends (--common: the span that all runs cover, so that
every point averages all runs; --hold-last: runs that stopped early at their target keep their
last value, so the mean does not only follow the runs still training).
"""
import argparse
import csv
import glob
import math
import os
import sys

try:
    import matplotlib
except ImportError:
    # e.g. `python3 scripts/plot_curves.py` with a pyenv/venv python3 first on PATH: re-run with
    # Debian's, which has python3-matplotlib (scripts/install_deps.sh)
    if os.path.realpath(sys.executable) != os.path.realpath("/usr/bin/python3") and \
            os.access("/usr/bin/python3", os.X_OK):
        os.execv("/usr/bin/python3", ["/usr/bin/python3", os.path.abspath(__file__)] + sys.argv[1:])
    raise

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

PANELS = (("eval_success", "success rate"), ("coef", "coefficient c"))
X = "env_steps"


def parse_spec(spec):
    """'GLOB:LABEL' -> (glob, label); the label is after the last ':' (globs rarely hold one)."""
    if ":" not in spec:
        return spec, os.path.basename(spec.rstrip("/*")) or spec
    pattern, label = spec.rsplit(":", 1)
    if not pattern or not label:
        raise ValueError(f"bad RUN_GLOB:LABEL '{spec}'")
    return pattern, label


def read_run(path):
    """metrics.csv -> {column: np.array} for env_steps and the panel columns, sorted by steps,
    rows with a non-numeric / NaN value in a column dropped for that column only."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        return None
    header = rows[0].keys()
    if X not in header:
        raise ValueError(f"{path}: no '{X}' column (header: {', '.join(header)})")

    def num(v):
        try:
            x = float(v)
        except (TypeError, ValueError):
            return math.nan
        return x

    steps = np.array([num(r.get(X)) for r in rows])
    out = {}
    for col, _ in PANELS:
        if col not in header:
            print(f"warning: {path}: no '{col}' column", file=sys.stderr)
            continue
        y = np.array([num(r.get(col)) for r in rows])
        ok = np.isfinite(steps) & np.isfinite(y)
        if not ok.any():
            continue
        s, v = steps[ok], y[ok]
        order = np.argsort(s, kind="stable")
        s, v = s[order], v[order]
        # duplicate step values (e.g. a resumed run re-logging a row): keep the last one
        keep = np.append(s[1:] != s[:-1], True)
        out[col] = (s[keep], v[keep])
    return out


def aggregate(runs, col, npts, common=False, hold_last=False):
    """Mean/min/max of the runs' `col` on a common grid; runs count only within their own range
    (hold_last: a run that ended early, e.g. stopped at its target, keeps its last value)."""
    series = [r[col] for r in runs if col in r]
    if not series:
        return None
    lo = (max if common else min)(s[0] for s, _ in series)
    hi = (min if common else max)(s[-1] for s, _ in series)
    if hi < lo:  # --common with runs that share no env-step span
        print(f"warning: {col}: the runs share no common env-step span", file=sys.stderr)
        return None
    grid = np.linspace(lo, hi, npts) if hi > lo else np.array([lo])
    vals = np.full((len(series), grid.size), np.nan)
    for i, (s, v) in enumerate(series):
        inside = (grid >= s[0]) & (grid <= s[-1])
        vals[i, inside] = np.interp(grid[inside], s, v) if s.size > 1 else v[0]
        if hold_last:
            vals[i, grid > s[-1]] = v[-1]
    have = np.isfinite(vals).any(axis=0)
    grid, vals = grid[have], vals[:, have]
    with np.errstate(all="ignore"):
        mean = np.nanmean(vals, axis=0)
    return grid, mean, np.nanmin(vals, axis=0), np.nanmax(vals, axis=0), len(series)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+", metavar="RUN_GLOB:LABEL",
                    help="glob of run directories (each with metrics.csv) and its legend label")
    ap.add_argument("--out", required=True, help="output image (png, pdf, svg)")
    ap.add_argument("--title", default="", help="figure title")
    ap.add_argument("--points", type=int, default=200, help="common env-step grid size")
    ap.add_argument("--dpi", type=int, default=150)
    ap.add_argument("--common", action="store_true",
                    help="plot each label only over the env-step span all its runs cover")
    ap.add_argument("--hold-last", action="store_true",
                    help="a run that ended early (train.stop_at_target) keeps its last value up "
                         "to the longest run's end, instead of dropping out of the mean")
    args = ap.parse_args(argv)

    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    plotted = 0
    for spec in args.runs:
        try:
            pattern, label = parse_spec(spec)
        except ValueError as e:
            ap.error(str(e))
        dirs = sorted(d for d in glob.glob(pattern) if os.path.isfile(os.path.join(d, "metrics.csv")))
        runs = []
        for d in dirs:
            try:
                r = read_run(os.path.join(d, "metrics.csv"))
            except (OSError, ValueError) as e:
                print(f"warning: skipping {d}: {e}", file=sys.stderr)
                continue
            if r:
                runs.append(r)
        if not runs:
            print(f"warning: '{pattern}' ({label}) matched no run with a readable metrics.csv",
                  file=sys.stderr)
            continue
        color, drew = None, False
        for ax, (col, _) in zip(axes, PANELS):
            agg = aggregate(runs, col, args.points, args.common, args.hold_last)
            if agg is None:
                continue
            grid, mean, lo, hi, n = agg
            (line,) = ax.plot(grid, mean, label=f"{label} (n={n})", color=color, lw=1.8)
            color, drew = line.get_color(), True
            if n > 1:
                ax.fill_between(grid, lo, hi, color=color, alpha=0.2, lw=0)
        if not drew:
            continue
        plotted += 1
        print(f"{label}: {len(runs)} run(s) from '{pattern}'")

    if plotted == 0:
        print("error: nothing to plot", file=sys.stderr)
        return 1
    for ax, (col, name) in zip(axes, PANELS):
        ax.set_xlabel("env steps")
        ax.set_ylabel(name)
        ax.grid(alpha=0.3)
        if ax.lines:
            ax.legend(loc="best", fontsize=9)
    axes[0].set_ylim(-0.02, 1.02)
    axes[0].set_title("success rate")
    axes[1].set_title("coefficient c")
    if args.title:
        fig.suptitle(args.title)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    fig.savefig(args.out, dpi=args.dpi)
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
