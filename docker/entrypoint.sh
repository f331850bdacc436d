#!/usr/bin/env bash
# Sources the built workspace, then runs the given command (default: a shell).
set -e
source /opt/landing/catkin_ws/devel/setup.bash
exec "$@"
