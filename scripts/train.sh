#!/usr/bin/env bash
# Main job: installs the dependencies, builds the catkin workspace and trains TGRL on Tiger Door:
#   rosrun tgrl tgrl_train --config config/tiger_door/tgrl.yaml --out runs/tiger_door_tgrl
# then prints runs/tiger_door_tgrl/final_eval.json. Extra arguments go to tgrl_train
# (e.g. --seed 1, --resume, train.env_steps=2000). TGRL_SKIP_DEPS=1 skips install_deps.sh;
# TGRL_OUT overrides the output folder.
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
OUT=${TGRL_OUT:-runs/tiger_door_tgrl}
mkdir -p runs
t0=$(date +%s)
# rosrun looks for the executable in the devel space and, with `find -L`, below the package
# directory, i.e. the whole repo through .ws/src/tgrl: it warns about the .ws/src/tgrl loop
# (filtered out below) and, if another build folder (other than build/ and .ws/) also holds a
# tgrl_train, asks interactively which one to run. Then run the devel-space binary directly.
others=$(find "$ROOT" -path "$ROOT/.ws" -prune -o -path "$ROOT/build" -prune -o \
  -name tgrl_train -type f -perm /111 -print 2>/dev/null || true)
if [[ -n $others ]]; then
  echo "[train.sh] warning: other tgrl_train builds would make rosrun ambiguous:" $others >&2
  echo "[train.sh] running $ROOT/.ws/devel/lib/tgrl/tgrl_train (what rosrun tgrl tgrl_train picks)" >&2
  "$ROOT/.ws/devel/lib/tgrl/tgrl_train" --config config/tiger_door/tgrl.yaml --out "$OUT" "$@"
else
  rosrun tgrl tgrl_train --config config/tiger_door/tgrl.yaml --out "$OUT" "$@" </dev/null \
    2> >(grep --line-buffered -v 'File system loop detected' >&2)
fi
echo "[train.sh] training took $(( $(date +%s) - t0 )) s; $OUT/final_eval.json:"
cat "$OUT/final_eval.json"
echo
