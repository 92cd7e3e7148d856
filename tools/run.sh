#!/usr/bin/env bash
# The README's run command: installs what is missing, builds, and averages the
# bundled pendulum data set (the paper's test case 4) by every method. With a
# display it then opens the desktop app on the same data.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/tools/install-deps.sh"
build=${BUILD_DIR:-$root/build}
# Only what this script runs: the tests are tools/test.sh's (the same build/,
# configured alike, so a later test.sh reuses every object built here).
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
targets=(rotavg)
known=$(cmake --build "$build" --target help)  # whole, not piped: grep -q would cut it short
for t in rotavg-dynamic rotavg-render rotavg-gui rotavg_python; do
  if grep -qx "\.\.\. $t" <<<"$known"; then targets+=("$t"); fi
done
cmake --build "$build" -j"$(nproc)" --target "${targets[@]}"
data="$root/resources/datasets/pendulum.csv"
"$build/app/rotavg" average "$data"
if [ -d "$build/python/rotavg" ]; then  # the Python module (README, "From Python")
  echo
  echo "From Python (PYTHONPATH=$build/python /usr/bin/python3):"
  PYTHONPATH="$build/python" /usr/bin/python3 -c 'import sys, rotavg; print(rotavg.average(sys.argv[1]))' "$data"
fi
if [ -x "$build/app/gui/rotavg-gui" ]; then
  if [ -n "${DISPLAY:-}" ]; then
    exec "$build/app/gui/rotavg-gui" "$data"
  else
    echo
    echo "No display: not opening rotavg-gui. For a figure without a display, run:"
    echo "  $build/app/rotavg render $data -o pendulum.png"
  fi
fi
