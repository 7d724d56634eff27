#!/usr/bin/python3
"""Evaluates a recorded step stream: success rate, returns, episodes and student/teacher agreement.

  scripts/eval_bag.py runs/ros_tiger_door_tgrl/steps.bag [--json]

Reads <ns>/step_result, <ns>/command and <ns>/teacher/action of every namespace in the bag (the
sim's step-id protocol, see msg/). An episode counts when the bag holds its first step (step 0)
and its last one (terminated or truncated). Agreement: discrete actions, the fraction of commands
equal to the argmax of the teacher's distribution for the same step id; Box actions, the mean
|action - teacher mean|. Uses the rosbag Python API only (no ROS master needed).
"""
import argparse
import json
import math
import sys
from collections import defaultdict

import rosbag


def split(topic):
    for suffix in ("/step_result", "/command", "/teacher/action"):
        if topic.endswith(suffix):
            return topic[: -len(suffix)] or "/", suffix[1:]
    return None, None


def evaluate(path):
    results = defaultdict(dict)   # ns -> step_id -> StepResult
    commands = defaultdict(dict)  # ns -> step_id -> action list
    labels = defaultdict(dict)    # ns -> step_id -> ActionDistribution
    with rosbag.Bag(path) as bag:
        for topic, msg, _ in bag.read_messages():
            ns, kind = split(topic)
            if ns is None:
                continue
            if kind == "step_result":
                results[ns][msg.step_id] = msg
            elif kind == "command":
                commands[ns][msg.step_id] = list(msg.action)
            else:
                labels[ns][msg.step_id] = msg
    out = {"bag": path, "namespaces": {}}
    all_eps, all_agree = [], []
    for ns in sorted(set(results) | set(commands)):
        eps, cur = [], None
        for sid in sorted(results[ns]):
            r = results[ns][sid]
            if r.step == 0:
                cur = {"return": 0.0, "length": 0, "success": False, "episode": r.episode}
            if cur is None or r.episode != cur["episode"]:
                cur = None  # the bag missed this episode's start
                continue
            cur["return"] += r.reward
            cur["length"] += 1
            if r.terminated or r.truncated:
                cur["success"] = bool(r.success)
                eps.append(cur)
                cur = None
        agree = []
        for sid, a in commands[ns].items():
            lab = labels[ns].get(sid)
            if lab is None or sid not in results[ns]:
                continue  # only executed, labelled steps
            if len(lab.probs):
                best = max(range(len(lab.probs)), key=lambda i: lab.probs[i])
                agree.append(1.0 if int(round(a[0])) == best else 0.0)
            elif len(lab.mean) == len(a) and a:
                agree.append(sum(abs(x - m) for x, m in zip(a, lab.mean)) / len(a))
        discrete = any(len(l.probs) for l in labels[ns].values())
        out["namespaces"][ns] = summary(eps, agree, discrete)
        all_eps += eps
        all_agree += agree
    discrete = all(v["agreement_kind"] != "mean_abs_error" for v in out["namespaces"].values())
    out.update(summary(all_eps, all_agree, discrete))
    return out


def summary(eps, agree, discrete):
    n = len(eps)
    return {
        "episodes": n,
        "success_rate": sum(e["success"] for e in eps) / n if n else float("nan"),
        "mean_return": sum(e["return"] for e in eps) / n if n else float("nan"),
        "mean_length": sum(e["length"] for e in eps) / n if n else float("nan"),
        "agreement": sum(agree) / len(agree) if agree else float("nan"),
        "agreement_kind": "argmax_match" if discrete else "mean_abs_error",
        "labelled_steps": len(agree),
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("bag")
    ap.add_argument("--json", action="store_true", help="print one JSON object")
    args = ap.parse_args()
    try:
        r = evaluate(args.bag)
    except (OSError, rosbag.ROSBagException) as e:
        print("eval_bag.py: cannot read %s: %s" % (args.bag, e), file=sys.stderr)
        return 1
    if args.json:
        print(json.dumps(r, sort_keys=True))
        return 0
    for ns, s in sorted(r["namespaces"].items()):
        print("%-10s episodes %d  success %.3f  mean return %.3f  mean length %.1f  agreement %.3f (%s, %d steps)" % (
            ns, s["episodes"], s["success_rate"], s["mean_return"], s["mean_length"], s["agreement"],
            s["agreement_kind"], s["labelled_steps"]))
    print("all        episodes %d  success %.3f  mean return %.3f  agreement %.3f" % (
        r["episodes"], r["success_rate"], r["mean_return"], r["agreement"]))
    return 0 if r["episodes"] > 0 or not math.isnan(r["agreement"]) else 1


if __name__ == "__main__":
    sys.exit(main())
