# Sourced by every script: ROS tools need Debian's /usr/bin/python3, not a pyenv
# python earlier on PATH, and the workspace location is shared by all of them.
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$PATH
LANDING_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
LANDING_WS=${LANDING_WS:-$LANDING_ROOT/catkin_ws}
export LANDING_ROOT LANDING_WS
export ROS_HOME=${ROS_HOME:-$LANDING_WS/logs/ros}
export ROS_LOG_DIR=${ROS_LOG_DIR:-$ROS_HOME/log}
mkdir -p "$LANDING_WS/logs"  # scripts write their logs here

# Source the built workspace if there is one (quietly: scripts that need it check).
landing_source_ws() {
  if [ ! -f "$LANDING_WS/devel/setup.bash" ]; then
    echo "error: $LANDING_WS/devel/setup.bash not found; run 'make build' first" >&2
    return 1
  fi
  # shellcheck disable=SC1091
  set +u; source "$LANDING_WS/devel/setup.bash"; set -u
}
