#!/bin/bash
# Issue 26's scale benchmark: the whole process of
#   rotavg average FILE --group-by g --methods eu-svd,eu-pd,ri-m,ri-rv,qaa,rva,ri-l1
# on ROWS rows in groups of 10 (default 10^6 rows, 10^5 groups), against the
# same command without --group-by (goal: at most 3x). Prints wall and CPU
# seconds and peak memory of each, best of RUNS (default 3).
#   tests/bench_cli/bench-groups.sh BUILD_DIR [ROWS] [RUNS]
set -euo pipefail
build=${1:?usage: bench-groups.sh BUILD_DIR [ROWS] [RUNS]}
rows=${2:-1000000}
runs=${3:-3}
rotavg="$build/app/rotavg"
[ -x "$rotavg" ] || { echo "bench-groups.sh: no $rotavg (build the rotavg target)" >&2; exit 2; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
# Unit quaternions within about 3 degrees of the identity, 10 rows per group, seeded.
awk -v n="$rows" 'BEGIN { srand(7); print "g,qw,qx,qy,qz"
  for (i = 0; i < n; i++) { x = 0.1 * (rand() - 0.5); y = 0.1 * (rand() - 0.5); z = 0.1 * (rand() - 0.5)
    m = sqrt(1 + x * x + y * y + z * z)
    printf "g%d,%.17g,%.17g,%.17g,%.17g\n", int(i / 10), 1 / m, x / m, y / m, z / m } }' > "$dir/t.csv"
methods=eu-svd,eu-pd,ri-m,ri-rv,qaa,rva,ri-l1
# Best wall time of $runs runs: "wall user+sys rss_kb".
measure() {
  local best=""
  for _ in $(seq "$runs"); do
    /usr/bin/time -f "%e %U %S %M" -o "$dir/time" "$rotavg" average "$dir/t.csv" --methods "$methods" \
      "$@" > /dev/null
    read -r wall user sys rss < "$dir/time"
    line="$wall $(awk -v u="$user" -v s="$sys" 'BEGIN { print u + s }') $rss"
    if [ -z "$best" ] || awk -v a="$wall" -v b="${best%% *}" 'BEGIN { exit !(a < b) }'; then best=$line; fi
  done
  echo "$best"
}
read -r pw pc pm <<< "$(measure)"
read -r gw gc gm <<< "$(measure --group-by g)"
printf '%-22s %8s %8s %10s\n' "$rows rows" "wall/s" "cpu/s" "peak/MB"
printf '%-22s %8.2f %8.2f %10.1f\n' "without --group-by" "$pw" "$pc" "$(awk -v k="$pm" 'BEGIN { print k / 1024 }')"
printf '%-22s %8.2f %8.2f %10.1f\n' "--group-by g ($((rows / 10)))" "$gw" "$gc" "$(awk -v k="$gm" 'BEGIN { print k / 1024 }')"
awk -v a="$gw" -v b="$pw" -v c="$gc" -v d="$pc" 'BEGIN { printf "ratio: %.1fx wall, %.1fx cpu (goal: at most 3x)\n", a / b, c / d }'
