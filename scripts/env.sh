# Sourced by every script: ROS tools need Debian's /usr/bin/python3, not a pyenv
# python earlier on PATH, and the workspace location is shared by all of them.
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$PATH
LANDING_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
# SANITIZE=1 (make test SANITIZE=1): an AddressSanitizer + UBSan build in a second
# workspace over the same sources (catkin_ws_sanitize/src -> ../src), so that the
# normal build in catkin_ws is untouched; scripts/build and scripts/test read it too.
# The choice follows SANITIZE each time this file is sourced: a shell that sourced it
# once (exporting LANDING_WS) and then runs `make test SANITIZE=1` must not build the
# sanitizers into catkin_ws. A LANDING_WS of the user's own is kept as it is.
SANITIZE=${SANITIZE:-0}
landing_default_ws=$LANDING_ROOT/catkin_ws
landing_sanitize_ws=$LANDING_ROOT/catkin_ws_sanitize
if [ -z "${LANDING_WS:-}" ] || [ "$LANDING_WS" = "$landing_default_ws" ] ||
  [ "$LANDING_WS" = "$landing_sanitize_ws" ]; then
  if [ "$SANITIZE" = 1 ]; then
    LANDING_WS=$landing_sanitize_ws
    mkdir -p "$LANDING_WS"
    [ -e "$LANDING_WS/src" ] || ln -s ../src "$LANDING_WS/src"
    [ -f "$LANDING_WS/.catkin_workspace" ] || cp "$landing_default_ws/.catkin_workspace" "$LANDING_WS/"
  else
    LANDING_WS=$landing_default_ws
  fi
  # ROS_HOME follows the workspace it was derived from (see below).
  case "${ROS_HOME:-}" in "$landing_default_ws"/* | "$landing_sanitize_ws"/*) unset ROS_HOME ROS_LOG_DIR ;; esac
fi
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
