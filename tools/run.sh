#!/usr/bin/env bash
# The README's run command: installs what is missing, builds, and averages the
# bundled pendulum data set (the paper's test case 4) by every method. With a
# display it then opens the desktop app on the same data.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/tools/install-deps.sh"
"$root/tools/build.sh"
build=${BUILD_DIR:-$root/build}
data="$root/resources/datasets/pendulum.csv"
"$build/app/rotavg" average "$data"
if [ -x "$build/app/gui/rotavg-gui" ]; then
  if [ -n "${DISPLAY:-}" ]; then
    exec "$build/app/gui/rotavg-gui" "$data"
  else
    echo
    echo "No display: not opening rotavg-gui. For a figure without a display, run:"
    echo "  $build/app/rotavg render $data -o pendulum.png"
  fi
fi
