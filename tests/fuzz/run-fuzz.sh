#!/bin/sh
# Runs the parser fuzz target (already built in BUILD_DIR with -DROTAVG_FUZZ=ON)
# for SECONDS from the seed corpus; builds nothing. Exits non-zero on a crash,
# leaving the crashing input in BUILD_DIR/fuzz-artifacts/.
set -eu
if [ $# -ne 2 ]; then
  echo "usage: $0 BUILD_DIR SECONDS" >&2
  exit 2
fi
build=$1
seconds=$2
here=$(cd "$(dirname "$0")" && pwd)
target="$build/tests/fuzz/fuzz_parse_rotations"
if [ ! -x "$target" ]; then
  echo "$0: $target not found: configure with -DROTAVG_FUZZ=ON (clang) and build it" >&2
  exit 2
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$build/fuzz-artifacts"
# The corpus grows in a scratch copy; the seeds in the tree stay as they are.
cp "$here"/corpus/* "$work"/
"$target" -max_total_time="$seconds" -max_len=4096 -timeout=10 -rss_limit_mb=2048 \
  -print_final_stats=1 -artifact_prefix="$build/fuzz-artifacts/" "$work"
