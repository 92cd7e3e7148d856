#!/usr/bin/env bash
# The README's test command: installs what is missing, builds everything and
# runs every test. Headless tests run with no DISPLAY at all; the GUI and the
# x11 render backend run under xvfb-run.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/tools/install-deps.sh"
"$root/tools/build.sh" "$@"
build=${BUILD_DIR:-$root/build}
cd "$build"
env -u DISPLAY -u WAYLAND_DISPLAY ctest --output-on-failure -j2 -LE 'gui|x11' --timeout 600
if ctest -N -L 'gui|x11' | grep -q 'Total Tests: [1-9]'; then
  xvfb-run -a -s "-screen 0 1920x1200x24" ctest --output-on-failure -L 'gui|x11' --timeout 600
fi
