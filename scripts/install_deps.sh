#!/usr/bin/env bash
# Installs every Debian package this project needs (Debian 12, as root).
# Idempotent: packages already present are skipped by apt.
set -euo pipefail
if [[ $(id -u) -ne 0 ]]; then SUDO=sudo; else SUDO=; fi
export DEBIAN_FRONTEND=noninteractive
PKGS=(
  build-essential cmake pkg-config git
  # ROS 1 from Debian
  ros-core-dev catkin python3-catkin-pkg python3-rospkg
  libroscpp-dev python3-rospy python3-rostest librostest-dev librosbag-dev python3-rosbag rosbash
  python3-roslaunch python3-rostopic
  libtf2-ros-dev libtf2-geometry-msgs-dev ros-robot-state-publisher rviz
  libstd-msgs-dev libsensor-msgs-dev libgeometry-msgs-dev libvisualization-msgs-dev
  libstd-srvs-dev ros-message-generation ros-message-runtime
  python3-genmsg python3-gencpp python3-genpy
  # simulation and robot model
  libmujoco-dev libqhull-dev liburdfdom-dev liburdfdom-headers-dev
  # numerics and learning
  libeigen3-dev libtorch-dev libopenblas0-pthread
  # config, CLI, images
  libyaml-cpp-dev libcli11-dev libpng-dev
  # tests, benchmarks, plots, headless rendering
  libgtest-dev libgmock-dev googletest libbenchmark-dev python3-matplotlib python3-numpy python3-yaml xvfb
  python3-pil  # rviz_replay.test saves the Xvfb screen as PNG
  python3-geometry-msgs python3-sensor-msgs python3-visualization-msgs  # scripts/touch_markers.py, rostests
)
# On a fresh machine another apt (unattended-upgrades, cloud-init, a second copy of this script) may
# hold the locks for a while. install waits for the dpkg lock (DPkg::Lock::Timeout); update has no
# such option for the package lists lock, so it is retried while that lock is the reason, up to
# ~10 minutes. Any other failure stops the script at once.
for ((try = 1; ; try++)); do
  if out=$($SUDO apt-get update -qq 2>&1); then
    [[ -z $out ]] || echo "$out"
    break
  fi
  if ! grep -q "Could not get lock" <<<"$out" || ((try >= 120)); then
    echo "$out" >&2
    echo "[install_deps.sh] apt-get update failed" >&2
    exit 1
  fi
  ((try > 1)) || echo "[install_deps.sh] another apt holds the package lists lock; waiting for it" >&2
  sleep 5
done
# Only ask apt for what is not installed yet (fast re-runs).
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  $SUDO apt-get install -y -qq --no-install-recommends -o DPkg::Lock::Timeout=600 "${missing[@]}"
fi
