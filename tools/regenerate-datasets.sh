#!/bin/sh
# Regenerates the bundled data sets resources/datasets/{case1,case2,case3,pendulum,pendulum-full}.csv
# and the simulated marker capture pendulum-markers.{c3d,trc} with `rotavg generate` at
# the paper's defaults (seeded, so the files are reproducible).
# Builds the headless `rotavg` first if it is missing or out of date.
#   tools/regenerate-datasets.sh [BUILD_DIR]    (default: build/datasets)
set -eu

root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build/datasets}
out=$root/resources/datasets

if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DROTAVG_RENDER=OFF -DROTAVG_GUI=OFF \
    -DROTAVG_TESTS=OFF -DROTAVG_BENCHMARKS=OFF
fi
cmake --build "$build" --target rotavg -j2
rotavg=$build/app/rotavg

mkdir -p "$out"
"$rotavg" generate case1 -o "$out/case1.csv"              # N = 50, theta = pi/4, alpha = pi/3
"$rotavg" generate case2 -o "$out/case2.csv"              # defaults: Case2Options (generators.hpp)
"$rotavg" generate case3 -o "$out/case3.csv"
"$rotavg" generate pendulum --seed 1 -o "$out/pendulum.csv"  # ~2090 of 4000 frames, with time
"$rotavg" generate pendulum-full --seed 1 -o "$out/pendulum-full.csv"  # all 4000 frames, with time
# Test case 4's capture: 5 markers, 4000 frames at 500 Hz, 0.5 mm noise, ~3 % frames with a gap.
"$rotavg" generate pendulum-markers --seed 1 --format c3d -o "$out/pendulum-markers.c3d"
"$rotavg" generate pendulum-markers --seed 1 --format trc -o "$out/pendulum-markers.trc"
for f in case1 case2 case3 pendulum pendulum-full; do
  echo "$out/$f.csv: $(($(grep -vc '^#' "$out/$f.csv") - 1)) rotations"
done
for f in pendulum-markers.c3d pendulum-markers.trc; do
  echo "$out/$f: $(wc -c < "$out/$f") bytes"
done
