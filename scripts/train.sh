#!/usr/bin/env bash
# Main job: installs the dependencies, builds the catkin workspace and trains TGRL on Tiger Door
# through the ROS nodes:
#   roslaunch tgrl train.launch          (defaults: env tiger_door, algo tgrl, 1 sim, lockstep)
# then prints runs/ros_tiger_door_tgrl/final_eval.json. Extra arguments go to roslaunch
# (e.g. seed:=1 resume:=true in_process:=true overrides:="train.env_steps=2000").
# TGRL_SKIP_DEPS=1 skips install_deps.sh; TGRL_OUT overrides the output folder (absolute).
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd -P)
cd "$ROOT"
export PATH=/usr/bin:/bin:$PATH
if [[ ${TGRL_SKIP_DEPS:-0} != 1 ]]; then
  bash scripts/install_deps.sh
fi
bash scripts/build.sh
# catkin's setup scripts read unset variables
set +u
# shellcheck disable=SC1091
source "$ROOT/.ws/devel/setup.bash"
set -u
OUT=${TGRL_OUT:-$ROOT/runs/ros_tiger_door_tgrl}
mkdir -p "$(dirname "$OUT")"
t0=$(date +%s)
# The ROS graph with train.launch's defaults: sim_node + teacher_node + learner_node in lockstep on
# Tiger Door with config/tiger_door/tgrl.yaml (it stops at 95% evaluation success). roslaunch
# starts a master if none runs and exits when the learner finishes (required="true").
roslaunch tgrl train.launch out:="$OUT" "$@" </dev/null
echo "[train.sh] training took $(( $(date +%s) - t0 )) s; $OUT/final_eval.json:"
cat "$OUT/final_eval.json"
echo
