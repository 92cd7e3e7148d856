#!/usr/bin/env bash
# The CI job of a project that uses rotavg (README, "Use rotavg in CI"): render
# the pendulum figure headless and check it against a committed reference
# image, and check its averages against a committed `average --json` output.
# Both checks run; the job fails (exit 1) on any difference, 2 on bad input,
# and leaves the figure, its difference image and the results in OUT_DIR.
#
#   tools/ci-example.sh [ROTAVG [OUT_DIR]]            check
#   tools/ci-example.sh --refresh [ROTAVG]            rewrite examples/ci/ from ROTAVG
#
# ROTAVG defaults to build/app/rotavg, OUT_DIR to build/ci-example. After a
# refresh, look at examples/ci/pendulum.png and `git diff examples/ci` before
# committing them.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
refresh=0
if [ "${1:-}" = --refresh ]; then
  refresh=1
  shift
fi
rotavg=$(realpath "${1:-$root/build/app/rotavg}")
out=$(realpath -m "${2:-$root/build/ci-example}")
# Relative names: the stored results name the data file as given.
cd "$root"
data=resources/datasets/pendulum.csv
figure=(--size 800x600)

if [ "$refresh" = 1 ]; then
  "$rotavg" render "$data" -o examples/ci/pendulum.png "${figure[@]}"
  "$rotavg" average "$data" --json > examples/ci/pendulum.json
  echo "references written to examples/ci/; look at pendulum.png before committing"
  exit 0
fi

mkdir -p "$out"
rm -f "$out/pendulum.diff.png"  # from an earlier failure: the artifacts are this run's
status=0
"$rotavg" render "$data" -o "$out/pendulum.png" "${figure[@]}" \
  --reference examples/ci/pendulum.png || status=$?
"$rotavg" average "$data" --json --expect examples/ci/pendulum.json > "$out/pendulum.json" \
  || { rc=$?; [ "$rc" -gt "$status" ] && status=$rc; }
exit "$status"
