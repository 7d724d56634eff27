#!/usr/bin/python3
"""Which failed episodes of a `tgrl_eval --csv` file are loops, and of what kind.

  scripts/episode_loops.py lava_final.csv [--outcome time_limit] [--min-steps 60] [--max-period 75]

An episode loops when its action sequence, from some step s on to its end, repeats with a period
p for at least max(3 p, --min-steps) steps; the smallest such p is reported with its s. Prints one
line per selected episode (index, seed, period, start) and a summary: how many loop, by period.
A deterministic policy that repeats a cycle of actions has come back to a pose (and a recurrent
state) it was in before and will not leave it; the time-outs of a greedy gridworld policy are
usually such cycles.
"""
import argparse
import collections
import csv
import sys


def loop(actions, min_steps, max_period):
    """(period, start) of the shortest repeating tail, or None."""
    n = len(actions)
    for p in range(1, max_period + 1):
        s = n - p
        while s > 0 and actions[s - 1] == actions[s - 1 + p]:
            s -= 1
        if n - s >= max(3 * p, min_steps):
            return p, s
    return None


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("csv", help="per-episode CSV written by tgrl_eval --csv (discrete actions)")
    ap.add_argument("--outcome", default="time_limit", help="episodes with this outcome ('all': every one)")
    ap.add_argument("--min-steps", type=int, default=60, help="shortest repeating tail that counts")
    ap.add_argument("--max-period", type=int, default=75, help="longest period looked for")
    a = ap.parse_args()
    try:
        with open(a.csv) as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        sys.exit(f"episode_loops: {e}")
    if rows and "actions" not in rows[0]:
        sys.exit(f"episode_loops: {a.csv}: no 'actions' column (not written by tgrl_eval --csv?)")
    sel = [r for r in rows if a.outcome == "all" or r["outcome"] == a.outcome]
    periods = collections.Counter()
    for r in sel:
        acts = r["actions"].split() if " " in r["actions"] else list(r["actions"])
        if not acts:
            sys.exit(f"episode_loops: {a.csv}: episode {r['episode']} has no actions (Box actions are not listed)")
        lp = loop(acts, a.min_steps, a.max_period)
        periods[lp[0] if lp else None] += 1
        print(f"episode {r['episode']} seed {r['seed']} {r['outcome']} length {r['length']}: "
              + (f"period {lp[0]} from step {lp[1]}" if lp else "no loop"))
    looped = sum(v for k, v in periods.items() if k is not None)
    by = ", ".join(f"{v} x {k}" for k, v in sorted((k, v) for k, v in periods.items() if k is not None))
    print(f"{len(sel)} episodes ({a.outcome}), {looped} loop" + (f" (period: {by})" if by else ""))


if __name__ == "__main__":
    main()
