#!/bin/sh
# Re-renders the snapshot baselines tests/baselines/*.png through OSMesa at
# the fixed test size (640x480, no multisampling). Look at every image before
# committing it. Usage: tools/refresh-baselines.sh [BUILD_DIR] (default build).
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release
fi
cmake --build "$build" -j2 --target rotavg_render_tests
# No display: the baselines come from the headless path the tests use.
env -u DISPLAY ROTAVG_UPDATE_BASELINES=1 "$build/tests/render/rotavg_render_tests" \
  --gtest_filter='Baselines/*'
# The Mesa they come from: with it, the snapshot tests demand identical pixels.
dpkg-query -W -f='${Version}\n' libosmesa6 >"$root/tests/baselines/MESA_VERSION"
echo "Baselines written to $root/tests/baselines; review them, then run the tests."
