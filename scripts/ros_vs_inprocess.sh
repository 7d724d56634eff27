#!/usr/bin/env bash
# Env steps/s of collection through the ROS graph (lockstep: sim_node + teacher_node + learner_node
# via train.launch) vs in-process (tgrl_train), same config, no gradient updates, so the number is
# the environment + acting + labelling rate. Also checks the two runs collected the same episodes
# (identical metrics.csv apart from wall-clock columns).
#   scripts/ros_vs_inprocess.sh [CONFIG] [STEPS] [extra key=value overrides...]
# TGRL_SIMS=N (default 1): N sim namespaces vs in-process train.collectors=N.
# TGRL_REPEAT=N (default 1): N alternating pairs; prints the median ratio and the best-of ratio.
# TGRL_POLL=S: train.launch poll_wait, the learner's (default auto: 0.002 s for one sim, else 0).
# TGRL_DEFER=false: the learner waits for each step's teacher label (default true: labels are
# collected at the end of each episode, the teacher off the critical path).
# Needs the catkin workspace (scripts/build.sh). Prints one line per way and run, and the ratios.
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd -P)
export PATH=/usr/bin:/bin:$PATH
unset PYTHONHOME PYTHONPATH VIRTUAL_ENV PYENV_VERSION
set +u; source "$ROOT/.ws/devel/setup.bash"; set -u
CONFIG=$(realpath "${1:-$ROOT/config/tiger_door/tgrl.yaml}")  # nodes run in ~/.ros
STEPS=${2:-5000}
shift $(( $# > 2 ? 2 : $# ))
OUT=${TGRL_BENCH_OUT:-$(mktemp -d /tmp/tgrl_ros_bench.XXXXXX)}
SIMS=${TGRL_SIMS:-1}
OV="train.collectors=$SIMS train.env_steps=$STEPS train.updates_per_iter=0 train.eval_every=1000000 train.eval_episodes=1 train.final_eval_episodes=1 train.checkpoint_every=0 $*"
REPEAT=${TGRL_REPEAT:-1}
for ((i = 0; i < REPEAT; ++i)); do  # alternating, so the slow phases of a shared VM hit both ways
  "$ROOT/.ws/devel/lib/tgrl/tgrl_train" --config "$CONFIG" --out "$OUT/inproc_$i" $OV > "$OUT/inproc_$i.log" 2>&1
  # roslaunch starts its own master on a private port (not disturbing any running ROS graph).
  ROS_MASTER_URI=http://localhost:${TGRL_ROS_PORT:-11399} roslaunch tgrl train.launch config:="$CONFIG" \
    out:="$OUT/ros_$i" overrides:="$OV" num_sims:="$SIMS" defer_labels:="${TGRL_DEFER:-true}" \
    poll_wait:="${TGRL_POLL:-auto}" > "$OUT/ros_$i.log" 2>&1
done
python3 - "$OUT" "$REPEAT" <<'PY'
import csv, json, statistics, sys
out, n = sys.argv[1], int(sys.argv[2])
rate = {"inproc": [], "ros": []}
for i in range(n):
    for way in ("inproc", "ros"):
        js = json.load(open("%s/%s_%d/final_eval.json" % (out, way, i)))
        rate[way].append(js["env_steps"] / js["wall_s"])
        print("%-7s env steps %d in %.2f s: %.0f env steps/s" % (way, js["env_steps"], js["wall_s"], rate[way][-1]))
    print("ratio ros / in-process: %.3f" % (rate["ros"][-1] / rate["inproc"][-1]))
if n > 1:
    ratios = [r / p for r, p in zip(rate["ros"], rate["inproc"])]
    print("over %d pairs: median ratio %.3f (min %.3f, max %.3f); best of each way %.0f / %.0f = %.3f" % (
        n, statistics.median(ratios), min(ratios), max(ratios), max(rate["ros"]), max(rate["inproc"]),
        max(rate["ros"]) / max(rate["inproc"])))
def rows(d):
    with open("%s/%s/metrics.csv" % (out, d)) as f:
        return [{k: v for k, v in row.items() if k not in ("wall_s", "updates_per_s")} for row in csv.DictReader(f)]
ref = rows("inproc_0")
same = all(rows("ros_%d" % i) == ref and rows("inproc_%d" % i) == ref for i in range(n))
print("same episodes (metrics.csv without wall columns):", same)
PY
echo "outputs in $OUT"
