#!/usr/bin/env bash
# Fails (exit 1, listing the offending lines) if tgrl_core/ or tgrl_envs/ include a ROS header.
# Usage: check_no_ros_includes.sh [REPO_ROOT]   (default: the parent of this script's folder)
set -uo pipefail
ROOT=${1:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)}
dirs=()
for d in tgrl_core tgrl_envs; do
  [[ -d $ROOT/$d ]] && dirs+=("$ROOT/$d")
done
if ((${#dirs[@]} == 0)); then
  echo "check_no_ros_includes: neither $ROOT/tgrl_core nor $ROOT/tgrl_envs exists" >&2
  exit 2
fi
# #include <ros/...> or "ros/...", the ROS message / tf / bag packages, and this package's own
# generated messages (tgrl/*.h), in either form.
pkgs='ros|tf2_ros|tf2_msgs|tf|sensor_msgs|std_msgs|std_srvs|geometry_msgs|nav_msgs|rosbag|visualization_msgs|actionlib|actionlib_msgs|message_filters|image_transport|cv_bridge|rospy|roscpp|tgrl'
re="^[[:space:]]*#[[:space:]]*include[[:space:]]*[<\"]($pkgs)/"
offenders=$(grep -rnE --include='*.h' --include='*.hh' --include='*.hpp' --include='*.hxx' \
  --include='*.c' --include='*.cc' --include='*.cpp' --include='*.cxx' --include='*.ipp' \
  --include='*.inl' --include='*.tpp' "$re" "${dirs[@]}")
gs=$?
if ((gs == 0)); then
  echo "ROS headers included in ROS-free code (tgrl_core/, tgrl_envs/):"
  echo "$offenders"
  exit 1
elif ((gs == 1)); then
  echo "OK: no ROS includes in ${dirs[*]}"
  exit 0
fi
echo "check_no_ros_includes: grep failed ($gs)" >&2
exit 2
