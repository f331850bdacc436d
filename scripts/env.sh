# Sourced by every script: ROS tools need Debian's /usr/bin/python3, not a pyenv
# python earlier on PATH, and the workspace location is shared by all of them.
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$PATH
LANDING_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
# SANITIZE=1 (make test SANITIZE=1): an AddressSanitizer + UBSan build in a second
# workspace over the same sources (catkin_ws_sanitize/src -> ../src), so that the
# normal build in catkin_ws is untouched; scripts/build and scripts/test read it too.
SANITIZE=${SANITIZE:-0}
if [ "$SANITIZE" = 1 ] && [ -z "${LANDING_WS:-}" ]; then
  LANDING_WS=$LANDING_ROOT/catkin_ws_sanitize
  mkdir -p "$LANDING_WS"
  [ -e "$LANDING_WS/src" ] || ln -s ../src "$LANDING_WS/src"
  [ -f "$LANDING_WS/.catkin_workspace" ] || cp "$LANDING_ROOT/catkin_ws/.catkin_workspace" "$LANDING_WS/"
fi
LANDING_WS=${LANDING_WS:-$LANDING_ROOT/catkin_ws}
export LANDING_ROOT LANDING_WS SANITIZE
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
