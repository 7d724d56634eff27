#!/usr/bin/env bash
# Builds tgrl.
#   scripts/build.sh                      catkin workspace in <repo>/.ws (src/tgrl -> repo root),
#                                         `catkin_make -DCMAKE_BUILD_TYPE=Release -j2`; afterwards
#                                         `source .ws/devel/setup.bash; rosrun tgrl tgrl_train ...`
#   TGRL_WITH_ROS=OFF scripts/build.sh    plain CMake build in <repo>/build (no catkin, no ROS)
# Environment: TGRL_JOBS (default 2), TGRL_BUILD_DIR (plain build only, default <repo>/build),
# extra arguments are passed to catkin_make / cmake (e.g. -DTGRL_BUILD_TESTS=OFF).
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd -P)
cd "$ROOT"
# Debian's python3 (with catkin_pkg, rospkg, genmsg) must win over pyenv and venvs.
export PATH=/usr/bin:/bin:$PATH
unset PYTHONHOME PYTHONPATH VIRTUAL_ENV PYENV_VERSION
JOBS=${TGRL_JOBS:-2}
WITH_ROS=${TGRL_WITH_ROS:-ON}
start=$(date +%s)

case "${WITH_ROS^^}" in
  OFF|0|FALSE|NO)
    BUILD_DIR=${TGRL_BUILD_DIR:-$ROOT/build}
    echo "[build.sh] plain CMake build (TGRL_WITH_ROS=OFF) in $BUILD_DIR, -j$JOBS"
    cmake -S "$ROOT" -B "$BUILD_DIR" -DTGRL_WITH_ROS=OFF -DCMAKE_BUILD_TYPE=Release "$@"
    cmake --build "$BUILD_DIR" -j"$JOBS"
    ;;
  *)
    WS=$ROOT/.ws
    mkdir -p "$WS/src"
    # src/tgrl -> repo root (recreated if it points elsewhere, e.g. after moving the repo)
    if [[ ! -L $WS/src/tgrl || $(readlink "$WS/src/tgrl") != "$ROOT" ]]; then
      rm -rf "$WS/src/tgrl"
      ln -s "$ROOT" "$WS/src/tgrl"
    fi
    # A cache written for another source path (copied/moved repo) would make CMake refuse.
    if [[ -f $WS/build/CMakeCache.txt ]] &&
       ! grep -qx "CMAKE_HOME_DIRECTORY:INTERNAL=$WS/src" "$WS/build/CMakeCache.txt"; then
      echo "[build.sh] stale workspace cache for another path: wiping $WS/build and $WS/devel"
      rm -rf "$WS/build" "$WS/devel"
    fi
    # catkin writes the test environment (build/catkin_generated/env_cached.sh) at configure time
    # and puts only folders that already exist on PYTHONPATH; on a fresh workspace the generated
    # message modules' folder does not exist yet, so rostests could not `import tgrl.msg`.
    mkdir -p "$WS/devel/lib/python3/dist-packages"
    echo "[build.sh] catkin workspace $WS (src/tgrl -> $ROOT), -j$JOBS"
    catkin_make -C "$WS" -DCMAKE_BUILD_TYPE=Release -DTGRL_WITH_ROS=ON \
      -DPYTHON_EXECUTABLE=/usr/bin/python3 "$@" -j"$JOBS"
    for exe in tgrl_train tgrl_bench tgrl_render; do
      if [[ ! -x $WS/devel/lib/tgrl/$exe ]]; then
        echo "[build.sh] ERROR: $WS/devel/lib/tgrl/$exe missing (rosrun tgrl $exe would fail)" >&2
        exit 1
      fi
    done
    echo "[build.sh] done: source $WS/devel/setup.bash; rosrun tgrl tgrl_train --config ..."
    ;;
esac
echo "[build.sh] build time: $(( $(date +%s) - start )) s"
