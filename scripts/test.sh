#!/usr/bin/env bash
# Installs the dependencies, builds the catkin workspace (scripts/build.sh) and runs every test
# with ctest in .ws/build. Exits non-zero on any failure and prints ctest's summary line.
# TGRL_SKIP_DEPS=1 skips scripts/install_deps.sh (it needs root/sudo and apt).
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd -P)
cd "$ROOT"
export PATH=/usr/bin:/bin:$PATH
t0=$(date +%s)
if [[ ${TGRL_SKIP_DEPS:-0} != 1 ]]; then
  bash scripts/install_deps.sh
fi
t1=$(date +%s)
bash scripts/build.sh
t2=$(date +%s)
# The rostests find the package through ROS_PACKAGE_PATH. catkin's build tree records only the
# variables that differed from the configuring shell, so a workspace configured from a shell that
# had already sourced devel/setup.bash would leave it out; source the setup file explicitly.
set +u
# shellcheck disable=SC1091
source "$ROOT/.ws/devel/setup.bash"
set -u
log=$(mktemp)
trap 'rm -f "$log"' EXIT
rc=0
(cd .ws/build && ctest --output-on-failure --no-tests=error) 2>&1 | tee "$log" || rc=$?
t3=$(date +%s)
echo "[test.sh] deps $((t1 - t0)) s, build $((t2 - t1)) s, ctest $((t3 - t2)) s"
summary=$(grep -E "tests passed|No tests were found" "$log" | tail -n1 || true)
echo "[test.sh] ${summary:-ctest printed no summary line}"
if ((rc != 0)); then
  echo "[test.sh] FAILED (ctest exit $rc)" >&2
  exit "$rc"
fi
