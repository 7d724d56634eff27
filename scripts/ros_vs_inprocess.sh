#!/usr/bin/env bash
# Env steps/s of collection through the ROS graph (lockstep: sim_node + teacher_node + learner_node
# via train.launch) vs in-process (tgrl_train), same config, no gradient updates, so the number is
# the environment + acting + labelling rate. Also checks the two runs collected the same episodes
# (identical metrics.csv apart from wall-clock columns).
#   scripts/ros_vs_inprocess.sh [CONFIG] [STEPS] [extra key=value overrides...]
# TGRL_SIMS=N (default 1): N sim namespaces vs in-process train.collectors=N.
# TGRL_DEFER=false: the learner waits for each step's teacher label (default true: labels are
# collected at the end of each episode, the teacher off the critical path).
# Needs the catkin workspace (scripts/build.sh). Prints one line per way and the ratio.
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
"$ROOT/.ws/devel/lib/tgrl/tgrl_train" --config "$CONFIG" --out "$OUT/inproc" $OV > "$OUT/inproc.log" 2>&1
# roslaunch starts its own master on a private port (not disturbing any running ROS graph).
ROS_MASTER_URI=http://localhost:${TGRL_ROS_PORT:-11399} roslaunch tgrl train.launch config:="$CONFIG" \
  out:="$OUT/ros" overrides:="$OV" num_sims:="$SIMS" defer_labels:="${TGRL_DEFER:-true}" > "$OUT/ros.log" 2>&1
python3 - "$OUT" <<'PY'
import csv, json, sys
out = sys.argv[1]
r = {}
for way in ("inproc", "ros"):
    js = json.load(open("%s/%s/final_eval.json" % (out, way)))
    r[way] = js["env_steps"] / js["wall_s"]
    print("%-7s env steps %d in %.2f s: %.0f env steps/s" % (way, js["env_steps"], js["wall_s"], r[way]))
print("ratio ros / in-process: %.3f" % (r["ros"] / r["inproc"]))
def rows(way):
    with open("%s/%s/metrics.csv" % (out, way)) as f:
        return [{k: v for k, v in row.items() if k not in ("wall_s", "updates_per_s")} for row in csv.DictReader(f)]
print("same episodes (metrics.csv without wall columns):", rows("inproc") == rows("ros"))
PY
echo "outputs in $OUT"
