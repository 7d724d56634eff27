#!/usr/bin/env bash
# Issue #2's acceptance runs on Tiger Door: TGRL (3 seeds; teachers 100/80/40%) and TSL (3 seeds),
# two runs at a time (one per core), then a summary table and the TGRL-vs-TSL curve.
#   scripts/reproduce_tiger_door.sh [OUT_DIR=results/tiger_door] [extra key=value overrides...]
# Resumable: a finished run (final_eval.json present) is skipped; an interrupted one resumes.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-results/tiger_door}
shift || true
bin=${TGRL_TRAIN:-.ws/devel/lib/tgrl/tgrl_train}  # TGRL_TRAIN picks another build
[[ -x $bin ]] || bin=build/tools/tgrl_train
[[ -x $bin ]] || { echo "build first: bash scripts/build.sh" >&2; exit 1; }
mkdir -p "$out"
jobs_file=$(mktemp)
for s in 0 1 2; do
  for p in 1.0 0.8 0.4; do
    name=tgrl_p${p/0./}_s$s; [[ $p == 1.0 ]] && name=tgrl_p100_s$s
    echo "$name config/tiger_door/tgrl.yaml $s teacher.success_rate=$p" >> "$jobs_file"
  done
done
for s in 0 1 2; do  # TSL last: it never reaches the target, so it always runs the whole budget
  echo "tsl_p100_s$s config/tiger_door/tsl.yaml $s teacher.success_rate=1.0" >> "$jobs_file"
done
run_one() {
  local name=$1 cfg=$2 seed=$3 ov=$4; shift 4
  [[ -f $out/$name/final_eval.json ]] && return 0
  "$bin" --config "$cfg" --seed "$seed" --out "$out/$name" --resume "$ov" "$@" > "$out/$name.log" 2>&1 \
    || { echo "FAILED: $name (see $out/$name.log)" >&2; return 1; }
  echo "done: $name $(grep -o '"success_rate": [0-9.]*' "$out/$name/final_eval.json")"
}
export -f run_one
export out bin
start=$(date +%s)
xargs -P 2 -L 1 bash -c 'run_one "$@" '"$*" _ < "$jobs_file"
rm -f "$jobs_file"
echo "wall: $(( $(date +%s) - start )) s"
/usr/bin/python3 - "$out" <<'PY'
import json, glob, os, sys, statistics as st
out = sys.argv[1]
rows = {}
for f in sorted(glob.glob(os.path.join(out, "*", "final_eval.json"))):
    name = os.path.basename(os.path.dirname(f))
    group = name.rsplit("_s", 1)[0]
    rows.setdefault(group, []).append(json.load(open(f)))
print("| run | seeds | final success (100 ep) per seed | mean | env steps to 95% per seed | wall s to 95% | pressed button |")
print("|---|---|---|---|---|---|---|")
for g, rs in rows.items():
    sr = [r["success_rate"] for r in rs]
    steps = [r["env_steps_to_target"] for r in rs]
    wall = [round(r["wall_s_to_target"]) for r in rs]
    pb = [r.get("pressed_button", float("nan")) for r in rs]
    print(f"| {g} | {len(rs)} | {', '.join(f'{x:.2f}' for x in sr)} | {st.mean(sr):.2f} | {', '.join(map(str, steps))} | {', '.join(map(str, wall))} | {', '.join(f'{x:.2f}' for x in pb)} |")
PY
/usr/bin/python3 scripts/plot_curves.py --hold-last --out "$out/tgrl_vs_tsl.png" --title "Tiger Door (oracle teacher)" \
  "$out/tgrl_p100_s*":TGRL "$out/tsl_p100_s*":TSL
